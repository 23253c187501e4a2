// ClawControllerOptions: the set-point, tolerances and timings of
// ClawController. Pressures are gauge kPa; times are durations on
// ControlClock. ValidateClawControllerOptions() names the first bad field.
#pragma once

#include <chrono>
#include <cstddef>

#include "clawplan/status.h"

namespace clawplan::claw_control {

struct ClawControllerOptions {
  using Duration = std::chrono::milliseconds;

  // Pressure the cylinders are driven to (supply regulator set-point).
  double setpoint_kpa = 400.0;
  // A cylinder has reached the set-point at >= setpoint - tolerance; the
  // holding regulator also closes the inflate valve there.
  double tolerance_kpa = 10.0;
  // Holding: re-inflate a cylinder that drooped below setpoint - hysteresis.
  // Must be > tolerance_kpa.
  double hysteresis_kpa = 25.0;
  // Holding: below this the claw no longer has its driving force; longer
  // than low_pressure_grace -> holding_degraded (pressure_low).
  double min_hold_kpa = 320.0;
  Duration low_pressure_grace{500};

  // Pressurising: every cylinder must reach the set-point within this.
  Duration pressurise_timeout{3000};
  // Pressurising: a cylinder whose pressure rose less than
  // stuck_min_rise_kpa after stuck_check_after with its inflate valve open
  // has a stuck valve (fault valve_stuck, before the timeout).
  Duration stuck_check_after{1000};
  double stuck_min_rise_kpa = 20.0;

  // Releasing: every cylinder must fall to <= released_kpa within this.
  double released_kpa = 20.0;
  Duration release_timeout{3000};

  // Holding: a cylinder whose reads failed on this many consecutive ticks
  // puts the controller in holding_degraded (link_lost). Single dropouts
  // are logged, and otherwise ignored.
  int read_failures_before_degraded = 3;

  // Records kept in the event log's vector.
  std::size_t max_log_events = 10000;
};

Status ValidateClawControllerOptions(const ClawControllerOptions& options);

}  // namespace clawplan::claw_control
