// bluefoot_sim: runs one scenario headless and prints its summary (tools/bluefoot sim drives it).
//   bluefoot_sim --scenario FILE [--duration S] [--seed N] [--log FILE] [--friction MU]
//                [--gait walk|trot] [--speed MPS] [--turn RADPS] [--stepper quickstep|exact]
//                [--iterations N] [--progress] [--json] [--no-sensors]
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "run/lower_brain_sil.h"
#include "run/simulation.h"
#include "scenario/scenario.h"

namespace {

int usage(const char* why) {
  std::fprintf(
      stderr,
      "bluefoot_sim: %s\nusage: bluefoot_sim --scenario FILE [--duration S] [--seed N] "
      "[--log FILE] [--friction MU] [--gait walk|trot] [--speed MPS] [--turn RADPS] "
      "[--stepper quickstep|exact] [--iterations N] [--progress] [--json] [--no-sensors]\n",
      why);
  return 2;
}

bool parse_double(const char* s, double& out) {
  char* end = nullptr;
  out = std::strtod(s, &end);
  return end != s && *end == '\0' && std::isfinite(out);
}

// A seed is an integer in [0, INT64_MAX] (the scenario file's range), taken exactly: a double
// would round seeds above 2^53 and make those above 2^64 undefined.
bool parse_seed(const char* s, uint64_t& out) {
  if (*s < '0' || *s > '9') {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s, &end, 10);
  if (errno != 0 || *end != '\0' || v > static_cast<unsigned long long>(INT64_MAX)) {
    return false;
  }
  out = static_cast<uint64_t>(v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bluefoot::sim;
  std::string scenario_path, log_path, gait;
  // No sentinel values: "--duration -1" or "--friction -1" must be refused, not read as "not
  // given".
  double duration = 0, friction = 0, speed = 0, turn = 0;
  bool have_duration = false, have_friction = false;
  uint64_t seed = 0;
  bool have_seed = false;
  std::string stepper;
  double iterations = -1;
  bool have_speed = false, have_turn = false, progress = false, json = false, sensors = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) {
        std::exit(usage((std::string(name) + " needs a value").c_str()));
      }
      return argv[++i];
    };
    auto number = [&](const char* name, double& out) {
      if (!parse_double(value(name), out)) {
        std::exit(usage((std::string(name) + " needs a finite number").c_str()));
      }
    };
    if (a == "--scenario") {
      scenario_path = value("--scenario");
    } else if (a == "--log") {
      log_path = value("--log");
    } else if (a == "--duration") {
      number("--duration", duration);
      have_duration = true;
    } else if (a == "--seed") {
      if (!parse_seed(value("--seed"), seed)) {
        return usage("--seed needs an integer in 0..9223372036854775807");
      }
      have_seed = true;
    } else if (a == "--friction") {
      number("--friction", friction);
      have_friction = true;
    } else if (a == "--speed") {
      number("--speed", speed);
      have_speed = true;
    } else if (a == "--turn") {
      number("--turn", turn);
      have_turn = true;
    } else if (a == "--gait") {
      gait = value("--gait");
      if (gait != "walk" && gait != "trot") {
        return usage("--gait must be walk or trot");
      }
    } else if (a == "--stepper") {
      stepper = value("--stepper");
      if (stepper != "quickstep" && stepper != "exact") {
        return usage("--stepper must be quickstep or exact");
      }
    } else if (a == "--iterations") {
      number("--iterations", iterations);
      if (iterations < 1 || iterations > 1000) {
        return usage("--iterations must be in 1..1000");
      }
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
    return 3;
  }
  if (have_duration) {
    if (!(duration > 0)) {
      return usage("--duration must be > 0");
    }
    sc.duration_s = duration;
  }
  if (have_seed) {
    sc.seed = seed;
  }
  if (!stepper.empty()) {
    sc.world.physics.quickstep = stepper == "quickstep";
  }
  if (iterations > 0) {
    sc.world.physics.iterations = static_cast<int>(iterations);
  }
  if (have_friction) {
    if (friction < 0) {
      return usage("--friction must be >= 0");
    }
    sc.world.physics.friction = friction;
  }
  if (!gait.empty() || have_speed || have_turn) {
    // The command overrides replace the scenario's command sequence by one segment.
    CommandSegment seg = sc.commands.empty() ? CommandSegment{} : sc.commands.front();
    seg.time_s = 0.0;
    if (!gait.empty())
      seg.gait = gait;
    if (have_speed)
      seg.speed_mps = speed;
    if (have_turn)
      seg.turn_radps = turn;
    sc.commands = {seg};
  }
  RunOptions opt;
  opt.log_path = log_path;
  opt.sensors = sensors;
  if (progress) {
    opt.progress = [](double t, double total) {
      std::fprintf(stderr, "progress %.3f %.3f\n", t, total);
      std::fflush(stderr);
    };
  }
  RunSummary r;
  int64_t sticking_steps = 0;
  int64_t redone_steps = 0;
  nlohmann::ordered_json lower_brain = LowerBrainSil::empty_report();
  {
    Simulation sim(sc, opt);
    // controller type lower_brain: the lower brain application on the simulated TM4C moves the
    // servos (docs/lower_brain.md), fed by the simulated ground station and RM48.
    std::unique_ptr<LowerBrainSil> lb;
    if (sc.controller_type == "lower_brain") {
      lb = std::make_unique<LowerBrainSil>(sim);
    }
    r = sim.run();
    sticking_steps = sim.world().sticking_steps();
    redone_steps = sim.world().redone_steps();
    if (lb) {
      lower_brain = lb->report();
    }
  }  // the log is closed here
  const auto& m = r.metrics;
  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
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
  j["servo_cycle_hz"] = lower_brain["servo_cycle_hz"];
  j["safety_events"] = lower_brain["safety_events"];
  j["links"] = lower_brain["links"];
  if (json) {
    std::cout << j.dump() << std::endl;
  } else {
    std::cout << j.dump(2) << std::endl;
  }
  return 0;
}
