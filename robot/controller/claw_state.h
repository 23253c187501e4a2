// ClawState: the states of ClawController (see claw_controller.h for the
// transitions) and FaultKind: why it left the normal cycle.
#pragma once

namespace clawplan::claw_control {

enum class ClawState {
  kIdle,             // not holding; inflate and vent valves closed
  kPressurising,     // Grasp: inflating the four cylinders to the set-point
  kHolding,          // all four at the set-point; regulating
  kHoldingDegraded,  // a fault while holding; still holding, never vents
  kReleasing,        // Release: venting the four cylinders
  kFault,            // a fault outside holding; air kept in (valves closed)
  kEmergencyStop,    // EmergencyStop: venting all, until ResetFault
};

enum class FaultKind {
  kNone,
  kPressuriseTimeout,  // a cylinder did not reach the set-point in time
  kValveStuck,         // no pressure change where the valves command one
  kPressureLow,        // holding: below min_hold_kpa longer than the grace
  kLinkLost,           // holding: reads failing (I/O link or sensor)
  kReleaseTimeout,     // a cylinder did not vent in time
};

// Lower-case snake names for logs and JSON: "holding_degraded", "link_lost".
const char* ClawStateName(ClawState state);
const char* FaultKindName(FaultKind kind);

}  // namespace clawplan::claw_control
