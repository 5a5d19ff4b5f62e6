#include "app/multiprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

extern char** environ;

namespace bluefoot::sim {

std::vector<pid_t> spawn_nodes(const std::string& exe, const std::vector<std::string>& args,
                               const std::vector<std::string>& nodes) {
  std::vector<pid_t> pids;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  for (const std::string& n : nodes) {
    std::vector<std::string> a{exe};
    a.insert(a.end(), args.begin(), args.end());
    a.push_back("--lockstep-node");
    a.push_back(n);
    std::vector<char*> argv;
    for (std::string& s : a) {
      argv.push_back(s.data());
    }
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int err = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
    if (err != 0) {
      std::fprintf(stderr, "bluefoot_sim: cannot start the %s node (%s): error %d\n", n.c_str(),
                   exe.c_str(), err);
      for (pid_t p : pids) {
        kill(p, SIGKILL);
        waitpid(p, nullptr, 0);
      }
      pids.clear();
      break;
    }
    pids.push_back(pid);
  }
  posix_spawn_file_actions_destroy(&fa);
  return pids;
}

bool a_node_exited(std::vector<pid_t>& pids) {
  for (size_t i = 0; i < pids.size(); ++i) {
    int st = 0;
    if (waitpid(pids[i], &st, WNOHANG) == pids[i]) {
      std::fprintf(stderr, "bluefoot_sim: lockstep node %d ended (%s %d)\n",
                   static_cast<int>(pids[i]), WIFSIGNALED(st) ? "signal" : "status",
                   WIFSIGNALED(st) ? WTERMSIG(st) : WEXITSTATUS(st));
      pids.erase(pids.begin() + static_cast<std::ptrdiff_t>(i));
      return true;
    }
  }
  return false;
}

void reap_nodes(std::vector<pid_t>& pids, int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!pids.empty() && std::chrono::steady_clock::now() < deadline) {
    for (size_t i = 0; i < pids.size();) {
      if (waitpid(pids[i], nullptr, WNOHANG) == pids[i]) {
        pids.erase(pids.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (pid_t p : pids) {
    kill(p, SIGKILL);
    waitpid(p, nullptr, 0);
  }
  pids.clear();
}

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
