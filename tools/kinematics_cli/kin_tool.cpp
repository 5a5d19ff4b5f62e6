// bluefoot_kin_tool: the host front end of the kinematics library, behind `tools/bluefoot kin` and
// `tools/bluefoot model` (so that the tools run the firmware's own float32 code, not a copy).
//   bluefoot_kin_tool model
//   bluefoot_kin_tool fk  --leg N --q q1 q2 q3 q4 [--trunk x y z roll pitch yaw]
//   bluefoot_kin_tool ik  --leg N --p x y z --gamma g [--trunk ...] [--frame world|hip]
//   bluefoot_kin_tool cog --q q1 .. q16 [--trunk ...]
// Legs are numbered 1..4 as in the thesis (front-left, rear-left, rear-right, front-right).
// Output is JSON on stdout; usage errors go to stderr with exit code 2.
// Exit codes (the rule of `tools/bluefoot kin`, docs/running.md): 0 = a result was printed; 2 =
// the command line was refused and nothing printed: a usage error, or for fk and cog a number that
// is not finite in float32 (NaN, inf, or beyond +-3.4e38 such as 1e39). ik prints a result for
// every number: one it cannot use (not finite in float32, |gamma| > kGammaLimit_rad) gives the
// status invalid_input, and "ok" is true only when the status is clean AND the foot, by forward
// kinematics of the angles returned, is within kOnTargetTol_m of the target.
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "bluefoot/kinematics/kinematics.h"
#include "json_out.h"
#include "model_json.h"

