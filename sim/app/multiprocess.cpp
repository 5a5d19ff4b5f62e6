#include "app/multiprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "run/lockstep_sim.h"
#include "support/stop_request.h"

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

// Through text and back, as a node's summary comes (NaN becomes null on both sides).
nlohmann::ordered_json reparse(const nlohmann::ordered_json& j) {
  return nlohmann::ordered_json::parse(
      j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
}

}  // namespace

void assign_lockstep_role(RunOptions& opt, const std::string& node_name, bool multiprocess,
                          const std::vector<std::string>& nodes, lcm::LCM* node_lcm) {
  if (!node_name.empty()) {
    opt.processor_is_local = [node_name](const std::string& p) { return p == node_name; };
    opt.node_lcm = node_lcm;
    opt.log_path.clear();
    opt.progress = nullptr;
  } else if (multiprocess) {
    opt.processor_is_local = [nodes](const std::string& p) {
      return std::find(nodes.begin(), nodes.end(), p) == nodes.end();
    };
  }
}

int run_multiprocess_master(Simulation& sim, lcm::LCM& net, const std::vector<std::string>& nodes,
                            const std::vector<std::string>& node_args, const Summarize& summarize,
                            RunSummary& r, nlohmann::ordered_json& j,
                            const std::function<void(LockstepSimMaster&)>& setup) {
  for (const std::string& n : nodes) {
    const SimProcessor* p = sim.harness().processor(n);
    if (p == nullptr) {
      std::fprintf(stderr, "bluefoot_sim: the scenario's controller has no processor %s\n",
                   n.c_str());
      return kExitLockstep;
    }
  }
  LockstepSimMaster master(sim, net, nodes);
  if (setup) {
    setup(master);
  }
  // This program again, by its real path (so a node's command line names it).
  std::vector<char> self(4096, '\0');
  const ssize_t n = readlink("/proc/self/exe", self.data(), self.size() - 1);
  const std::string exe =
      n > 0 ? std::string(self.data(), static_cast<size_t>(n)) : "/proc/self/exe";
  std::vector<pid_t> pids = spawn_nodes(exe, node_args, nodes);
  if (pids.empty()) {
    return kExitLockstep;
  }
  master.set_abort([&pids] { return a_node_exited(pids); });
  const nlohmann::ordered_json base = reparse(summarize(RunSummary{}));
  if (!master.connect()) {
    master.stop_nodes();
    reap_nodes(pids, 0);
    return kExitLockstep;
  }
  try {
    r = sim.run();
  } catch (...) {
    master.stop_nodes();
    reap_nodes(pids, 2000);
    throw;
  }
  const std::map<std::string, NodeReport> reports = master.finish();
  reap_nodes(pids, 2000);
  j = reparse(summarize(r));
  std::vector<std::string> conflicts;
  for (const auto& [name, rep] : reports) {
    if (!rep.received || !rep.ok) {
      std::fprintf(stderr, "bluefoot_sim: lockstep node %s %s\n", name.c_str(),
                   rep.received ? "left the lockstep on an error" : "sent no report");
      return kExitLockstep;
    }
    j = merge_node_summary(j, base, nlohmann::ordered_json::parse(rep.baseline_json),
                           nlohmann::ordered_json::parse(rep.final_json), conflicts);
  }
  for (const std::string& c : conflicts) {
    std::fprintf(stderr, "bluefoot_sim: summary field %s changed in two processes\n", c.c_str());
  }
  return conflicts.empty() ? 0 : kExitLockstep;
}

int run_multiprocess_node(Simulation& sim, lcm::LCM& net, const std::string& name,
                          const Summarize& summarize, const NodeSideChannels& side) {
  const std::string base = reparse(summarize(RunSummary{})).dump();
  // SIGTERM/SIGINT to the whole tree (a terminal's ^C, tools/bluefoot's forwarding) reach the node
  // with the master, which ends the run at its next step: the node waits for that stop (and
  // reports) unless none comes within 2 s. SIGHUP is its parent's death (or a hang-up): no master
  // to wait for, it ends at once.
  auto since = std::chrono::steady_clock::time_point::max();
  const auto stop = [&since] {
    if (!stop_requested()) {
      return false;
    }
    const std::string why = stop_reason();
    if (why == "SIGHUP" || why == "parent exited") {
      return true;
    }
    const auto now = std::chrono::steady_clock::now();
    since = std::min(since, now);
    return now - since > std::chrono::seconds(2);
  };
  const bool ok = run_lockstep_sim_node(sim, name, stop, side);
  const std::string fin = reparse(summarize(RunSummary{})).dump();
  publish_node_report(net, name, ok, sim.harness().now_us(), base, fin);
  return ok ? 0 : kExitLockstep;
}

}  // namespace bluefoot::sim
