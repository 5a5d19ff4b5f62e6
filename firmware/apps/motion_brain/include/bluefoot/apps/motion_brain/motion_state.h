// The motion brain's state machine (thesis 3.1.1: "planned motion execution and trajectory
// control"): off, sit, stand up, stand, walk, sit down, fault. Pure: the transition function
// takes the current state, how long it has lasted and what is wanted, and names the next.
#pragma once

#include <cstdint>

namespace bluefoot::apps {

enum class MotionState : uint8_t {
  kOff = 0,      ///< no joint target sent (servos keep whatever the TM4C does: limp at power-up)
  kSit = 1,      ///< joint-space motion to, then hold, the sitting pose
  kStandUp = 2,  ///< joint-space motion sit -> stand
  kStand = 3,    ///< hold the standing pose (trunk pose and height commands act)
  kWalk = 4,     ///< gait control
  kSitDown = 5,  ///< joint-space motion stand -> sit
  kFault = 6,    ///< hold the last safe pose, report why; left only by "off"
};

const char* motion_state_name(MotionState s);

/// What the operator or the upper brain asks for.
enum class MotionGoal : uint8_t { kOff = 0, kSit, kStand, kWalk };

enum class FaultReason : uint8_t {
  kNone = 0,
  kNonFiniteTarget = 1,  ///< a joint target was NaN or infinite
  kFeedbackLost = 2,     ///< no joint feedback from the TM4C within the timeout
  kNonFiniteFeedback = 3,
  kIkInvalid = 4,  ///< the IK refused its input (NaN in a foot target or the trunk pose)
};

const char* fault_reason_name(FaultReason r);

struct StateTiming {
  float sit_hold_s, stand_up_s, sit_down_s, settle_s;
};

/// The next state after `s`, which has lasted `in_state_s`, given the goal. Faults are entered
/// by the application, not here; from kFault only kOff leaves.
MotionState next_state(MotionState s, float in_state_s, MotionGoal goal, const StateTiming& t,
                       bool walk_stopped);

}  // namespace bluefoot::apps
