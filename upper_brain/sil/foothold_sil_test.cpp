// Given footholds in SIL (docs/gait.md, "Given footholds"): a scripted ODROID on the simulated
// USB-serial line (odroid_rm48) sends Table 8 packets to the real motion brain while it trots at
// 0.1 m/s. A first run sends only the command; the next ones give, for each leg's next touch-down,
// the first run's foothold moved by a known offset (in O_0, from the RM48's own state packets),
// or a far, a stale or a NaN one. The true feet (the simulated joints' forward kinematics on the
// true trunk) must land moved by the offset, and the rejections be counted with the walk
// untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "bluefoot/exi/frame.h"
#include "bluefoot/exi/packets.h"
#include "bluefoot/kinematics/kinematics.h"
#include "firmware/firmware_rig.h"
#include "link/rm48_link.h"
#include "run/simulation.h"
#include "scenario/scenario.h"
#include "sil/odroid_devices.h"

namespace bluefoot::upper {
namespace {

enum class Mode { kNone, kOffset, kFar, kStale, kNan };

struct FootRun {
  std::vector<Eigen::Vector3f> planned[kLegCount];  ///< touch-down targets, walk's first frame
  std::vector<Eigen::Vector3d>
      truth[kLegCount];  ///< true feet 60 ms after each touch-down, trunk heading frame
  apps::MotionCounters counters{};
  uint32_t bad_value = 0;  ///< frames the RM48's decoder dropped for a non-finite float
  int falls = 0;
};

constexpr double kDuration_s = 8.0;  // the trot starts at about 3.1 s: ~7 strides
constexpr int64_t kSettle_us = 60000;

Eigen::Vector3d true_foot(const sim::World& w, int leg) {
  const Eigen::Isometry3d T = w.trunk_pose();
  const Eigen::Matrix3d R = T.linear();
  TrunkPoseT<double> p;
  p.position_m = T.translation();
  p.rpy_rad = Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), std::asin(-R(2, 0)),
                              std::atan2(R(1, 0), R(0, 0)));
  double q[kJointsPerLeg];
  for (int j = 0; j < kJointsPerLeg; ++j)
    q[j] = w.q(kJointsPerLeg * leg + j);
  LegPointsT<double> pts;
  leg_fk_world<double>(w.model(), leg, p, q, pts);
  // Relative to the trunk, turned by its heading only: the two runs slip apart on the ground by
  // up to a centimetre in 7 strides, which says nothing about where the feet were placed.
  const Eigen::Vector3d r = pts.foot_m - p.position_m;
  const double c = std::cos(p.rpy_rad.z()), sn = std::sin(p.rpy_rad.z());
  return Eigen::Vector3d(c * r.x() + sn * r.y(), -sn * r.x() + c * r.y(), r.z());
}

// Table 8 with foothold x of every leg NaN: what no encoder writes (they refuse non-finite
// fields), made from a valid frame by hand, its CRCs recomputed.
size_t nan_frame(exi::OdroidToRm48 p, uint8_t seq, uint8_t* out, size_t cap) {
  constexpr float kMark = 1234.5f;
  for (int i = 0; i < kLegCount; ++i)
    p.foothold_m[3 * i] = kMark;
  const size_t n = exi::encode(p, seq, out, cap);
  uint32_t mark_bits, nan_bits = 0x7FC00000u;
  std::memcpy(&mark_bits, &kMark, 4);
  for (size_t k = exi::kHeaderSize; k + 4 <= n - exi::kCrcSize; ++k) {
    uint32_t b;
    std::memcpy(&b, out + k, 4);
    if (b == mark_bits)
      std::memcpy(out + k, &nan_bits, 4);
  }
  const uint16_t hash = static_cast<uint16_t>(out[6] | (out[7] << 8));
  return exi::finish_frame(out[3], hash, seq, out, n - exi::kHeaderSize - exi::kCrcSize);
}

// Each foot moved outward by `spread` (x forward for the front legs, backward for the rear, y
// to its own side): the centre of the four feet stays, so the ZMP controller (which puts the trunk
// over it) does not follow, and the true feet's places relative to the trunk show the offsets.
Eigen::Vector3f outward(int leg, const Eigen::Vector2f& spread) {
  const float sx = (leg == 0 || leg == 3) ? 1.0f : -1.0f;  // FL, RL, RR, FR
  const float sy = (leg == 0 || leg == 1) ? 1.0f : -1.0f;
  return Eigen::Vector3f(sx * spread.x(), sy * spread.y(), 0.0f);
}

