// In-process fuzz of the interpreter (the brief: fuzz by calling the parser directly). Seeded
// mutations of valid scripts and random bytes: no crash (the host-asan preset runs this under
// ASan + UBSan), every line either accepted or counted once as a rejection, and every accepted
// command inside the limits and finite.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "bluefoot/script/script.h"

namespace bluefoot::script {
namespace {

constexpr ScriptLimits kLimits{0.3f, 1.0f, 0.08f, 0.16f, 0.3f, 0.5f};

struct Check {
  uint32_t accepted = 0;
  bool ok = true;
};

void check(void* ctx, const ScriptCommand& c) {
  auto* k = static_cast<Check*>(ctx);
  ++k->accepted;
  const bool finite = std::isfinite(c.vx_mps) && std::isfinite(c.vy_mps) &&
                      std::isfinite(c.wz_radps) && std::isfinite(c.height_m) &&
                      std::isfinite(c.pose_rad[0]) && std::isfinite(c.pose_rad[1]) &&
                      std::isfinite(c.pose_rad[2]);
  const bool in = std::fabs(c.vx_mps) <= kLimits.max_speed_mps &&
                  std::fabs(c.vy_mps) <= kLimits.max_speed_mps &&
                  std::fabs(c.wz_radps) <= kLimits.max_turn_radps &&
                  (c.verb != ScriptVerb::kHeight ||
                   (c.height_m >= kLimits.min_height_m && c.height_m <= kLimits.max_height_m)) &&
                  std::fabs(c.pose_rad[0]) <= kLimits.max_tilt_rad &&
                  std::fabs(c.pose_rad[1]) <= kLimits.max_tilt_rad &&
                  std::fabs(c.pose_rad[2]) <= kLimits.max_yaw_rad;
  k->ok = k->ok && finite && in && c.verb != ScriptVerb::kNone;
}

TEST(ScriptFuzz, MutatedAndRandomScriptsNeverCrashAndAreAccounted) {
  const char* seeds[] = {"walk vx=0.10 vy=0 wz=0.3 gait=trot",
                         "stand",
                         "sit",
                         "height 0.14",
                         "pose 0.1 -0.1 0.2",
                         "gait walk",
                         "walk wz=-0.3;stop\n# x",
                         "off\nwalk vx=.05e0"};
  const char alphabet[] = "walkstndoffgaitpose vxyz=0123456789.-+eE#;\n\t\r";
  std::mt19937_64 rng(20261215);
  uint64_t lines_total = 0, accepted_total = 0;
  for (int iter = 0; iter < 200000; ++iter) {
    std::string s = seeds[rng() % (sizeof(seeds) / sizeof(seeds[0]))];
    const int edits = 1 + static_cast<int>(rng() % 6);
    for (int e = 0; e < edits; ++e) {
      const size_t pos = s.empty() ? 0 : rng() % (s.size() + 1);
      const int kind = static_cast<int>(rng() % 4);
      char c = (rng() % 4 == 0) ? static_cast<char>(rng() % 256)
                                : alphabet[rng() % (sizeof(alphabet) - 1)];
      if (kind == 0) {
        s.insert(pos, 1, c);
      } else if (kind == 1 && pos < s.size()) {
        s.erase(pos, 1);
      } else if (kind == 2 && pos < s.size()) {
        s[pos] = c;
      } else {
        s.insert(pos, s.substr(0, rng() % (s.size() + 1)));
      }
    }
    if (s.size() > 200)
      s.resize(200);
    Check k;
    ScriptInterpreter interp(kLimits, &check, &k);
    interp.run(s.data(), s.size());
    const ScriptCounters& c = interp.counters();
    ASSERT_TRUE(k.ok) << "accepted an out-of-range or non-finite command from: " << s;
    ASSERT_EQ(c.accepted, k.accepted);
    ASSERT_EQ(c.accepted + c.rejected, c.lines);
    uint32_t by = 0;
    for (uint32_t n : c.by_error)
      by += n;
    ASSERT_EQ(by, c.rejected);
    lines_total += c.lines;
    accepted_total += c.accepted;
  }
  // The mutations must exercise both paths, or the fuzz proves nothing.
  EXPECT_GT(accepted_total, lines_total / 20);
  EXPECT_LT(accepted_total, lines_total);
}

}  // namespace
}  // namespace bluefoot::script
