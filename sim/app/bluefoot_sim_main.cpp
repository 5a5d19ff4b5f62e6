// bluefoot_sim: runs one scenario headless and prints its summary (tools/bluefoot sim drives it).
//   bluefoot_sim --scenario FILE [--duration S] [--seed N] [--log FILE] [--friction MU]
//                [--gait walk|trot] [--speed MPS] [--turn RADPS] [--stepper quickstep|exact]
//                [--iterations N] [--progress] [--json] [--no-sensors]
//                [--multiprocess [--lcm-url URL]]
// --multiprocess: the lower brain and the motion brain run as two more processes of this program
// (--lockstep-node NAME, started by it) in lockstep over LCM UDP multicast (docs/simulator.md).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/multiprocess.h"
#include "bluefoot/kinematics/types.h"
#include "bluefoot/params/param_table.h"
#include "firmware/firmware_rig.h"
#include "harness/lockstep.h"
#include "run/attitude_monitor.h"
#include "run/lockstep_sim.h"
#include "run/lower_brain_sil.h"
#include "run/simulation.h"
#include "scenario/scenario.h"
#include "support/stop_request.h"

namespace {

using bluefoot::sim::AttitudeMonitor;
using bluefoot::sim::FirmwareRig;

// The value of --param NAME=VALUE: a whole finite decimal number, nothing after it.
bool parse_param_value(const char* text, double& out) {
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text, &end);
  return end != text && *end == '\0' && errno == 0 && std::isfinite(out);
}
using bluefoot::sim::GaitFigures;

// The motion brain's own account of the run: its state, fault, counters, the link's decoder.
nlohmann::ordered_json firmware_json(const FirmwareRig& rig) {
  const auto& a = rig.app();
  const auto& c = a.counters();
  const auto& s = a.script_counters();
  const auto& g = a.guard_counters();
  const auto& d = a.tm4c_decoder();
  nlohmann::ordered_json j;
  j["state"] = bluefoot::apps::motion_state_name(a.state());
  j["fault"] = bluefoot::apps::fault_reason_name(a.fault_reason());
  j["steps"] = c.steps;
  j["feedback_packets"] = c.feedback_packets;
  j["script_packets"] = c.script_packets;
  j["scripts_accepted"] = s.accepted;
  j["scripts_rejected"] = s.rejected;
  j["script_last_error"] = bluefoot::script::script_error_name(s.last_error);
  j["frames_sent"] = c.frames_sent;
  j["bytes_refused"] = c.bytes_refused;
  j["faults"] = c.faults;
  j["ik_limited_steps"] = c.ik_limited_steps;
  j["guard_range_clamps"] = g.range_clamps;
  j["guard_rate_clamps"] = g.rate_clamps;
  j["guard_non_finite"] = g.non_finite;
  j["rm48_rx"] = {{"delivered", d.delivered},
                  {"bad_crc", d.bad_crc},
                  {"bad_header_crc", d.bad_header_crc},
                  {"seq_gaps", d.seq_gaps},
                  {"discarded_bytes", d.discarded_bytes}};
  const auto& lb = rig.lower_brain().app().counters();
  j["tm4c_commands_received"] = lb.rm48.accepted;
  j["tm4c_scripts_sent"] = lb.scripts_routed;
  j["app_us_per_step"] = c.steps > 0 ? 1e6 * rig.app_wall_s() / c.steps : 0.0;
  j["app_wall_s"] = rig.app_wall_s();
  return j;
}

// Exit codes (docs/running.md): 0 the run finished; 2 the command line is wrong (an unknown
// option, a missing value, an override the scenario key would refuse); 3 the scenario is refused
// (nothing ran); 4 the log cannot be opened (nothing ran) or written (the run stopped); 5 the run
// stopped because the world diverged.
constexpr int kExitUsage = 2;
constexpr int kExitScenario = 3;
constexpr int kExitLog = 4;
constexpr int kExitDiverged = 5;
// 6: a multi-process run lost its lockstep (a node did not answer or ended): kExitLockstep.

