#include "robot/controller/claw_controller_options.h"

#include <cmath>
#include <string>

namespace clawplan::claw_control {
namespace {

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

Status ValidateClawControllerOptions(const ClawControllerOptions& o) {
  if (!Positive(o.setpoint_kpa)) {
    return InvalidArgument("setpoint_kpa must be > 0 (got " + std::to_string(o.setpoint_kpa) + ")");
  }
  if (!Positive(o.tolerance_kpa) || o.tolerance_kpa >= o.setpoint_kpa) {
    return InvalidArgument("tolerance_kpa must be in (0, setpoint_kpa) (got " +
                           std::to_string(o.tolerance_kpa) + ")");
  }
  if (!Positive(o.hysteresis_kpa) || o.hysteresis_kpa <= o.tolerance_kpa ||
      o.hysteresis_kpa >= o.setpoint_kpa) {
    return InvalidArgument("hysteresis_kpa must be in (tolerance_kpa, setpoint_kpa) (got " +
                           std::to_string(o.hysteresis_kpa) + ")");
  }
  if (!Positive(o.min_hold_kpa) || o.min_hold_kpa >= o.setpoint_kpa - o.hysteresis_kpa) {
    return InvalidArgument("min_hold_kpa must be in (0, setpoint_kpa - hysteresis_kpa) (got " +
                           std::to_string(o.min_hold_kpa) + ")");
  }
  if (!(o.released_kpa >= 0.0) || !std::isfinite(o.released_kpa) ||
      o.released_kpa >= o.min_hold_kpa) {
    return InvalidArgument("released_kpa must be in [0, min_hold_kpa) (got " +
                           std::to_string(o.released_kpa) + ")");
  }
  if (!(o.stuck_min_rise_kpa >= 0.0) || !std::isfinite(o.stuck_min_rise_kpa)) {
    return InvalidArgument("stuck_min_rise_kpa must be >= 0");
  }
  using D = ClawControllerOptions::Duration;
  if (o.low_pressure_grace < D::zero()) {
    return InvalidArgument("low_pressure_grace must be >= 0");
  }
  if (o.pressurise_timeout <= D::zero()) {
    return InvalidArgument("pressurise_timeout must be > 0");
  }
  if (o.stuck_check_after <= D::zero()) {
    return InvalidArgument("stuck_check_after must be > 0");
  }
  if (o.release_timeout <= D::zero()) {
    return InvalidArgument("release_timeout must be > 0");
  }
  if (o.read_failures_before_degraded < 1) {
    return InvalidArgument("read_failures_before_degraded must be >= 1 (got " +
                           std::to_string(o.read_failures_before_degraded) + ")");
  }
  if (o.max_log_events < 2) {
    return InvalidArgument("max_log_events must be >= 2");
  }
  return Status::Ok();
}

}  // namespace clawplan::claw_control
