// bluefoot_nav_sim: a walking simulation with the upper brain in the loop (docs/upper_brain.md):
// the scenario's motion brain run (sim/run/simulation.h, controller `type: firmware`) with the
// ODROID running UpperNode (sil/odroid_sil.h). tools/bluefoot sim picks this program for a
// scenario with a `goal:` key. The run ends when the goal is reached (or at its duration); the
// summary adds the navigation figures (sil/nav_summary.h) to the run's.
//   --scenario FILE [--seed N] [--duration S] [--log FILE] [--out DIR] [--no-camera]
//   [--trace FILE] [--progress] [--json] [--multiprocess [--lcm-url URL]]
// --multiprocess: the lower brain, the motion brain and the upper brain run as three more
// processes of this program (--lockstep-node NAME, started by it) in lockstep over LCM UDP
// multicast, as bluefoot_sim's (sim/app/multiprocess.h); the ODROID's URG line and camera
// exposures cross as sil/odroid_crossing.h says.
// Exit codes as bluefoot_sim's (docs/running.md): 2 usage, 3 scenario refused, 4 log, 5 diverged,
// 6 lockstep lost.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/multiprocess.h"
#include "harness/lockstep.h"
#include "run/simulation.h"
#include "scenario/scenario.h"
#include "sil/nav_metrics.h"
#include "sil/nav_summary.h"
#include "sil/odroid_crossing.h"
#include "sil/odroid_sil.h"
#include "support/stop_request.h"

