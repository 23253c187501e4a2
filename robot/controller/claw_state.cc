#include "robot/controller/claw_state.h"

namespace clawplan::claw_control {

const char* ClawStateName(ClawState state) {
  switch (state) {
    case ClawState::kIdle:
      return "idle";
    case ClawState::kPressurising:
      return "pressurising";
    case ClawState::kHolding:
      return "holding";
    case ClawState::kHoldingDegraded:
      return "holding_degraded";
    case ClawState::kReleasing:
      return "releasing";
    case ClawState::kFault:
      return "fault";
    case ClawState::kEmergencyStop:
      return "emergency_stop";
  }
  return "unknown";
}

const char* FaultKindName(FaultKind kind) {
  switch (kind) {
    case FaultKind::kNone:
      return "none";
    case FaultKind::kPressuriseTimeout:
      return "pressurise_timeout";
    case FaultKind::kValveStuck:
      return "valve_stuck";
    case FaultKind::kPressureLow:
      return "pressure_low";
    case FaultKind::kLinkLost:
      return "link_lost";
    case FaultKind::kReleaseTimeout:
      return "release_timeout";
  }
  return "unknown";
}

}  // namespace clawplan::claw_control
