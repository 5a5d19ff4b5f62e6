// The safety routine as a plain state machine.
#include "bluefoot/apps/lower_brain/safety.h"

#include <gtest/gtest.h>

namespace bluefoot::apps {
namespace {

SafetyInputs ok(bool enable = false) {
  return SafetyInputs{0, enable, 0x0F, true};
}

TEST(Safety, StartsSafeAndArmsOnlyOnAnEnableWithNoCause) {
  Safety s(20000);
  EXPECT_EQ(s.state(), SafetyState::kSafe);
  SafetyOutputs o = s.update(ok(), 0);
  EXPECT_FALSE(o.torque_on);
  EXPECT_EQ(o.power_on, 0);
  SafetyInputs in = ok(true);
  in.active_causes = kCauseGsLinkLost;
  o = s.update(in, 1000);
  EXPECT_EQ(s.state(), SafetyState::kSafe);
  EXPECT_EQ(s.refused_enables(), 1u);
  o = s.update(ok(true), 2000);
  EXPECT_EQ(s.state(), SafetyState::kArmed);
  EXPECT_TRUE(o.torque_on);
  EXPECT_EQ(o.power_on, 0x0F);
  EXPECT_EQ(s.event(s.event_count() - 1).action, SafetyAction::kEnable);
}

TEST(Safety, TorqueOffAtOnceThenPowerOffAfterTheDelayThenStaysOff) {
  Safety s(20000);
  s.update(ok(true), 0);
  SafetyInputs in = ok();
  in.active_causes = kCauseRm48LinkLost;
  SafetyOutputs o = s.update(in, 100000);
  EXPECT_FALSE(o.torque_on);
  EXPECT_EQ(o.power_on, 0x0F) << "power stays until the torque-off has reached the servos";
  o = s.update(in, 119000);
  EXPECT_EQ(o.power_on, 0x0F);
  o = s.update(in, 120000);
  EXPECT_EQ(o.power_on, 0);
  EXPECT_EQ(s.state(), SafetyState::kSafe);
  // The cause goes away: nothing comes back without an enable.
  o = s.update(ok(), 200000);
  EXPECT_FALSE(o.torque_on);
  EXPECT_EQ(o.power_on, 0);
  ASSERT_EQ(s.event_count(), 3);
  EXPECT_EQ(s.event(1).cause, kCauseRm48LinkLost);
  EXPECT_EQ(s.event(1).action, SafetyAction::kTorqueOff);
  EXPECT_EQ(s.event(1).time_us, 100000u);
  EXPECT_EQ(s.event(2).action, SafetyAction::kPowerOff);
  EXPECT_EQ(s.event(2).time_us, 120000u);
  EXPECT_EQ(s.tripped_causes(), kCauseRm48LinkLost);
  o = s.update(ok(true), 300000);
  EXPECT_TRUE(o.torque_on);
}

TEST(Safety, ServoLostAndWatchdogOnlyReport) {
  Safety s(20000);
  s.update(ok(true), 0);
  SafetyInputs in = ok();
  in.active_causes = kCauseServoLost | kCauseWatchdog;
  EXPECT_TRUE(s.update(in, 1000).torque_on);
  s.report(kCauseServoLost, 1000);
  EXPECT_EQ(s.event(s.event_count() - 1).action, SafetyAction::kReport);
  EXPECT_STREQ(safety_cause_name(kCauseServoLost), "servo_lost");
}

TEST(Safety, NoTargetsNoTorque) {
  Safety s(20000);
  SafetyInputs in = ok(true);
  in.targets_valid = false;
  const SafetyOutputs o = s.update(in, 0);
  EXPECT_FALSE(o.torque_on);
  EXPECT_EQ(o.power_on, 0x0F);
}

TEST(Safety, EventLogKeepsTheNewestInOrder) {
  Safety s(0);
  for (int i = 0; i < 40; ++i) {
    s.report(kCauseServoLost, static_cast<uint64_t>(i));
  }
  EXPECT_EQ(s.events_total(), 40u);
  ASSERT_EQ(s.event_count(), Safety::kLogSize);
  EXPECT_EQ(s.event(0).time_us, 8u);
  EXPECT_EQ(s.event(Safety::kLogSize - 1).time_us, 39u);
}

}  // namespace
}  // namespace bluefoot::apps