FootRun run(Mode mode, const FootRun* base, const Eigen::Vector2f& spread) {
  sim::Scenario sc =
      sim::parse_scenario("name: given_footholds\nduration_s: " + std::to_string(kDuration_s) +
                              "\nseed: 1\nterrain: {type: flat}\n"
                              "commands: [{time_s: 0, gait: trot, speed_mps: 0.10}]\n"
                              "sensors: {imu: {enabled: true}, battery: {net2_charge: 1.0}}\n",
                          "test.yaml");
  sim::RunOptions opt;
  opt.publish = false;
  sim::Simulation s(sc, opt);
  const apps::MotionBrainApp& app = s.firmware()->app();
  FootRun r;
  Rm48Link link;
  std::vector<StateSample> states;
  StateSample last;
  bool have_state = false;
  uint8_t seq = 0;
  OdroidDevices* dev = nullptr;
  int64_t settle_at_us[kLegCount] = {-1, -1, -1, -1};
  // The ODROID: every 10 ms the newest state in, one Table 8 packet out.
  OdroidDevices devices(s, OdroidDevicesConfig{}, [&](double t_s) {
    uint8_t buf[512];
    size_t n = 0;
    while ((n = dev->read_rm48(buf, sizeof buf)) > 0)
      link.receive(buf, n, t_s, &states);
    if (!states.empty()) {
      last = states.back();
      have_state = true;
      states.clear();
    }
    exi::OdroidToRm48 p{};
    p.forward_velocity_mps = 0.10f;
    for (int a = 0; a < 3; ++a)
      p.trunk_position_m[a] = last.trunk_position_m[static_cast<size_t>(a)];
    // The mode's footholds: the first run's next touch-down of each leg (walk frame), moved,
    // into O_0 relative to the trunk: the RM48's state packet's trunk position and EKF heading
    // for the trunk its joint targets place (virtual body + ZMP offset, read from the
    // application), as an upper brain places map points around its trunk estimate.
    const bool send = base != nullptr && have_state && app.state() == apps::MotionState::kWalk &&
                      (mode != Mode::kStale || std::llround(t_s * 1e3) % 1000 == 0);
    const float yaw = last.orientation_rad[2] - app.walk().foothold_state().yaw_rad;
    const Eigen::Vector3f p_o(p.trunk_position_m[0], p.trunk_position_m[1], 0.0f);
    const Eigen::Vector3f trunk_w = app.walk().foothold_state().body_m +
                                    app.walk().foothold_state().origin_m +
                                    app.walk().trunk_shift_m();
    for (int i = 0; i < kLegCount && send; ++i) {
      const size_t k = r.planned[i].size();
      if (k >= base->planned[i].size())
        continue;
      const Eigen::Vector3f f_w = base->planned[i][k] + outward(i, spread);
      const Eigen::Vector3f d = f_w - trunk_w;
      p.foothold_m[3 * i] = p_o.x() + std::cos(yaw) * d.x() - std::sin(yaw) * d.y();
      p.foothold_m[3 * i + 1] = p_o.y() + std::sin(yaw) * d.x() + std::cos(yaw) * d.y();
      p.foothold_m[3 * i + 2] = 0.001f;  // heights are not used; not "none"
    }
    uint8_t out[exi::kMaxFrame];
    const size_t m = (mode == Mode::kNan && send) ? nan_frame(p, seq, out, sizeof out)
                                                  : exi::encode(p, seq, out, sizeof out);
    ++seq;
    dev->write_rm48(out, m);
  });
  dev = &devices;
  bool was_swing[kLegCount] = {false, false, false, false};
  s.harness().add_post_step([&](int64_t t_us) {
    const foothold::FootholdState& fs = app.walk().foothold_state();
    const bool walking = app.state() == apps::MotionState::kWalk;
    for (int i = 0; i < kLegCount; ++i) {
      const bool swing = walking && fs.swing[i];
      if (was_swing[i] && !swing) {
        r.planned[i].push_back(fs.foot_m[i] + fs.origin_m);
        settle_at_us[i] = t_us + kSettle_us;
      }
      if (settle_at_us[i] >= 0 && t_us >= settle_at_us[i]) {
        r.truth[i].push_back(true_foot(s.world(), i));
        settle_at_us[i] = -1;
      }
      was_swing[i] = swing;
    }
  });
  const sim::RunSummary sum = s.run();
  r.counters = app.counters();
  r.bad_value = app.odroid_decoder().bad_value;
  r.falls = sum.metrics.falls;
  return r;
}

