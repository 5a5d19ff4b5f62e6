// bluefoot_sim: runs one scenario headless and prints its summary (tools/bluefoot sim drives it).
//   bluefoot_sim --scenario FILE [--duration S] [--seed N] [--log FILE] [--friction MU]
//                [--gait walk|trot] [--speed MPS] [--turn RADPS] [--stepper quickstep|exact]
//                [--iterations N] [--progress] [--json] [--no-sensors]
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "bluefoot/kinematics/types.h"
#include "run/simulation.h"
#include "scenario/scenario.h"
#include "support/stop_request.h"

namespace {

// Exit codes (docs/running.md): 0 the run finished; 2 the command line is wrong (an unknown
// option, a missing value, an override the scenario key would refuse); 3 the scenario is refused
// (nothing ran); 4 the log cannot be opened (nothing ran) or written (the run stopped); 5 the run
// stopped because the world diverged.
constexpr int kExitUsage = 2;
constexpr int kExitScenario = 3;
constexpr int kExitLog = 4;
constexpr int kExitDiverged = 5;

int usage(const char* why) {
  std::fprintf(
      stderr,
      "bluefoot_sim: %s\nusage: bluefoot_sim --scenario FILE [--duration S] [--seed N] "
      "[--log FILE] [--friction MU] [--gait walk|trot] [--speed MPS] [--turn RADPS] "
      "[--stepper quickstep|exact] [--iterations N] [--progress] [--json] [--no-sensors]\n",
      why);
  return kExitUsage;
}

nlohmann::ordered_json ik_flags(uint8_t status) {
  nlohmann::ordered_json f = nlohmann::ordered_json::array();
  if ((status & bluefoot::kIkOutOfReach) != 0) {
    f.push_back("out_of_reach");
  }
  if ((status & bluefoot::kIkJointLimit) != 0) {
    f.push_back("joint_limit");
  }
  if ((status & bluefoot::kIkInvalidInput) != 0) {
    f.push_back("invalid_input");
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bluefoot::sim;
  // SIGTERM/SIGINT/SIGHUP or the parent's death end the run at the next step: the log is closed
  // complete up to there and the summary says "interrupted" (issue 14, docs/running.md).
  install_stop_handlers();
  std::string scenario_path, log_path;
  // The overrides are kept as typed and checked by the scenario keys' own readers.
  ScenarioOverrides over;
  bool progress = false, json = false, sensors = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) {
        std::exit(usage((std::string(name) + " needs a value").c_str()));
      }
      return argv[++i];
    };
    if (a == "--scenario") {
      scenario_path = value("--scenario");
    } else if (a == "--log") {
      log_path = value("--log");
    } else if (a == "--duration") {
      over.duration_s = value("--duration");
    } else if (a == "--seed") {
      over.seed = value("--seed");
    } else if (a == "--friction") {
      over.friction = value("--friction");
    } else if (a == "--speed") {
      over.speed_mps = value("--speed");
    } else if (a == "--turn") {
      over.turn_radps = value("--turn");
    } else if (a == "--gait") {
      over.gait = value("--gait");
    } else if (a == "--stepper") {
      over.stepper = value("--stepper");
    } else if (a == "--iterations") {
      over.iterations = value("--iterations");
    } else if (a == "--progress") {
      progress = true;
    } else if (a == "--json") {
      json = true;
    } else if (a == "--no-sensors") {
      sensors = false;
    } else {
      return usage(("unknown option " + a).c_str());
    }
  }
  if (scenario_path.empty()) {
    return usage("--scenario is required");
  }
  Scenario sc;
  try {
    sc = load_scenario(scenario_path);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "bluefoot_sim: %s\n", e.what());
    return kExitScenario;
  }
  try {
    apply_overrides(sc, over);
  } catch (const ScenarioError& e) {  // a command-line value: the command line is wrong
    std::fprintf(stderr, "bluefoot_sim: %s\n", e.what());
    return kExitUsage;
  }
  RunOptions opt;
  opt.log_path = log_path;
  opt.sensors = sensors;
  opt.stop = stop_requested;
  if (progress) {
    opt.progress = [](double t, double total) {
      std::fprintf(stderr, "progress %.3f %.3f\n", t, total);
      std::fflush(stderr);
    };
  }
  RunSummary r;
  int64_t sticking_steps = 0;
  int64_t redone_steps = 0;
  try {
    Simulation sim(sc, opt);
    r = sim.run();
    sticking_steps = sim.world().sticking_steps();
    redone_steps = sim.world().redone_steps();
  } catch (const ScenarioError& e) {  // refused by the world before it ran (start overlaps)
    std::fprintf(stderr, "bluefoot_sim: %s\n", e.what());
    return kExitScenario;
  } catch (const SimulationError& e) {  // no summary: the run did not finish
    std::fprintf(stderr, "bluefoot_sim: %s\n", e.what());
    return e.kind() == SimulationError::Kind::kLog ? kExitLog : kExitDiverged;
  }  // the log is closed here
  const auto& m = r.metrics;
  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
  j["interrupted"] = r.interrupted;
  if (r.interrupted) {
    j["stopped_by"] = stop_reason();
    j["duration_s"] = sc.duration_s;  // asked for; sim_time_s says how far the run got
  }
  j["sim_time_s"] = m.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.wall_time_s > 0 ? m.sim_time_s / r.wall_time_s : 0.0;
  j["distance_m"] = m.distance_m;
  j["mean_speed_mps"] = m.mean_speed_mps;
  j["lateral_drift_m"] = m.lateral_drift_m;
  // Attitude and height are measured only once the robot stands: a run that ends earlier has no
  // figure for them (null), not a zero that would read as "perfectly level" or "on the ground".
  const bool measured = r.standing_samples > 0;
  const auto figure = [measured](double v) {
    return measured ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
  };
  j["rms_roll_rad"] = figure(m.rms_roll_rad);
  j["rms_pitch_rad"] = figure(m.rms_pitch_rad);
  j["peak_roll_rad"] = figure(m.peak_roll_rad);
  j["peak_pitch_rad"] = figure(m.peak_pitch_rad);
  j["falls"] = m.falls;
  j["min_trunk_height_m"] = figure(m.min_trunk_height_m);
  j["standing_samples"] = r.standing_samples;
  j["seed"] = sc.seed;
  j["steps"] = r.steps;
  j["log_events"] = r.log_events;
  j["us_per_step"] = r.steps > 0 ? 1e6 * r.wall_time_s / static_cast<double>(r.steps) : 0.0;
  j["physics_us_per_step"] =
      r.steps > 0 ? 1e6 * r.physics_wall_s / static_cast<double>(r.steps) : 0.0;
  j["sensors_us_per_step"] =
      r.steps > 0 ? 1e6 * r.sensors_wall_s / static_cast<double>(r.steps) : 0.0;
  j["harness_log_us_per_step"] =
      r.steps > 0 ? 1e6 * r.publish_wall_s / static_cast<double>(r.steps) : 0.0;
  j["controller"] = sc.controller_type;
  j["ik_status"] = r.ik_status;
  // The stand-up reached its poses only if no leg's IK clamped or failed (an unreachable
  // stand_height_m, a foot_radius_m beyond the leg's reach).
  j["stand_up"] = r.ik_status == 0 ? "ok" : "ik_failed";
  j["ik_status_flags"] = ik_flags(r.ik_status);
  j["friction"] = sc.world.physics.friction;
  j["terrain"] = terrain_type_name(sc.world.terrain.type);
  j["stepper"] = sc.world.physics.quickstep ? "quickstep" : "exact";
  j["iterations"] = sc.world.physics.iterations;
  j["sticking_steps"] = sticking_steps;  // exact stepper: steps solved with sticking feet
  j["redone_steps"] = redone_steps;      // and steps redone with LCP contacts (a foot slipped)
  if (!sc.commands.empty()) {
    j["command"] = {{"gait", sc.commands.front().gait},
                    {"speed_mps", sc.commands.front().speed_mps},
                    {"turn_radps", sc.commands.front().turn_radps}};
  }
  // The scenario is valid UTF-8 (the parser checks), so nothing here needs replacing; the
  // handler only makes sure the summary can never throw after a finished run.
  const auto replace = nlohmann::ordered_json::error_handler_t::replace;
  std::cout << (json ? j.dump(-1, ' ', false, replace) : j.dump(2, ' ', false, replace))
            << std::endl;
  if (r.interrupted) {
    std::fprintf(stderr, "bluefoot_sim: stopped by %s at %.3f s of %.3f s; log closed there\n",
                 stop_reason(), m.sim_time_s, sc.duration_s);
    return stop_exit_code();
  }
  return 0;
}
