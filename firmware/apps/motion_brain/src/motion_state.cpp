#include "bluefoot/apps/motion_brain/motion_state.h"

namespace bluefoot::apps {

const char* motion_state_name(MotionState s) {
  switch (s) {
    case MotionState::kOff:
      return "off";
    case MotionState::kSit:
      return "sit";
    case MotionState::kStandUp:
      return "stand_up";
    case MotionState::kStand:
      return "stand";
    case MotionState::kWalk:
      return "walk";
    case MotionState::kSitDown:
      return "sit_down";
    case MotionState::kFault:
      return "fault";
  }
  return "unknown";
}

const char* fault_reason_name(FaultReason r) {
  switch (r) {
    case FaultReason::kNone:
      return "none";
    case FaultReason::kNonFiniteTarget:
      return "non_finite_target";
    case FaultReason::kFeedbackLost:
      return "feedback_lost";
    case FaultReason::kNonFiniteFeedback:
      return "non_finite_feedback";
    case FaultReason::kIkInvalid:
      return "ik_invalid";
  }
  return "unknown";
}

MotionState next_state(MotionState s, float in_state_s, MotionGoal goal, const StateTiming& t,
                       bool walk_stopped) {
  switch (s) {
    case MotionState::kOff:
      return goal == MotionGoal::kOff ? s : MotionState::kSit;
    case MotionState::kSit:
      if (goal == MotionGoal::kOff)
        return MotionState::kOff;
      if ((goal == MotionGoal::kStand || goal == MotionGoal::kWalk) && in_state_s >= t.sit_hold_s)
        return MotionState::kStandUp;
      return s;
    case MotionState::kStandUp:
      // A motion in progress runs to its end (a joint-space motion reversed halfway would jerk).
      return in_state_s >= t.stand_up_s ? MotionState::kStand : s;
    case MotionState::kStand:
      if (goal == MotionGoal::kOff)
        return MotionState::kOff;
      if (goal == MotionGoal::kSit)
        return MotionState::kSitDown;
      if (goal == MotionGoal::kWalk && in_state_s >= t.settle_s)
        return MotionState::kWalk;
      return s;
    case MotionState::kWalk:
      // Leaves only once the gait has brought every foot down (walk_stopped).
      if (goal != MotionGoal::kWalk && walk_stopped)
        return MotionState::kStand;
      return s;
    case MotionState::kSitDown:
      return in_state_s >= t.sit_down_s ? MotionState::kSit : s;
    case MotionState::kFault:
      return goal == MotionGoal::kOff ? MotionState::kOff : s;
  }
  return s;
}

}  // namespace bluefoot::apps