TEST(GivenFootholdsSil, TrueFeetLandOnTheGivenFootholdsRejectionsAreCountedAndChangeNothing) {
  const FootRun base = run(Mode::kNone, nullptr, Eigen::Vector2f::Zero());
  ASSERT_EQ(base.falls, 0);
  ASSERT_GE(base.truth[0].size(), 6u);
  EXPECT_EQ(base.counters.footholds_given, 0u);
  EXPECT_EQ(base.counters.footholds_adopted, 0u);

  // 1 cm forward (front legs) or back (rear) and 1.5 cm to the side: 1.8 cm outward each foot.
  const Eigen::Vector2f d(0.01f, 0.015f);
  const FootRun moved = run(Mode::kOffset, &base, d);
  EXPECT_EQ(moved.falls, 0);
  EXPECT_GT(moved.counters.footholds_adopted, 20u);
  EXPECT_EQ(moved.counters.footholds_far + moved.counters.footholds_unreachable +
                moved.counters.footholds_stale + moved.counters.footholds_nonfinite,
            0u);
  // The true shift of each touch-down against the first run's (the first step of each leg
  // excepted: it lifted off before the walk frame's first packet).
  double worst_m = 0.0, sum_x = 0.0, sum_y = 0.0;
  int n = 0;
  for (int i = 0; i < kLegCount; ++i) {
    const size_t steps = std::min(base.truth[i].size(), moved.truth[i].size());
    const Eigen::Vector3d dd = outward(i, d).cast<double>();
    for (size_t k = 1; k < steps; ++k) {
      const Eigen::Vector3d shift = moved.truth[i][k] - base.truth[i][k];
      const double e = std::hypot(shift.x() - dd.x(), shift.y() - dd.y());
      worst_m = std::max(worst_m, e);
      sum_x += shift.x() * dd.x() / std::fabs(dd.x());  // outward
      sum_y += shift.y() * dd.y() / std::fabs(dd.y());
      ++n;
    }
  }
  ASSERT_GT(n, 20);
  RecordProperty("touchdowns", n);
  RecordProperty("mean_outward_x_mm", std::to_string(1e3 * sum_x / n));
  RecordProperty("mean_outward_y_mm", std::to_string(1e3 * sum_y / n));
  RecordProperty("worst_error_mm", std::to_string(1e3 * worst_m));
  EXPECT_NEAR(sum_x / n, 0.01, 0.003);
  EXPECT_NEAR(sum_y / n, 0.015, 0.003);
  EXPECT_LT(worst_m, 0.006);  // measured 4.0 mm

  // Far (8 cm), NaN (the RM48's EXI decoder drops the frame): counted, the walk is the first
  // run's bit for bit. Stale (one packet a second): counted, and never adopted late.
  const FootRun far = run(Mode::kFar, &base, Eigen::Vector2f(0.0f, 0.08f));
  const FootRun nan = run(Mode::kNan, &base, d);
  const FootRun stale = run(Mode::kStale, &base, d);
  EXPECT_GT(far.counters.footholds_far, 20u);
  EXPECT_EQ(far.counters.footholds_adopted, 0u);
  EXPECT_GT(nan.bad_value, 100u);
  EXPECT_EQ(nan.counters.footholds_given, 0u);
  EXPECT_GT(stale.counters.footholds_stale, 4u);
  RecordProperty("adopted", static_cast<int>(moved.counters.footholds_adopted));
  RecordProperty("far", static_cast<int>(far.counters.footholds_far));
  RecordProperty("nan_frames_dropped", static_cast<int>(nan.bad_value));
  RecordProperty("stale", static_cast<int>(stale.counters.footholds_stale));
  RecordProperty("stale_run_adopted", static_cast<int>(stale.counters.footholds_adopted));
  EXPECT_EQ(stale.falls, 0);
  for (const FootRun* t : {&far, &nan}) {
    EXPECT_EQ(t->falls, 0);
    for (int i = 0; i < kLegCount; ++i) {
      ASSERT_EQ(t->truth[i].size(), base.truth[i].size());
      for (size_t k = 0; k < base.truth[i].size(); ++k)
        EXPECT_EQ(t->truth[i][k], base.truth[i][k]) << "leg " << i << " step " << k;
    }
  }
}

}  // namespace
}  // namespace bluefoot::upper
