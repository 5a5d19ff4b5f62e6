// The multi-process summary merge (merge_node_summary(), sim/run/lockstep_sim.h): each field
// from the process whose steps changed it.
#include "run/lockstep_sim.h"

namespace bluefoot::sim {

namespace {

const nlohmann::ordered_json& at_or_null(const nlohmann::ordered_json& j, const std::string& key) {
  static const nlohmann::ordered_json null_json;
  if (!j.is_object()) {
    return null_json;
  }
  auto it = j.find(key);
  return it != j.end() ? *it : null_json;
}

void merge_fields(nlohmann::ordered_json& out, const nlohmann::ordered_json& master_baseline,
                  const nlohmann::ordered_json& node_baseline,
                  const nlohmann::ordered_json& node_final, const std::string& path,
                  std::vector<std::string>& conflicts) {
  if (node_final.is_object() && (out.is_object() || out.is_null())) {
    for (auto it = node_final.begin(); it != node_final.end(); ++it) {
      nlohmann::ordered_json& o = out[it.key()];
      merge_fields(o, at_or_null(master_baseline, it.key()), at_or_null(node_baseline, it.key()),
                   it.value(), path + "/" + it.key(), conflicts);
    }
    return;
  }
  if (node_final == node_baseline) {
    return;  // nothing of the node's went into it
  }
  if (out != master_baseline) {
    conflicts.push_back(path);
    return;
  }
  out = node_final;
}

}  // namespace

nlohmann::ordered_json merge_node_summary(const nlohmann::ordered_json& master_final,
                                          const nlohmann::ordered_json& master_baseline,
                                          const nlohmann::ordered_json& node_baseline,
                                          const nlohmann::ordered_json& node_final,
                                          std::vector<std::string>& conflicts) {
  nlohmann::ordered_json out = master_final;
  merge_fields(out, master_baseline, node_baseline, node_final, "", conflicts);
  return out;
}

}  // namespace bluefoot::sim