namespace {

constexpr int kExitUsage = 2, kExitScenario = 3, kExitLog = 4, kExitDiverged = 5;

int usage(const char* why) {
  std::fprintf(stderr,
               "bluefoot_nav_sim: %s\nusage: bluefoot_nav_sim --scenario FILE [--seed N] "
               "[--duration S] [--log FILE] [--out DIR] [--no-camera] [--trace FILE] [--progress] "
               "[--json] [--multiprocess [--lcm-url URL]]\n",
               why);
  return kExitUsage;
}

// The processors of a multi-process navigation run's nodes, in the order they are added (so the
// messages their steps publish reach the log in the in-process order).
const std::vector<std::string>& nav_nodes() {
  static const std::vector<std::string> nodes{"tm4c", "rm48", "odroid"};
  return nodes;
}

int64_t count_of(const bluefoot::upper::ChannelCounts& counts, const std::string& channel) {
  for (const auto& [ch, n] : counts) {
    if (ch == channel) {
      return n;
    }
  }
  return 0;
}

// --trace FILE: 5 Hz CSV of the true and the estimated trunk and the navigator's command.
void add_trace(bluefoot::sim::Simulation& s, const bluefoot::upper::OdroidSil& odroid,
               std::FILE* f) {
  std::fprintf(f,
               "t_s,x_m,y_m,yaw_rad,est_x_m,est_y_m,est_yaw_rad,goal_x_m,"
               "goal_y_m,forward_mps,turn_radps,escaping,carrot_x_m,carrot_y_m,plan,occupied\n");
  s.harness().add_post_step([&s, &odroid, f](int64_t t_us) {
    if ((t_us + 1000) % 200000 != 0) {
      return;
    }
    const Eigen::Isometry3d T = s.world().trunk_pose();
    const double yaw = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
    const bluefoot::upper::OdroidSilStats st = odroid.stats();
    std::fprintf(f, "%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%.3f,%.3f,%d,%d\n",
                 s.world().time_s(), T.translation().x(), T.translation().y(), yaw, st.pose_x_m,
                 st.pose_y_m, st.pose_yaw_rad, st.goal_est_x_m, st.goal_est_y_m, st.forward_mps,
                 st.turn_radps, st.escaping ? 1 : 0, st.carrot_x_m, st.carrot_y_m,
                 st.plan_found ? 1 : 0, st.occupied_cells);
  });
}

// The kernel caps recv_buf_size at net.core.rmem_max: say so where that is below one map's
// fragments (lost fragments lose the lockstep, which then ends the run with exit 6).
void warn_small_receive_buffer() {
  std::FILE* f = std::fopen("/proc/sys/net/core/rmem_max", "r");
  long max = 0;
  if (f != nullptr && std::fscanf(f, "%ld", &max) == 1 && max < 1048576) {
    std::fprintf(stderr,
                 "bluefoot_nav_sim: net.core.rmem_max is %ld bytes: the elevation map's UDP "
                 "fragments may be lost (raise it to 4194304 if the lockstep times out)\n",
                 max);
  }
  if (f != nullptr) {
    std::fclose(f);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bluefoot;
  sim::install_stop_handlers();
  std::string scenario_path, log_path, out_dir, trace_path, node_name;
  // The upper brain's elevation map (202 kB) crosses as 4 UDP fragments of 64 kB: more than the
  // default socket buffer (208 kB) holds while a reader waits for a core. 4 MB (net.core.rmem_max
  // caps it) keeps every fragment.
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304";
  sim::ScenarioOverrides over;
  bool json = false, progress = false, camera = true, multiprocess = false;
  std::vector<std::string> node_args;  // what a node is started with: the same run
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool not_for_nodes = a == "--multiprocess" || a == "--progress" || a == "--json" ||
                               a == "--log" || a == "--trace";
    if (!not_for_nodes) {
      node_args.emplace_back(a);
    }
    const auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) {
        std::exit(usage((std::string(name) + " needs a value").c_str()));
      }
      ++i;
      if (!not_for_nodes) {
        node_args.emplace_back(argv[i]);
      }
      return argv[i];
    };
    if (a == "--scenario") {
      scenario_path = value("--scenario");
    } else if (a == "--seed") {
      over.seed = value("--seed");
    } else if (a == "--duration") {
      over.duration_s = value("--duration");
    } else if (a == "--log") {
      log_path = value("--log");
    } else if (a == "--out") {
      out_dir = value("--out");
    } else if (a == "--trace") {
      trace_path = value("--trace");
    } else if (a == "--no-camera") {
      camera = false;
    } else if (a == "--progress") {
      progress = true;
    } else if (a == "--json") {
      json = true;
    } else if (a == "--multiprocess") {
      multiprocess = true;
    } else if (a == "--lockstep-node") {  // internal: started by --multiprocess
      node_name = value("--lockstep-node");
      if (std::find(nav_nodes().begin(), nav_nodes().end(), node_name) == nav_nodes().end()) {
        return usage(("--lockstep-node " + node_name + ": not a node processor").c_str());
      }
    } else if (a == "--lcm-url") {
      lcm_url = value("--lcm-url");
    } else if (a == "--help" || a == "-h") {
      usage("help");
      return 0;
    } else {
      return usage(("unknown option " + a).c_str());
    }
  }
  if (scenario_path.empty()) {
    return usage("--scenario is required");
  }
  const bool multi = multiprocess || !node_name.empty();
  if (multi && (lcm_url.rfind("udpm://", 0) != 0 || !sim::lcm_url_is_local(lcm_url))) {
    return usage(("--lcm-url must be udpm:// with ttl=0, got " + lcm_url).c_str());
  }
  if (multi && !trace_path.empty()) {
    return usage("--trace reads the upper brain's estimates: not with --multiprocess");
  }
  sim::Scenario sc;
  try {
    sc = sim::load_scenario(scenario_path);
    if (sc.controller_type != "firmware") {
      throw sim::ScenarioError(scenario_path +
                               ": key 'controller.type': expected firmware (the "
                               "upper brain commands the motion brain), got " +
                               sc.controller_type);
    }
    if (!sc.goal_xy_m) {
      throw sim::ScenarioError(scenario_path +
                               ": key 'goal': expected a goal for the upper brain, got none");
    }
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "bluefoot_nav_sim: %s\n", e.what());
    return kExitScenario;
  }
  try {
    sim::apply_overrides(sc, over);
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "bluefoot_nav_sim: %s\n", e.what());
    return kExitUsage;
  }
  std::unique_ptr<lcm::LCM> net;
  if (multiprocess) {
    warn_small_receive_buffer();
  }
  if (multi) {
    net = std::make_unique<lcm::LCM>(lcm_url);
    if (!net->good()) {
      std::fprintf(stderr, "bluefoot_nav_sim: cannot open LCM at %s\n", lcm_url.c_str());
      return sim::kExitLockstep;
    }
  }
  sim::RunOptions opt;
  opt.log_path = log_path;
  bool reached = false;
  opt.stop = [&reached] { return reached || sim::stop_requested(); };
  if (progress) {
    opt.progress = [](double t, double total) {
      std::fprintf(stderr, "progress %.3f %.3f\n", t, total);
      std::fflush(stderr);
    };
  }
  sim::assign_lockstep_role(opt, node_name, multiprocess, nav_nodes(), net.get());
  sim::RunSummary r;
  nlohmann::ordered_json j;
  const bool upper_here = node_name.empty() ? !multiprocess : node_name == "odroid";
  try {
    sim::Simulation s(sc, opt);
    upper::OdroidSilConfig oc;
    oc.camera = camera;
    upper::OdroidSil odroid(s, oc);
    upper::NavMetrics metrics(s);
    s.harness().add_post_step([&](int64_t) { reached = metrics.reached(); });
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> trace(
        trace_path.empty() ? nullptr : std::fopen(trace_path.c_str(), "w"), &std::fclose);
    if (trace) {
      add_trace(s, odroid, trace.get());
    }
    const auto summarize = [&](const sim::RunSummary& rs) {
      return upper::nav_summary_json(sc, rs, metrics.figures(), odroid.stats(), s,
                                     1e-6 * static_cast<double>(s.harness().now_us()));
    };
    int rc = 0;
    if (!multi) {
      r = s.run();
      j = summarize(r);
    } else if (!node_name.empty()) {
      sim::NodeSideChannels side;
      if (upper_here) {
        upper::OdroidCrossing& x = odroid.devices().cross(*net, false);
        side.published = [&x] { return x.published(); };
        side.received = [&x] { return x.received(); };
      }
      rc = sim::run_multiprocess_node(s, *net, node_name, summarize, side);
    } else {
      upper::OdroidCrossing& x = odroid.devices().cross(*net, true);
      const auto setup = [&x](sim::LockstepSimMaster& m) {
        x.set_note([&m](const std::string& ch, int64_t n) { m.note_published(ch, n); });
        m.expect(upper::kOdroidToUrgChannel,
                 [&x] { return count_of(x.received(), upper::kOdroidToUrgChannel); });
      };
      rc = sim::run_multiprocess_master(s, *net, nav_nodes(), node_args, summarize, r, j, setup);
    }
    if (upper_here && !out_dir.empty() && !odroid.write_map(out_dir + "/elevation_map.png")) {
      std::fprintf(stderr, "bluefoot_nav_sim: cannot write %s/elevation_map.png\n",
                   out_dir.c_str());
    }
    if (rc != 0 || !node_name.empty()) {
      return rc;  // a node prints nothing: the summary is the master's
    }
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "bluefoot_nav_sim: %s\n", e.what());
    return kExitScenario;
  } catch (const sim::SimulationError& e) {
    std::fprintf(stderr, "bluefoot_nav_sim: %s\n", e.what());
    return e.kind() == sim::SimulationError::Kind::kLog        ? kExitLog
           : e.kind() == sim::SimulationError::Kind::kLockstep ? sim::kExitLockstep
                                                               : kExitDiverged;
  }
  const auto replace = nlohmann::ordered_json::error_handler_t::replace;
  std::cout << (json ? j.dump(-1, ' ', false, replace) : j.dump(2, ' ', false, replace))
            << std::endl;
  return j["interrupted"].get<bool>() ? 1 : 0;
}