int usage(const char* why) {
  std::fprintf(stderr,
               "bluefoot_sim: %s\nusage: bluefoot_sim --scenario FILE [--duration S] [--seed N] "
               "[--log FILE] [--friction MU] [--gait walk|trot] [--speed MPS] [--turn RADPS] "
               "[--stepper quickstep|exact] [--iterations N] [--progress] [--json] [--no-sensors] "
               "[--multiprocess [--lcm-url URL]]\n",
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

// The summary of a run (`sim --json`): the world's metrics, the motion brain's and the lower
// brain's accounts, the EKF's attitude against the truth (`att`, may be null). Also called
// before the first step (a multi-process run's baseline).
nlohmann::ordered_json summary_json(const bluefoot::sim::Scenario& sc,
                                    const bluefoot::sim::RunSummary& r,
                                    bluefoot::sim::Simulation& sim, const AttitudeMonitor* att) {
  using namespace bluefoot::sim;
  GaitFigures gf;
  double att_rms = std::nan(""), att_drift = std::nan("");  // issue 9: EKF against truth
  if (att != nullptr) {
    att_rms = att->metrics().attitude_rms_error_rad();
    att_drift = att->metrics().yaw_drift_radpm();
  }
  nlohmann::ordered_json firmware;
  nlohmann::ordered_json lower_brain = LowerBrainSil::empty_report();
  // The motion brain in SIL (scenario controller `type: firmware`).
  if (FirmwareRig* rig = sim.firmware()) {
    gf = rig->gait_figures();
    firmware = firmware_json(*rig);
    // The lower brain on the simulated TM4C (docs/lower_brain.md): bus rate, safety, links.
    lower_brain = rig->lower_brain().report();
  }
  const int64_t sticking_steps = sim.world().sticking_steps();
  const int64_t redone_steps = sim.world().redone_steps();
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
  if (!firmware.is_null()) {
    j["gait"] = gf.gait;
    j["phase_offsets"] =
        gf.have_phases ? nlohmann::ordered_json(gf.phase_offsets) : nlohmann::ordered_json(nullptr);
    j["duty_factor"] = gf.duty_factor;
    j["stride_frequency_hz"] = gf.stride_frequency_hz;
    j["mean_yaw_rate_radps"] = gf.mean_yaw_rate_radps;
    j["forward_speed_mps"] = gf.forward_speed_mps;
    j["lateral_speed_mps"] = gf.lateral_speed_mps;
    j["path_length_m"] = gf.path_length_m;
    const auto num_or_null = [](double v) {
      return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
    };
    j["attitude_rms_error_rad"] = num_or_null(att_rms);
    j["yaw_drift_radpm"] = num_or_null(att_drift);
    j["energy_J"] = gf.energy_J;
    j["energy_total_J"] = gf.energy_total_J;
    j["cost_of_transport"] = gf.path_length_m > 0.01 ? nlohmann::ordered_json(gf.cost_of_transport)
                                                     : nlohmann::ordered_json(nullptr);
    j["gait_window_s"] = gf.window_s;
    j["stance_slip_mps"] = gf.stance_slip_mps;
    j["firmware"] = firmware;
  }
  j["servo_cycle_hz"] = lower_brain["servo_cycle_hz"];
  j["safety_events"] = lower_brain["safety_events"];
  j["links"] = lower_brain["links"];
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::pair<std::string, double>> param_overrides;
  using namespace bluefoot::sim;
  // SIGTERM/SIGINT/SIGHUP or the parent's death end the run at the next step: the log is closed
  // complete up to there and the summary says "interrupted" (issue 14, docs/running.md).
  install_stop_handlers();
  std::string scenario_path, log_path;
  // The overrides are kept as typed and checked by the scenario keys' own readers.
  ScenarioOverrides over;
  bool progress = false, json = false, sensors = true, multiprocess = false;
  std::string node_name, lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::vector<std::string> node_args;  // what a node is started with: the same scenario
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a != "--multiprocess" && a != "--progress" && a != "--json" && a != "--log") {
      node_args.emplace_back(a);
    }
    auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) {
        std::exit(usage((std::string(name) + " needs a value").c_str()));
      }
      ++i;
      if (std::string(argv[i - 1]) != "--log") {
        node_args.emplace_back(argv[i]);
      }
      return argv[i];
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
    } else if (a == "--multiprocess") {
      multiprocess = true;
    } else if (a == "--lockstep-node") {  // internal: started by --multiprocess
      node_name = value("--lockstep-node");
      if (std::find(multiprocess_nodes().begin(), multiprocess_nodes().end(), node_name) ==
          multiprocess_nodes().end()) {
        return usage(("--lockstep-node " + node_name + ": not a node processor").c_str());
      }
    } else if (a == "--lcm-url") {
      lcm_url = value("--lcm-url");
    } else if (a == "--param") {
      // --param NAME=VALUE: a firmware parameter (docs/parameters.md), range-checked.
      const std::string nv = value("--param");
      const size_t eq = nv.find('=');
      double v = 0.0;
      std::string name = eq == std::string::npos ? nv : nv.substr(0, eq);
      if (name.find('.') == std::string::npos)
        name = "motion_brain." + name;
      const bluefoot::params::ParamInfo* info = bluefoot::params::param_find(name.c_str());
      if (eq == std::string::npos || info == nullptr ||
          !parse_param_value(nv.c_str() + eq + 1, v) ||
          !bluefoot::params::param_in_range(*info, static_cast<float>(v))) {
        return usage(("--param " + nv + ": no such parameter or value out of its range").c_str());
      }
      param_overrides.emplace_back(name, v);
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
  for (const auto& p : param_overrides) {
    sc.firmware_params.push_back(p);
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
  const bool multi = multiprocess || !node_name.empty();
  if (multi && (lcm_url.rfind("udpm://", 0) != 0 || !lcm_url_is_local(lcm_url))) {
    return usage(("--lcm-url must be udpm:// with ttl=0, got " + lcm_url).c_str());
  }
  if (multi && sc.controller_type == "stand") {
    // The stand-up test controller writes the world's goals directly: there is no processor.
    std::fprintf(stderr,
                 "bluefoot_sim: %s: key 'controller': --multiprocess runs the applications "
                 "(type firmware or lower_brain), got %s\n",
                 sc.source.c_str(), sc.controller_type.c_str());
    return kExitScenario;
  }
  std::unique_ptr<lcm::LCM> net;
  if (multi) {
    net = std::make_unique<lcm::LCM>(lcm_url);
    if (!net->good()) {
      std::fprintf(stderr, "bluefoot_sim: cannot open LCM at %s\n", lcm_url.c_str());
      return kExitLockstep;
    }
  }
  const std::vector<std::string>& nodes = multiprocess_nodes();
  assign_lockstep_role(opt, node_name, multiprocess, nodes, net.get());
  RunSummary r;
  nlohmann::ordered_json j;
  try {
    Simulation sim(sc, opt);
    // The EKF's attitude as an ODROID receives it (Rm48ToOdroid bytes) against the truth.
    std::unique_ptr<AttitudeMonitor> att;
    if (sc.controller_type == "firmware" && node_name.empty()) {
      att = std::make_unique<AttitudeMonitor>(sim);
    }
    const auto summarize = [&](const RunSummary& rs) {
      return summary_json(sc, rs, sim, att.get());
    };
    if (!node_name.empty()) {
      return run_multiprocess_node(sim, *net, node_name, summarize);
    }
    if (!multiprocess) {
      r = sim.run();
      j = summarize(r);
    } else {
      const int rc = run_multiprocess_master(sim, *net, nodes, node_args, summarize, r, j);
      if (rc != 0) {
        return rc;
      }
    }
  } catch (const ScenarioError& e) {  // refused by the world before it ran (start overlaps)
    std::fprintf(stderr, "bluefoot_sim: %s\n", e.what());
    return kExitScenario;
  } catch (const SimulationError& e) {  // no summary: the run did not finish
    std::fprintf(stderr, "bluefoot_sim: %s\n", e.what());
    return e.kind() == SimulationError::Kind::kLog        ? kExitLog
           : e.kind() == SimulationError::Kind::kLockstep ? kExitLockstep
                                                          : kExitDiverged;
  }  // the log is closed here
  const auto& m = r.metrics;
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
