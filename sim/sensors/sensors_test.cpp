#include <gtest/gtest.h>

#include <cmath>

#include "sensors/battery_model.h"
#include "sensors/imu_sensor.h"
#include "sensors/lidar_sensor.h"

namespace bluefoot::sim {
namespace {

const RobotModel& model() {
  return bluefoot_default_model();
}

TEST(ImuSensor, StaticImuReadsGravityAndZeroRate) {
  // The exact stepper: QuickStep leaves a residual joint-velocity noise of about 0.1 rad/s that
  // shakes the trunk (docs/simulator.md, "Stepper").
  WorldConfig wc;
  wc.physics.quickstep = false;
  World w(model(), wc);
  std::array<double, kJointCount> q{};
  for (int k = 0; k < kJointCount; ++k) {
    q[static_cast<size_t>(k)] = static_cast<double>(model().standing_q_rad[k % kJointsPerLeg]);
  }
  Pose T = Pose::Identity();
  T.translation().z() = static_cast<double>(model().standing_height_m) + 0.001;
  w.place_robot(T, q);
  // Static: the trunk held by a fixed joint in the air, tilted 0.2 rad in roll.
  Pose tilted = T;
  tilted.translation().z() = 1.0;  // in the air, legs hanging
  tilted.rotate(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  w.place_robot(tilted, q);
  dJointID fix = dJointCreateFixed(w.ode_world(), nullptr);
  dJointAttach(fix, w.trunk_body(), nullptr);
  dJointSetFixed(fix);
  ImuConfig cfg;
  ImuSensor imu(cfg, 3);
  double sum_acc_z = 0.0, sum_gyro = 0.0;
  int n = 0;
  for (int i = 0; i < 3000; ++i) {
    w.step();
    imu.after_step(w);
    if (i >= 1000 && i % 10 == 0) {
      const hal::ImuSample s = imu.sample(w, static_cast<uint64_t>(i) * 1000);
      ASSERT_TRUE(s.valid);
      for (int k = 0; k < 3; ++k) {
        // Within 5 sigma of the noise plus a quantisation step.
        EXPECT_NEAR(s.gyro_radps[k], 0.0, 5 * cfg.gyro.noise_std + cfg.gyro.lsb);
      }
      // Gravity's reaction in B for a roll of 0.2 rad: (0, 9.81 sin 0.2, 9.81 cos 0.2).
      const double tol = 5 * cfg.accel.noise_std + cfg.accel.lsb;
      EXPECT_NEAR(s.accel1_mps2[0], 0.0, tol);
      EXPECT_NEAR(s.accel1_mps2[1], 9.81 * std::sin(0.2), tol);
      EXPECT_NEAR(s.accel2_mps2[2], 9.81 * std::cos(0.2), tol);
      sum_acc_z += static_cast<double>(s.accel1_mps2[2]);
      sum_gyro += static_cast<double>(s.gyro_radps[0]);
      // The field of W seen from the rolled trunk.
      EXPECT_NEAR(s.mag_T[2], -4.5e-5 * std::cos(0.2), 1e-6);
      ++n;
    }
  }
  EXPECT_NEAR(sum_acc_z / n, 9.81 * std::cos(0.2), 0.01);
  EXPECT_NEAR(sum_gyro / n, 0.0, 0.001);
}

TEST(ImuSensor, NoiseIsSeeded) {
  World w(model(), WorldConfig{});
  ImuSensor a(ImuConfig{}, 5), b(ImuConfig{}, 5), c(ImuConfig{}, 6);
  const hal::ImuSample sa = a.sample(w, 0), sb = b.sample(w, 0), sc = c.sample(w, 0);
  EXPECT_EQ(sa.gyro_radps[0], sb.gyro_radps[0]);
  EXPECT_NE(sa.gyro_radps[0], sc.gyro_radps[0]);
}

// A 4 m x 3 m box room: walls at x = +2.5 and -1.5, y = +1 and -2, from a sensor at the origin.
class BoxRoom : public ::testing::Test {
 protected:
  void SetUp() override {
    dInitODE2(0);
    space_ = dSimpleSpaceCreate(nullptr);
    wall(0.1, 10, 2, 2.5 + 0.05, 0);
    wall(0.1, 10, 2, -1.5 - 0.05, 0);
    wall(10, 0.1, 2, 0, 1.0 + 0.05);
    wall(10, 0.1, 2, 0, -2.0 - 0.05);
  }
  void TearDown() override { dSpaceDestroy(space_); }
  void wall(double sx, double sy, double sz, double x, double y) {
    dGeomID g = dCreateBox(space_, sx, sy, sz);
    dGeomSetPosition(g, x, y, 0);
  }
  static double analytic(double ang) {
    const double c = std::cos(ang), s = std::sin(ang);
    double r = 1e9;
    if (c > 1e-12)
      r = std::min(r, 2.5 / c);
    if (c < -1e-12)
      r = std::min(r, -1.5 / c);
    if (s > 1e-12)
      r = std::min(r, 1.0 / s);
    if (s < -1e-12)
      r = std::min(r, -2.0 / s);
    return r;
  }
  dSpaceID space_ = nullptr;
};

TEST_F(BoxRoom, UrgReturnsTheAnalyticRanges) {
  LidarConfig cfg = urg04lx_config();
  ASSERT_EQ(cfg.beams, 682);
  LidarSensor lidar(cfg, 1);
  const std::vector<float>& r = lidar.scan(space_, Pose::Identity());
  int checked = 0;
  for (int i = 0; i < cfg.beams; ++i) {
    const double ang = cfg.angle_min_rad + i * cfg.angle_increment_rad;
    const double expect = analytic(ang);
    if (expect > cfg.range_max_m) {
      EXPECT_EQ(r[static_cast<size_t>(i)], 0.0f) << i;
    } else {
      EXPECT_NEAR(static_cast<double>(r[static_cast<size_t>(i)]), expect, 1e-3) << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 600);
}

TEST_F(BoxRoom, PldsSeesAllAroundAndRotatesWithItsPose) {
  LidarConfig cfg = plds_config();
  ASSERT_EQ(cfg.beams, 360);
  LidarSensor lidar(cfg, 1);
  Pose T = Pose::Identity();
  T.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const std::vector<float>& r = lidar.scan(space_, T);
  for (int i = 0; i < 360; ++i) {
    const double ang = M_PI / 2 + i * cfg.angle_increment_rad;
    const double expect = analytic(ang);
    if (expect <= cfg.range_max_m) {
      EXPECT_NEAR(static_cast<double>(r[static_cast<size_t>(i)]), expect, 1e-3) << i;
    }
  }
  EXPECT_NEAR(static_cast<double>(r[0]), 1.0, 1e-3);  // beam 0 now looks along +y
}

TEST_F(BoxRoom, NoiseAndDropoutsAreSeededAndAtTheirRate) {
  LidarConfig cfg = plds_config();
  cfg.noise_std_m = 0.01;
  cfg.dropout = 0.1;
  LidarSensor a(cfg, 9), b(cfg, 9);
  int zeros = 0, total = 0;
  double err2 = 0.0;
  int n = 0;
  for (int k = 0; k < 20; ++k) {
    const std::vector<float> ra = a.scan(space_, Pose::Identity());
    const std::vector<float>& rb = b.scan(space_, Pose::Identity());
    ASSERT_EQ(ra, rb);
    for (int i = 0; i < 360; ++i) {
      const double expect = analytic(i * cfg.angle_increment_rad);
      if (expect > 3.9)
        continue;
      ++total;
      if (ra[static_cast<size_t>(i)] == 0.0f) {
        ++zeros;
      } else {
        err2 += std::pow(static_cast<double>(ra[static_cast<size_t>(i)]) - expect, 2);
        ++n;
      }
    }
  }
  EXPECT_NEAR(static_cast<double>(zeros) / total, 0.1, 0.03);
  EXPECT_NEAR(std::sqrt(err2 / n), 0.01, 0.002);
}

TEST(BatteryModel, SagsWithCurrentAndDrains) {
  BatteryConfig cfg;
  BatteryModel bat(cfg, model().servo);
  EXPECT_NEAR(bat.state().net2_volts, 12.6, 0.01);  // full 3S pack, no load
  std::array<double, kJointCount> tau{};
  tau.fill(static_cast<double>(model().servo.stall_torque_Nm) * 0.3);
  std::array<bool, kLegCount> on{};
  on.fill(true);
  bat.step(0.001, tau, on);
  const double i2 = 16 * (cfg.servo_idle_A + 0.3 * cfg.servo_stall_A);
  EXPECT_NEAR(bat.state().net2_current_A, i2, 1e-9);
  EXPECT_NEAR(bat.state().net2_volts, 12.6 - i2 * cfg.pack_resistance_ohm / 3.0, 0.01);
  // At Table 3's 9.6 A the 6 Ah net lasts 37.5 min (errata 19): charge after 30 min.
  tau.fill(static_cast<double>(model().servo.stall_torque_Nm) * (0.6 - cfg.servo_idle_A) /
           cfg.servo_stall_A);
  for (int i = 0; i < 1800; ++i) {
    bat.step(1.0, tau, on);
  }
  EXPECT_NEAR(bat.state().net2_charge_Ah, 6.0 - 9.6 * 0.5, 0.01);
  EXPECT_LT(bat.state().net2_volts, 11.3);
}

}  // namespace
}  // namespace bluefoot::sim
