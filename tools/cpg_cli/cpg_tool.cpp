// bluefoot_cpg_tool: the host build of the firmware's CPG library run alone, behind
// `tools/bluefoot cpg` (tools/bluefoot_cli/commands/cpg.py).
//   bluefoot_cpg_tool --gait trot|walk [--seed N] [--duration S] [--speed V]
//                     [--switch-at S --to trot|walk] [--trace]
// Starts from a seeded random state (every y uniform in [-2, 2], std::mt19937_64 and
// std::uniform_real_distribution<double>, y1 then y2 per leg FL, RL, RR, FR), steps the CPG at
// the motion brain's 100 Hz, and prints JSON: per gait segment the settled phase offsets (FL, RL,
// RR, FR relative to FL, in [0, 1)), the lock time (after which every offset stays within 0.02 of
// its final value; cpg_lock.h), the amplitude and the period measured from the run.
// Usage errors go to stderr with exit code 2.
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "bluefoot/cpg/cpg.h"
#include "bluefoot/cpg/cpg_lock.h"
#include "bluefoot/cpg/cpg_model.h"

namespace {

using namespace bluefoot;
using namespace bluefoot::cpg;

constexpr double kDt = 0.01;         // the motion brain's period [s]
constexpr double kTolerance = 0.02;  // issue 10's lock tolerance [cycles]

int usage(const std::string& why) {
  std::fprintf(stderr,
               "bluefoot_cpg_tool: %s\n"
               "usage: bluefoot_cpg_tool --gait trot|walk [--seed N] [--duration S] "
               "[--speed V] [--switch-at S --to trot|walk] [--trace]\n",
               why.c_str());
  return 2;
}

bool parse_gait(const std::string& s, Gait& g) {
  if (s == "trot") {
    g = Gait::kTrot;
  } else if (s == "walk") {
    g = Gait::kWalk;
  } else {
    return false;
  }
  return true;
}

const char* gait_name(Gait g) {
  return g == Gait::kWalk ? "walk" : "trot";
}

std::string num(double v) {
  if (!std::isfinite(v)) {
    return "null";
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

struct Sample {
  double phase[kLegs];
  double y1[kLegs];
  double y2[kLegs];
};

// The report of one gait segment [first, last) of the run.
std::string segment_json(const std::vector<Sample>& run, int first, int last, Gait g,
                         const CpgModel& m, double speed, double t0) {
  const int n = last - first;
  const double nominal_period =
      1.0 / static_cast<double>(cpg_frequency_hz(m, static_cast<float>(speed), 0.0f));
  // Period: mean interval of FL's touch-downs (y2 from > 0 to <= 0, interpolated) over the last
  // half of the segment.
  std::vector<double> td;
  for (int k = first + 1; k < last; ++k) {
    const double a = run[k - 1].y2[0], b = run[k].y2[0];
    if (k - first >= n / 2 && a > 0.0 && b <= 0.0) {
      td.push_back((k - 1 + a / (a - b)) * kDt);
    }
  }
  const double period = td.size() >= 2
                            ? (td.back() - td.front()) / static_cast<double>(td.size() - 1)
                            : std::numeric_limits<double>::quiet_NaN();
  // Lock analysis with a window of one measured period (the nominal one if it could not be
  // measured).
  const double w_period = std::isfinite(period) ? period : nominal_period;
  const int window = static_cast<int>(w_period / kDt + 0.5);
  std::vector<double> phases(static_cast<size_t>(n) * kLegs), work(phases.size());
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < kLegs; ++i) {
      phases[static_cast<size_t>(k) * kLegs + i] = run[first + k].phase[i];
    }
  }
  const LockResultT<double> lock = cpg_lock_analysis<double>(
      reinterpret_cast<const double(*)[kLegs]>(phases.data()), n, kDt, window, kTolerance,
      reinterpret_cast<double(*)[kLegs]>(work.data()));
  // Amplitude: mean radius over the last period, all legs.
  double amp = 0.0;
  int count = 0;
  for (int k = std::max(first, last - window); k < last; ++k) {
    for (int i = 0; i < kLegs; ++i) {
      amp += std::hypot(run[k].y1[i], run[k].y2[i]);
      ++count;
    }
  }
  amp /= count > 0 ? count : 1;
  std::string s = "{\"gait\": \"" + std::string(gait_name(g)) + "\", \"start_s\": " + num(t0) +
                  ", \"phase_offsets\": [";
  for (int i = 0; i < kLegs; ++i) {
    // Printed to 1e-6 cycles, wrapped into [0, 1) after rounding (0.9999999 is 0).
    const double r = std::round(lock.offsets[i] * 1e6) / 1e6;
    s += (i ? ", " : "") + num(r >= 1.0 ? r - 1.0 : r);
  }
  s += "], \"pattern\": [";
  for (int i = 0; i < kLegs; ++i) {
    s += (i ? ", " : "") + num(static_cast<double>(kGaitPhaseOffsets[static_cast<int>(g)][i]));
  }
  s += "], \"lock_time_s\": " + (lock.locked ? num(lock.lock_time_s) : std::string("null")) +
       ", \"locked\": " + (lock.locked ? "true" : "false") + ", \"amplitude\": " + num(amp) +
       ", \"period_s\": " + num(period) + ", \"nominal_period_s\": " + num(nominal_period) +
       ", \"duty_factor\": " + num(static_cast<double>(m.duty_factor[static_cast<int>(g)])) + "}";
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::string gait_s, to_s;
  double duration = 30.0, speed = 0.1, switch_at = -1.0;
  std::uint64_t seed = 1;
  bool trace = false;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const bool has_value = k + 1 < argc;
    char* end = nullptr;
    if (a == "--trace") {
      trace = true;
    } else if (!has_value) {
      return usage(a + " needs a value");
    } else if (a == "--gait") {
      gait_s = argv[++k];
    } else if (a == "--to") {
      to_s = argv[++k];
    } else if (a == "--seed") {
      const std::string v = argv[++k];
      errno = 0;
      const unsigned long long x = std::strtoull(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || v[0] == '-' || errno == ERANGE) {
        return usage("--seed: '" + v + "' is not an integer in 0 .. 2^64 - 1");
      }
      seed = x;
    } else if (a == "--duration" || a == "--speed" || a == "--switch-at") {
      const std::string v = argv[++k];
      const double x = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !std::isfinite(x)) {
        return usage(a + ": '" + v + "' is not a finite number");
      }
      (a == "--duration" ? duration : a == "--speed" ? speed : switch_at) = x;
    } else {
      return usage("unknown option " + a);
    }
  }
  Gait gait, to = Gait::kTrot;
  if (!parse_gait(gait_s, gait)) {
    return usage("--gait must be trot or walk");
  }
  const bool do_switch = switch_at >= 0.0;
  if (do_switch != !to_s.empty()) {
    return usage("--switch-at and --to go together");
  }
  if (do_switch && !parse_gait(to_s, to)) {
    return usage("--to must be trot or walk");
  }
  if (!(duration > 0.0) || duration > 3600.0) {
    return usage("--duration must be in (0, 3600] s");
  }
  if (speed < 0.0 || speed > 1.0) {
    return usage("--speed must be in [0, 1] m/s");
  }
  const CpgModel m = cpg_default_model(bluefoot_default_model());
  const double period =
      1.0 / static_cast<double>(cpg_frequency_hz(m, static_cast<float>(speed), 0.0f));
  // Each segment needs at least four periods: one for the window, two to call it locked.
  const double first_len = do_switch ? switch_at : duration;
  if (first_len < 4.0 * period || (do_switch && duration - switch_at < 4.0 * period)) {
    return usage("each gait needs at least 4 periods (" + num(4.0 * period) + " s at this speed)");
  }

  CpgState s;
  cpg_reset(m, s, gait, 0.0f);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < kLegs; ++i) {
    s.y1[i] = static_cast<float>(u(rng));
    s.y2[i] = static_cast<float>(u(rng));
  }
  CpgInput in;
  in.gait = gait;
  in.speed_mps = static_cast<float>(speed);
  const int n = static_cast<int>(duration / kDt + 0.5);
  const int n_switch = do_switch ? static_cast<int>(switch_at / kDt + 0.5) : n;
  std::vector<Sample> run(static_cast<size_t>(n));
  CpgOutput o;
  for (int k = 0; k < n; ++k) {
    if (k >= n_switch) {
      in.gait = to;
    }
    cpg_update(m, s, in, static_cast<float>(kDt), o);
    for (int i = 0; i < kLegs; ++i) {
      run[k].phase[i] = o.phase[i];
      run[k].y1[i] = o.y1[i];
      run[k].y2[i] = o.y2[i];
    }
  }
  std::string out = "{\"seed\": " + std::to_string(seed) + ", \"duration_s\": " + num(duration) +
                    ", \"speed_mps\": " + num(speed) + ", \"dt_s\": " + num(kDt) +
                    ", \"frequency_hz\": " + num(static_cast<double>(o.frequency_hz)) +
                    ",\n \"initial\": " + segment_json(run, 0, n_switch, gait, m, speed, 0.0);
  if (do_switch) {
    out += ",\n \"after_switch\": " + segment_json(run, n_switch, n, to, m, speed, n_switch * kDt);
  }
  if (trace) {
    out += ",\n \"trace\": {\"y1\": [";
    for (int k = 0; k < n; ++k) {
      out += std::string(k ? ", " : "") + "[" + num(run[k].y1[0]) + ", " + num(run[k].y1[1]) +
             ", " + num(run[k].y1[2]) + ", " + num(run[k].y1[3]) + "]";
    }
    out += "], \"y2\": [";
    for (int k = 0; k < n; ++k) {
      out += std::string(k ? ", " : "") + "[" + num(run[k].y2[0]) + ", " + num(run[k].y2[1]) +
             ", " + num(run[k].y2[2]) + ", " + num(run[k].y2[3]) + "]";
    }
    out += "]}";
  }
  out += ",\n \"rejected_inputs\": " + std::to_string(s.rejected_inputs) +
         ", \"state_resets\": " + std::to_string(s.state_resets) + "}\n";
  std::fputs(out.c_str(), stdout);
  return 0;
}
