// The state machine's transitions (motion_state.h).
#include <gtest/gtest.h>

#include "bluefoot/apps/motion_brain/motion_state.h"

namespace bluefoot::apps {
namespace {

constexpr StateTiming kT{0.5f, 2.0f, 2.0f, 0.5f};

TEST(MotionState, StandsUpOnlyAfterSittingLongEnough) {
  EXPECT_EQ(next_state(MotionState::kOff, 0.0f, MotionGoal::kOff, kT, false), MotionState::kOff);
  EXPECT_EQ(next_state(MotionState::kOff, 0.0f, MotionGoal::kWalk, kT, false), MotionState::kSit);
  EXPECT_EQ(next_state(MotionState::kSit, 0.4f, MotionGoal::kWalk, kT, false), MotionState::kSit);
  EXPECT_EQ(next_state(MotionState::kSit, 0.5f, MotionGoal::kWalk, kT, false),
            MotionState::kStandUp);
  EXPECT_EQ(next_state(MotionState::kSit, 9.0f, MotionGoal::kSit, kT, false), MotionState::kSit);
}

TEST(MotionState, MotionsRunToTheirEnd) {
  EXPECT_EQ(next_state(MotionState::kStandUp, 1.0f, MotionGoal::kSit, kT, false),
            MotionState::kStandUp);
  EXPECT_EQ(next_state(MotionState::kStandUp, 2.0f, MotionGoal::kSit, kT, false),
            MotionState::kStand);
  EXPECT_EQ(next_state(MotionState::kSitDown, 1.9f, MotionGoal::kWalk, kT, false),
            MotionState::kSitDown);
  EXPECT_EQ(next_state(MotionState::kSitDown, 2.0f, MotionGoal::kWalk, kT, false),
            MotionState::kSit);
}

TEST(MotionState, WalkStartsAfterSettlingAndStopsOnlyWhenStopped) {
  EXPECT_EQ(next_state(MotionState::kStand, 0.2f, MotionGoal::kWalk, kT, false),
            MotionState::kStand);
  EXPECT_EQ(next_state(MotionState::kStand, 0.5f, MotionGoal::kWalk, kT, false),
            MotionState::kWalk);
  EXPECT_EQ(next_state(MotionState::kWalk, 5.0f, MotionGoal::kSit, kT, false), MotionState::kWalk);
  EXPECT_EQ(next_state(MotionState::kWalk, 5.0f, MotionGoal::kSit, kT, true), MotionState::kStand);
  EXPECT_EQ(next_state(MotionState::kWalk, 5.0f, MotionGoal::kWalk, kT, true), MotionState::kWalk);
  EXPECT_EQ(next_state(MotionState::kStand, 0.0f, MotionGoal::kSit, kT, false),
            MotionState::kSitDown);
}

TEST(MotionState, FaultIsLeftOnlyByOff) {
  for (MotionGoal g : {MotionGoal::kSit, MotionGoal::kStand, MotionGoal::kWalk}) {
    EXPECT_EQ(next_state(MotionState::kFault, 100.0f, g, kT, true), MotionState::kFault);
  }
  EXPECT_EQ(next_state(MotionState::kFault, 0.0f, MotionGoal::kOff, kT, false), MotionState::kOff);
  EXPECT_STREQ(motion_state_name(MotionState::kSitDown), "sit_down");
  EXPECT_STREQ(fault_reason_name(FaultReason::kFeedbackLost), "feedback_lost");
}

}  // namespace
}  // namespace bluefoot::apps