namespace {

using namespace bluefoot;
using namespace bluefoot::cli;

const char* const kLegNames[kLegCount] = {"front_left", "rear_left", "rear_right", "front_right"};

// gamma is wrapped into (-pi, pi] in double before the float32 IK: beyond this the wrapped angle
// (error about |gamma| * 2.4e-16 / (2 pi)) would no longer be the angle the user meant, and a
// float32 gamma of that size has no fractional part left at all.
constexpr double kGammaLimit_rad = 1e6;
// "ok" needs the foot within this of the target: 0.1 mm, about 1000 float32 round-offs of a leg
// chain, plus the float32 resolution of a far-away target.
constexpr double kOnTargetTol_m = 1e-4;

// A number as float32; false if it is not finite there (NaN, inf, or a double beyond FLT_MAX).
bool finite_f32(double v) {
  return std::isfinite(v) && std::fabs(v) <= static_cast<double>(FLT_MAX);
}

int usage(const std::string& why) {
  std::fprintf(stderr,
               "bluefoot_kin_tool: %s\n"
               "usage: bluefoot_kin_tool model\n"
               "       bluefoot_kin_tool fk --leg N --q q1 q2 q3 q4 [--trunk x y z r p y]\n"
               "       bluefoot_kin_tool ik --leg N --p x y z --gamma g [--trunk ...] "
               "[--frame world|hip]\n"
               "       bluefoot_kin_tool cog --q q1 .. q16 [--trunk ...]\n",
               why.c_str());
  return 2;
}

struct Args {
  std::vector<std::string> words;
  // The n numbers after option `name` (as double); false (and a message) if absent or malformed.
  bool numbers(const char* name, int n, double* out, bool required, std::string& err) const {
    for (size_t k = 0; k < words.size(); ++k) {
      if (words[k] != name) {
        continue;
      }
      for (int i = 0; i < n; ++i) {
        if (k + 1 + i >= words.size()) {
          err = std::string(name) + " needs " + std::to_string(n) + " numbers";
          return false;
        }
        const std::string& w = words[k + 1 + i];
        char* end = nullptr;
        out[i] = std::strtod(w.c_str(), &end);
        if (w.empty() || *end != '\0') {
          err = std::string(name) + ": '" + w + "' is not a number";
          return false;
        }
      }
      if (k + 1 + n < words.size() && words[k + 1 + n].rfind("--", 0) != 0) {
        err = std::string(name) + " takes exactly " + std::to_string(n) + " numbers";
        return false;
      }
      return true;
    }
    if (required) {
      err = std::string(name) + " is required";
    }
    return !required;
  }
  std::string text(const char* name, const char* fallback) const {
    for (size_t k = 0; k + 1 < words.size(); ++k) {
      if (words[k] == name) {
        return words[k + 1];
      }
    }
    return fallback;
  }
};

// The n numbers after `name` as float32. With `finite`, a value that is not finite in float32
// is an error; without, it is passed on (as NaN or inf) for the library to report.
bool floats(const Args& a, const char* name, int n, float* out, bool required, bool finite,
            std::string& err) {
  double v[kJointCount] = {};
  if (!a.numbers(name, n, v, required, err)) {
    return false;
  }
  for (int i = 0; i < n; ++i) {
    if (finite && !finite_f32(v[i])) {
      char got[32];
      std::snprintf(got, sizeof got, "%g", v[i]);
      err = std::string(name) + " needs numbers finite in float32 (|x| <= 3.4e38), got " + got;
      return false;
    }
    const float inf = std::numeric_limits<float>::infinity();
    out[i] = finite_f32(v[i])   ? static_cast<float>(v[i])
             : std::isnan(v[i]) ? std::numeric_limits<float>::quiet_NaN()
             : v[i] > 0         ? inf
                                : -inf;
  }
  return true;
}

bool parse_leg(const Args& a, int& leg, std::string& err) {
  double v = 0;
  if (!a.numbers("--leg", 1, &v, true, err)) {
    return false;
  }
  if (!(v == 1 || v == 2 || v == 3 || v == 4)) {
    err = "--leg must be 1, 2, 3 or 4 (front-left, rear-left, rear-right, front-right)";
    return false;
  }
  leg = static_cast<int>(v) - 1;
  return true;
}

bool parse_trunk(const Args& a, TrunkPose& t, bool finite, std::string& err) {
  float v[6] = {0, 0, 0, 0, 0, 0};
  if (!floats(a, "--trunk", 6, v, false, finite, err)) {
    return false;
  }
  t.position_m = Vec3f(v[0], v[1], v[2]);
  t.rpy_rad = Vec3f(v[3], v[4], v[5]);
  return true;
}

std::string trunk_json(const TrunkPose& t) {
  return "{" + key("position_m") + vec(t.position_m) + ", " + key("rpy_rad") + vec(t.rpy_rad) + "}";
}

std::string points_json(const LegPoints& p) {
  std::string s = "{" + key("joints_m") + "[";
  for (int j = 0; j < kJointsPerLeg; ++j) {
    s += (j ? ", " : "") + vec(p.joint_m[j]);
  }
  return s + "], " + key("foot_m") + vec(p.foot_m) + "}";
}

int cmd_fk(const Args& a) {
  const RobotModel& m = bluefoot_default_model();
  std::string err;
  int leg = 0;
  float q[kJointsPerLeg];
  TrunkPose trunk;
  if (!parse_leg(a, leg, err) || !floats(a, "--q", 4, q, true, true, err) ||
      !parse_trunk(a, trunk, true, err)) {
    return usage(err);
  }
  LegPoints hip, world;
  leg_fk_hip<float>(m, q, hip);
  leg_fk_world<float>(m, leg, trunk, q, world);
  std::printf("{%s%d, %s\"%s\", %s%s, %s%s, %s%s,\n %s%s,\n %s%s}\n", key("leg").c_str(), leg + 1,
              key("leg_name").c_str(), kLegNames[leg], key("q_rad").c_str(), arr(q, 4).c_str(),
              key("gamma_rad").c_str(), num(q[1] + q[2] + q[3]).c_str(), key("trunk").c_str(),
              trunk_json(trunk).c_str(), key("hip_frame").c_str(), points_json(hip).c_str(),
              key("world").c_str(), points_json(world).c_str());
  return 0;
}

std::string status_json(std::uint8_t st) {
  std::string s = "[";
  const char* sep = "";
  const struct {
    std::uint8_t bit;
    const char* name;
  } flags[] = {{kIkOutOfReach, "out_of_reach"},
               {kIkJointLimit, "joint_limit"},
               {kIkInvalidInput, "invalid_input"}};
  for (const auto& f : flags) {
    if (st & f.bit) {
      s += std::string(sep) + "\"" + f.name + "\"";
      sep = ", ";
    }
  }
  return s + "]";
}

int cmd_ik(const Args& a) {
  const RobotModel& m = bluefoot_default_model();
  std::string err;
  int leg = 0;
  float p[3];
  double gamma_in = 0;
  TrunkPose trunk;
  if (!parse_leg(a, leg, err) || !floats(a, "--p", 3, p, true, false, err) ||
      !a.numbers("--gamma", 1, &gamma_in, true, err) || !parse_trunk(a, trunk, false, err)) {
    return usage(err);
  }
  // Wrapped in double (exact for |gamma| <= kGammaLimit_rad); beyond: no usable angle (NaN, which
  // the IK reports as invalid_input).
  const float gamma = std::fabs(gamma_in) <= kGammaLimit_rad
                          ? static_cast<float>(std::remainder(gamma_in, 2.0 * M_PI))
                          : std::numeric_limits<float>::quiet_NaN();
  const std::string frame = a.text("--frame", "world");
  if (frame != "world" && frame != "hip") {
    return usage("--frame must be world or hip");
  }
  const Vec3f target(p[0], p[1], p[2]);
  const IkResult r = frame == "hip" ? leg_ik_hip<float>(m, target, gamma)
                                    : leg_ik_world<float>(m, leg, trunk, target, gamma);
  // r.foot_m is the forward kinematics of r.q_rad: "ok" only if it is where it was asked to be.
  const double error_m = static_cast<double>((r.foot_m - target).norm());
  const double far_m = static_cast<double>(target.cwiseAbs().maxCoeff());
  const bool on_target = std::isfinite(error_m) &&
                         error_m <= kOnTargetTol_m + 8.0 * static_cast<double>(FLT_EPSILON) * far_m;
  const bool ok = r.status == kIkOk && on_target;
  std::printf(
      "{%s%d, %s\"%s\", %s\"%s\", %s%s, %s%s, %s%s,\n %s%s, %s%d, %s%s, %s%s, %s%s,\n %s%s, "
      "%s%s}\n",
      key("leg").c_str(), leg + 1, key("leg_name").c_str(), kLegNames[leg], key("frame").c_str(),
      frame.c_str(), key("target_m").c_str(), vec(target).c_str(), key("gamma_rad").c_str(),
      num(gamma).c_str(), key("trunk").c_str(), trunk_json(trunk).c_str(), key("q_rad").c_str(),
      arr(r.q_rad, 4).c_str(), key("status").c_str(), r.status, key("status_flags").c_str(),
      status_json(r.status).c_str(), key("on_target").c_str(), on_target ? "true" : "false",
      key("ok").c_str(), ok ? "true" : "false", key("foot_m").c_str(), vec(r.foot_m).c_str(),
      key("error_m").c_str(), num(error_m).c_str());
  return 0;
}

int cmd_cog(const Args& a) {
  const RobotModel& m = bluefoot_default_model();
  std::string err;
  float q[kJointCount];
  TrunkPose trunk;
  if (!floats(a, "--q", kJointCount, q, true, true, err) || !parse_trunk(a, trunk, true, err)) {
    return usage(err);
  }
  float total = 0;
  const Vec3f cog = robot_cog_world<float>(m, trunk, q, &total);
  std::printf("{%s%s, %s%s, %s%s, %s%s}\n", key("cog_m").c_str(), vec(cog).c_str(),
              key("total_mass_kg").c_str(), num(total).c_str(), key("trunk").c_str(),
              trunk_json(trunk).c_str(), key("q_rad").c_str(), arr(q, kJointCount).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    return usage("no command");
  }
  Args a;
  for (int k = 2; k < argc; ++k) {
    a.words.emplace_back(argv[k]);
  }
  const std::string cmd = argv[1];
  if (cmd == "model") {
    std::fputs(model_json(bluefoot_default_model()).c_str(), stdout);
    return 0;
  }
  if (cmd == "fk") {
    return cmd_fk(a);
  }
  if (cmd == "ik") {
    return cmd_ik(a);
  }
  if (cmd == "cog") {
    return cmd_cog(a);
  }
  return usage("unknown command '" + cmd + "'");
}
