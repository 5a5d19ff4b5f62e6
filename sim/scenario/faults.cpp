#include "scenario/faults.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>

#include "scenario/scenario.h"

namespace bluefoot::sim {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what,
                       const YAML::Node& got) {
  std::ostringstream os;
  os << source << ": key '" << key << "': expected " << what << ", got ";
  if (!got || got.IsNull()) {
    os << "nothing";
  } else if (got.IsScalar()) {
    os << "'" << got.Scalar() << "'";
  } else if (got.IsSequence()) {
    os << "a list";
  } else {
    os << "a mapping";
  }
  if (got && got.Mark().line >= 0) {
    os << " (line " << got.Mark().line + 1 << ")";
  }
  throw ScenarioError(os.str());
}

double number(const std::string& src, const std::string& key, const YAML::Node& n, double lo,
              double hi, const char* unit) {
  std::ostringstream what;
  what << "a number (" << unit << ") in [" << lo << ", " << hi << "]";
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(src, key, what.str(), n);
  }
  if (!std::isfinite(v) || v < lo || v > hi) {
    fail(src, key, what.str(), n);
  }
  return v;
}

std::vector<TimeWindow> windows(const std::string& src, const std::string& key,
                                const YAML::Node& n) {
  const char* what = "a list of [FROM, TO] pairs of seconds with 0 <= FROM < TO";
  std::vector<TimeWindow> out;
  if (!n.IsSequence()) {
    fail(src, key, what, n);
  }
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!n[i].IsSequence() || n[i].size() != 2) {
      fail(src, k, what, n[i]);
    }
    const double from = number(src, k + "[0]", n[i][0], 0.0, 86400.0, "s");
    const double to = number(src, k + "[1]", n[i][1], 0.0, 86400.0, "s");
    if (!(from < to)) {
      fail(src, k, what, n[i]);
    }
    out.emplace_back(from, to);
  }
  return out;
}

// The keys of one list entry, each checked; a key that is not known is an error.
void check_keys(const std::string& src, const std::string& path, const YAML::Node& n,
                const std::set<std::string>& known) {
  if (!n.IsMap()) {
    fail(src, path, "a mapping of keys to values", n);
  }
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (known.count(k) == 0) {
      std::string list;
      for (const auto& u : known) {
        list += (list.empty() ? "" : ", ") + u;
      }
      fail(src, path + "." + k, "no such key (known here: " + list + ")", kv.first);
    }
  }
}

}  // namespace

const LinkFaults* FaultsConfig::link(const std::string& name) const {
  for (const LinkFaults& l : links) {
    if (l.link == name) {
      return &l;
    }
  }
  return nullptr;
}

const ServoFaults* FaultsConfig::servo(int id) const {
  for (const ServoFaults& s : servos) {
    if (s.id == id) {
      return &s;
    }
  }
  return nullptr;
}

bool in_window(const std::vector<TimeWindow>& windows, double t_s) {
  for (const TimeWindow& w : windows) {
    if (t_s >= w.first && t_s < w.second) {
      return true;
    }
  }
  return false;
}

FaultsConfig parse_faults(const YAML::Node& node, const std::string& src) {
  FaultsConfig f;
  if (!node || node.IsNull()) {
    return f;
  }
  check_keys(src, "faults", node, {"links", "servos"});
  if (const YAML::Node links = node["links"]) {
    if (!links.IsSequence()) {
      fail(src, "faults.links", "a list of mappings", links);
    }
    for (size_t i = 0; i < links.size(); ++i) {
      const std::string p = "faults.links[" + std::to_string(i) + "]";
      const YAML::Node e = links[i];
      check_keys(src, p, e, {"link", "bit_error_rate", "drop_rate", "cut_s"});
      LinkFaults l;
      std::string names;
      for (const char* n : kFaultLinkNames) {
        names += std::string(names.empty() ? "one of" : "") + " '" + n + "'";
      }
      const YAML::Node name = e["link"];
      bool ok = name && name.IsScalar();
      if (ok) {
        ok = false;
        for (const char* n : kFaultLinkNames) {
          ok = ok || name.Scalar() == n;
        }
      }
      if (!ok) {
        fail(src, p + ".link", names, name);
      }
      l.link = name.Scalar();
      if (f.link(l.link) != nullptr) {
        fail(src, p + ".link", "each link listed once", name);
      }
      if (const YAML::Node v = e["bit_error_rate"]) {
        l.bit_error_rate = number(src, p + ".bit_error_rate", v, 0.0, 1.0, "probability");
      }
      if (const YAML::Node v = e["drop_rate"]) {
        l.drop_rate = number(src, p + ".drop_rate", v, 0.0, 1.0, "probability");
      }
      if (const YAML::Node v = e["cut_s"]) {
        l.cut_s = windows(src, p + ".cut_s", v);
      }
      f.links.push_back(l);
    }
  }
  if (const YAML::Node servos = node["servos"]) {
    if (!servos.IsSequence()) {
      fail(src, "faults.servos", "a list of mappings", servos);
    }
    for (size_t i = 0; i < servos.size(); ++i) {
      const std::string p = "faults.servos[" + std::to_string(i) + "]";
      const YAML::Node e = servos[i];
      check_keys(src, p, e, {"id", "silent_s", "corrupt_rate"});
      ServoFaults s;
      const YAML::Node id = e["id"];
      int64_t v = 0;
      bool ok = id && id.IsScalar();
      try {
        v = ok ? id.as<int64_t>() : 0;
      } catch (const YAML::Exception&) {
        ok = false;
      }
      if (!ok || v < 1 || v > 16) {
        fail(src, p + ".id", "a servo id, an integer in [1, 16]", id);
      }
      s.id = static_cast<int>(v);
      if (f.servo(s.id) != nullptr) {
        fail(src, p + ".id", "each servo listed once", id);
      }
      if (const YAML::Node w = e["silent_s"]) {
        s.silent_s = windows(src, p + ".silent_s", w);
      }
      if (const YAML::Node c = e["corrupt_rate"]) {
        s.corrupt_rate = number(src, p + ".corrupt_rate", c, 0.0, 1.0, "probability");
      }
      f.servos.push_back(s);
    }
  }
  return f;
}

}  // namespace bluefoot::sim
