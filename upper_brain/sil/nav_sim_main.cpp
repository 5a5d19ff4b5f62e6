// bluefoot_nav_sim: a walking simulation with the upper brain in the loop (docs/upper_brain.md):
// the scenario's motion brain run (sim/run/simulation.h, controller `type: firmware`) with the
// ODROID running UpperNode (sil/odroid_sil.h). tools/bluefoot sim picks this program for a
// scenario with a `goal:` key. The run ends when the goal is reached (or at its duration); the
// summary adds the navigation figures (sil/nav_metrics.h) to the run's.
//   --scenario FILE [--seed N] [--duration S] [--log FILE] [--out DIR] [--no-camera]
//   [--progress] [--json]
// Exit codes as bluefoot_sim's (docs/running.md): 2 usage, 3 scenario refused, 4 log, 5 diverged.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "firmware/firmware_rig.h"
#include "run/simulation.h"
#include "scenario/scenario.h"
#include "sil/nav_metrics.h"
#include "sil/odroid_sil.h"
#include "support/stop_request.h"

namespace {

constexpr int kExitUsage = 2, kExitScenario = 3, kExitLog = 4, kExitDiverged = 5;

int usage(const char* why) {
  std::fprintf(stderr,
               "bluefoot_nav_sim: %s\nusage: bluefoot_nav_sim --scenario FILE [--seed N] "
               "[--duration S] [--log FILE] [--out DIR] [--no-camera] [--progress] [--json]\n",
               why);
  return kExitUsage;
}

nlohmann::ordered_json or_null(bool valid, double v) {
  return valid ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bluefoot;
  sim::install_stop_handlers();
  std::string scenario_path, log_path, out_dir, trace_path;
  sim::ScenarioOverrides over;
  bool json = false, progress = false, camera = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) {
        std::exit(usage((std::string(name) + " needs a value").c_str()));
      }
      return argv[++i];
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
  sim::RunSummary r;
  upper::NavFigures nav;
  upper::OdroidSilStats up;
  nlohmann::ordered_json firmware;
  size_t obstacles = 0;
  try {
    sim::Simulation s(sc, opt);
    upper::OdroidSilConfig oc;
    oc.camera = camera;
    upper::OdroidSil odroid(s, oc);
    upper::NavMetrics metrics(s);
    s.harness().add_post_step([&](int64_t) { reached = metrics.reached(); });
    // --trace FILE: 5 Hz CSV of the true and the estimated trunk and the navigator's command.
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> trace(
        trace_path.empty() ? nullptr : std::fopen(trace_path.c_str(), "w"), &std::fclose);
    if (trace) {
      std::fprintf(
          trace.get(),
          "t_s,x_m,y_m,yaw_rad,est_x_m,est_y_m,est_yaw_rad,goal_x_m,"
          "goal_y_m,forward_mps,turn_radps,escaping,carrot_x_m,carrot_y_m,plan,occupied\n");
      s.harness().add_post_step([&](int64_t t_us) {
        if ((t_us + 1000) % 200000 != 0) {
          return;
        }
        const Eigen::Isometry3d T = s.world().trunk_pose();
        const double yaw = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
        const upper::OdroidSilStats st = odroid.stats();
        std::fprintf(trace.get(),
                     "%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%.3f,%.3f,%d,%d\n",
                     s.world().time_s(), T.translation().x(), T.translation().y(), yaw, st.pose_x_m,
                     st.pose_y_m, st.pose_yaw_rad, st.goal_est_x_m, st.goal_est_y_m, st.forward_mps,
                     st.turn_radps, st.escaping ? 1 : 0, st.carrot_x_m, st.carrot_y_m,
                     st.plan_found ? 1 : 0, st.occupied_cells);
      });
    }
    r = s.run();
    nav = metrics.figures();
    up = odroid.stats();
    obstacles = s.scenario().world.obstacles.size();
    if (const sim::FirmwareRig* rig = s.firmware()) {
      const auto& c = rig->app().counters();
      firmware = {{"state", static_cast<int>(rig->app().state())},
                  {"odroid_packets", c.odroid_packets},
                  {"odroid_rejected", c.odroid_rejected},
                  {"faults", c.faults},
                  // Table 8's footholds (docs/gait.md, "Given footholds").
                  {"footholds",
                   {{"given", c.footholds_given},
                    {"adopted", c.footholds_adopted},
                    {"far", c.footholds_far},
                    {"stale", c.footholds_stale},
                    {"unreachable", c.footholds_unreachable},
                    {"nonfinite", c.footholds_nonfinite}}}};
    }
    if (!out_dir.empty() && !odroid.write_map(out_dir + "/elevation_map.png")) {
      std::fprintf(stderr, "bluefoot_nav_sim: cannot write %s/elevation_map.png\n",
                   out_dir.c_str());
    }
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "bluefoot_nav_sim: %s\n", e.what());
    return kExitScenario;
  } catch (const sim::SimulationError& e) {
    std::fprintf(stderr, "bluefoot_nav_sim: %s\n", e.what());
    return e.kind() == sim::SimulationError::Kind::kLog ? kExitLog : kExitDiverged;
  }
  const auto& m = r.metrics;
  const bool user_stop = r.interrupted && !nav.goal_reached;
  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
  j["seed"] = sc.seed;
  j["interrupted"] = user_stop;
  j["sim_time_s"] = m.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.wall_time_s > 0 ? m.sim_time_s / r.wall_time_s : 0.0;
  j["falls"] = m.falls;
  j["distance_m"] = m.distance_m;
  j["controller"] = sc.controller_type;
  j["obstacles"] = obstacles;
  j["goal_position_m"] = {sc.goal_xy_m->x(), sc.goal_xy_m->y()};
  j["goal_reached"] = nav.goal_reached;
  j["time_to_goal_s"] = or_null(nav.goal_reached, nav.time_to_goal_s);
  j["path_length_m"] = nav.path_length_m;
  j["shortest_path_m"] = or_null(nav.have_shortest, nav.shortest_path_m);
  j["spl"] = nav.spl;
  j["final_distance_m"] = nav.final_distance_m;
  j["min_distance_m"] = nav.min_distance_m;
  const double walked_s = m.sim_time_s > 0 ? m.sim_time_s : 1.0;
  j["upper"] = {
      {"cpu_s", up.cpu_s},
      {"cpu_share_one_core", up.cpu_s / walked_s},  // CPU per simulated second
      {"fuse_ms_per_scan", up.scans ? 1e3 * up.fuse_s / static_cast<double>(up.scans) : 0.0},
      {"vision_ms_per_frame", up.frames ? 1e3 * up.vision_s / static_cast<double>(up.frames) : 0.0},
      {"render_cpu_s", up.render_s},
      {"states", up.states},
      {"scans", up.scans},
      {"frames", up.frames},
      {"detections", up.detections},
      {"commands", up.commands},
      {"footholds", up.footholds},
      {"maps_published", up.maps},
      {"escapes", up.escapes},
      {"at_goal", up.at_goal},
      {"goal_estimate_m", {up.goal_est_x_m, up.goal_est_y_m}},
      {"pose_estimate", {up.pose_x_m, up.pose_y_m, up.pose_yaw_rad}},
      {"urg_opens", up.urg_opens},
      {"urg_scans", up.urg_scans},
      {"urg_parser_errors", up.urg_parser_errors},
      {"urg_timeouts", up.urg_timeouts},
      {"urg_sweeps", up.devices.sweeps},
      {"urg_bytes", up.devices.urg_bytes_out},
      {"link_states", up.link_states},
      {"link_rejected", up.link_rejected},
      {"commands_sent", up.commands_sent},
      {"rm48_bytes_refused", up.devices.rm48_refused}};
  j["firmware"] = firmware;
  std::cout << (json ? j.dump() : j.dump(2)) << std::endl;
  return user_stop ? 1 : 0;
}
