#include "robot/controller/claw_controller.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>

namespace clawplan::claw_control {
namespace {

std::string Kpa(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f kPa", v);
  return buf;
}

std::string Ms(ControlClock::duration d) {
  return std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(d).count()) + " ms";
}

std::string Cyl(int i) { return "cylinder " + std::to_string(i); }

claw::Cylinder AsCylinder(int i) { return static_cast<claw::Cylinder>(i); }

bool ValidIndex(int i) { return i >= 0 && i < claw::kCylinderCount; }

// "inflate on", "inflate off, vent on", ...: the valves whose state a
// command changes from `from` (both named when unknown).
std::string ValveChange(std::optional<claw::ValveCommand> from, claw::ValveCommand to) {
  const bool inflate = to == claw::ValveCommand::kInflate;
  const bool vent = to == claw::ValveCommand::kVent;
  std::string msg;
  auto add = [&msg](const char* valve, bool on) {
    if (!msg.empty()) msg += ", ";
    msg += std::string(valve) + (on ? " on" : " off");
  };
  // Closing first in the text: the driver sets the pair in one write.
  const bool was_inflate = from && *from == claw::ValveCommand::kInflate;
  const bool was_vent = from && *from == claw::ValveCommand::kVent;
  if (!from || was_inflate != inflate) {
    if (!inflate) add("inflate", false);
  }
  if (!from || was_vent != vent) {
    if (!vent) add("vent", false);
  }
  if (inflate && (!from || !was_inflate)) add("inflate", true);
  if (vent && (!from || !was_vent)) add("vent", true);
  if (msg.empty()) msg = claw::ValveCommandName(to);
  return msg;
}

}  // namespace

Result<std::unique_ptr<ClawController>> ClawController::Create(
    claw::ClawDriver* driver, const ClawControllerOptions& options) {
  if (driver == nullptr) return InvalidArgument("ClawController needs a ClawDriver");
  Status st = ValidateClawControllerOptions(options);
  if (!st.ok()) return st;
  return std::unique_ptr<ClawController>(new ClawController(driver, options));
}

ClawController::ClawController(claw::ClawDriver* driver, const ClawControllerOptions& options)
    : driver_(driver), options_(options), log_(options.max_log_events) {}

std::optional<double> ClawController::pressure_kpa(int cylinder) const {
  if (!ValidIndex(cylinder)) return std::nullopt;
  return cyl_[cylinder].pressure;
}

std::optional<claw::ValveCommand> ClawController::valves(int cylinder) const {
  if (!ValidIndex(cylinder)) return std::nullopt;
  return cyl_[cylinder].valves;
}

std::optional<bool> ClawController::inflate_open(int cylinder) const {
  const std::optional<claw::ValveCommand> v = valves(cylinder);
  if (!v) return std::nullopt;
  return *v == claw::ValveCommand::kInflate;
}

std::optional<bool> ClawController::vent_open(int cylinder) const {
  const std::optional<claw::ValveCommand> v = valves(cylinder);
  if (!v) return std::nullopt;
  return *v == claw::ValveCommand::kVent;
}

// ---- commands ----------------------------------------------------------

Status ClawController::Grasp(TimePoint now) {
  if (state_ != ClawState::kIdle) {
    return Refuse(now, InvalidArgument(std::string("Grasp refused in state ") +
                                       ClawStateName(state_) + ": only from idle"));
  }
  Log(now, ControlEventKind::kCommand, -1, "Grasp");
  for (CylinderState& c : cyl_) {
    c.reached = false;
    c.have_start_pressure = false;
    c.low_since.reset();
    c.want = claw::ValveCommand::kInflate;
  }
  phase_start_ = now;
  setpoint_sent_ = {};
  SetState(now, ClawState::kPressurising, "Grasp");
  EnsureSetpoint(now);
  (void)ApplyValves(now);  // failures are logged and retried on Tick
  return Status::Ok();
}

Status ClawController::Release(TimePoint now, bool other_claws_holding) {
  switch (state_) {
    case ClawState::kHolding:
    case ClawState::kHoldingDegraded:
    case ClawState::kPressurising:
    case ClawState::kFault:
      break;
    default:
      return Refuse(
          now, InvalidArgument(std::string("Release refused in state ") + ClawStateName(state_)));
  }
  if (!other_claws_holding) {
    return Refuse(now, Status(StatusCode::kPermissionDenied,
                              "Release refused: the motion side reports "
                              "another claw of the robot is not holding"));
  }
  Log(now, ControlEventKind::kCommand, -1, "Release");
  if (fault_.kind != FaultKind::kNone) {
    Log(now, ControlEventKind::kFaultCleared, fault_.cylinder,
        std::string("fault ") + FaultKindName(fault_.kind) + " cleared by Release");
    fault_ = ClawFault{};
  }
  for (CylinderState& c : cyl_) c.want = claw::ValveCommand::kVent;
  phase_start_ = now;
  SetState(now, ClawState::kReleasing, "Release");
  (void)ApplyValves(now);  // failures are logged and retried on Tick
  return Status::Ok();
}

Status ClawController::EmergencyStop(TimePoint now) {
  Log(now, ControlEventKind::kCommand, -1, "EmergencyStop");
  fault_ = ClawFault{};
  for (CylinderState& c : cyl_) c.want = claw::ValveCommand::kVent;
  SetState(now, ClawState::kEmergencyStop, "EmergencyStop");
  return ApplyValves(now);
}

Status ClawController::ResetFault(TimePoint now) {
  switch (state_) {
    case ClawState::kFault:
    case ClawState::kEmergencyStop: {
      Log(now, ControlEventKind::kCommand, -1, "ResetFault");
      if (fault_.kind != FaultKind::kNone) {
        Log(now, ControlEventKind::kFaultCleared, fault_.cylinder,
            std::string("fault ") + FaultKindName(fault_.kind) + " cleared by ResetFault");
      }
      fault_ = ClawFault{};
      for (CylinderState& c : cyl_) c.want = claw::ValveCommand::kHold;
      SetState(now, ClawState::kIdle, "ResetFault");
      (void)ApplyValves(now);
      return Status::Ok();
    }
    case ClawState::kHoldingDegraded: {
      Log(now, ControlEventKind::kCommand, -1, "ResetFault");
      Log(now, ControlEventKind::kFaultCleared, fault_.cylinder,
          std::string("fault ") + FaultKindName(fault_.kind) + " cleared by ResetFault");
      fault_ = ClawFault{};
      for (CylinderState& c : cyl_) c.low_since.reset();  // grace starts again
      SetState(now, ClawState::kHolding, "ResetFault");
      return Status::Ok();
    }
    default:
      return Refuse(now, InvalidArgument(std::string("ResetFault refused in state ") +
                                         ClawStateName(state_) + ": no fault"));
  }
}

// ---- the periodic step -------------------------------------------------

void ClawController::Tick(TimePoint now) {
  ReadPressures(now);
  switch (state_) {
    case ClawState::kPressurising:
      TickPressurising(now);
      break;
    case ClawState::kHolding:
    case ClawState::kHoldingDegraded:
      TickHolding(now);
      break;
    case ClawState::kReleasing:
      TickReleasing(now);
      break;
    case ClawState::kIdle:
    case ClawState::kFault:
    case ClawState::kEmergencyStop:
      (void)ApplyValves(now);  // retries failed commands only
      break;
  }
}

void ClawController::ReadPressures(TimePoint now) {
  for (int i = 0; i < claw::kCylinderCount; ++i) {
    CylinderState& c = cyl_[i];
    Result<double> r = driver_->ReadPressure(AsCylinder(i));
    std::string error;
    if (!r.ok()) {
      error = r.status().ToString();
    } else if (!std::isfinite(*r)) {
      error = "non-finite pressure read";
    }
    if (error.empty()) {
      if (c.consecutive_read_failures > 0) {
        Log(now, ControlEventKind::kReadRecovered, i,
            Cyl(i) + ": pressure reads valid again after " +
                std::to_string(c.consecutive_read_failures) + " failed");
      }
      c.consecutive_read_failures = 0;
      c.pressure = *r;
      c.last_valid = *r;
    } else {
      if (c.consecutive_read_failures == 0) {
        Log(now, ControlEventKind::kReadFailed, i, Cyl(i) + ": pressure read failed: " + error);
      }
      ++c.consecutive_read_failures;
      c.pressure.reset();
    }
  }
}

void ClawController::EnsureSetpoint(TimePoint now) {
  Status st;
  bool all_sent = true;
  for (int i = 0; i < claw::kCylinderCount && st.ok(); ++i) {
    if (setpoint_sent_[i]) continue;
    all_sent = false;
    st = driver_->SetPressureSetpoint(AsCylinder(i), options_.setpoint_kpa);
    if (st.ok()) setpoint_sent_[i] = true;
  }
  if (all_sent) return;
  if (st.ok()) {
    if (setpoint_failures_ > 0) {
      Log(now, ControlEventKind::kValve, -1,
          "set-point " + Kpa(options_.setpoint_kpa) + " after " +
              std::to_string(setpoint_failures_) + " failed");
    } else {
      Log(now, ControlEventKind::kValve, -1, "set-point " + Kpa(options_.setpoint_kpa));
    }
    setpoint_failures_ = 0;
    return;
  }
  if (setpoint_failures_++ == 0) {
    Log(now, ControlEventKind::kIoCommandFailed, -1, "set-point command failed: " + st.ToString());
  }
}

void ClawController::TickPressurising(TimePoint now) {
  EnsureSetpoint(now);
  const double reach = options_.setpoint_kpa - options_.tolerance_kpa;
  bool all_reached = true;
  for (int i = 0; i < claw::kCylinderCount; ++i) {
    CylinderState& c = cyl_[i];
    if (c.pressure) {
      if (!c.have_start_pressure) {
        c.start_pressure = *c.pressure;
        c.have_start_pressure = true;
      }
      if (!c.reached && *c.pressure >= reach) {
        c.reached = true;
        c.want = claw::ValveCommand::kHold;
      }
    }
    all_reached = all_reached && c.reached;
  }
  if (all_reached) {
    (void)ApplyValves(now);
    for (CylinderState& c : cyl_) c.low_since.reset();
    SetState(now, ClawState::kHolding, "all cylinders at the set-point");
    return;
  }
  const auto elapsed = now - phase_start_;
  if (elapsed >= options_.stuck_check_after) {
    for (int i = 0; i < claw::kCylinderCount; ++i) {
      const CylinderState& c = cyl_[i];
      if (c.reached || !c.pressure || !c.have_start_pressure) continue;
      if (c.valves != claw::ValveCommand::kInflate) continue;  // not confirmed
      const double rise = *c.pressure - c.start_pressure;
      if (rise < options_.stuck_min_rise_kpa) {
        RaiseFault(now, ClawState::kFault, FaultKind::kValveStuck, i,
                   Cyl(i) + ": valve stuck: pressure rose " + Kpa(rise) + " in " + Ms(elapsed) +
                       " with the inflate valve open (inflate stuck closed "
                       "or vent stuck open)");
        return;
      }
    }
  }
  if (elapsed >= options_.pressurise_timeout) {
    for (int i = 0; i < claw::kCylinderCount; ++i) {
      const CylinderState& c = cyl_[i];
      if (c.reached) continue;
      std::string why =
          c.pressure ? "at " + Kpa(*c.pressure) : std::string("pressure reads failing");
      if (!c.valves) why += ", inflate valve command failing";
      RaiseFault(now, ClawState::kFault, FaultKind::kPressuriseTimeout, i,
                 Cyl(i) + ": did not reach " + Kpa(reach) + " within " +
                     Ms(options_.pressurise_timeout) + " (" + why + ")");
      return;
    }
  }
  (void)ApplyValves(now);
}

void ClawController::Regulate(TimePoint now) {
  const double low = options_.setpoint_kpa - options_.hysteresis_kpa;
  const double high = options_.setpoint_kpa - options_.tolerance_kpa;
  for (CylinderState& c : cyl_) {
    if (!c.pressure) continue;  // unknown: valves stay as they are
    const double p = *c.pressure;
    if (p < low) {
      c.want = claw::ValveCommand::kInflate;
    } else if (p >= high || c.want == claw::ValveCommand::kVent) {
      c.want = claw::ValveCommand::kHold;  // never a vent while holding
    }
    if (p < options_.min_hold_kpa) {
      if (!c.low_since) c.low_since = now;
    } else {
      c.low_since.reset();
    }
  }
}

void ClawController::TickHolding(TimePoint now) {
  EnsureSetpoint(now);
  Regulate(now);

  // Cannot keep the driving force: latched until ResetFault or Release.
  if (fault_.kind != FaultKind::kPressureLow) {
    for (int i = 0; i < claw::kCylinderCount; ++i) {
      const CylinderState& c = cyl_[i];
      if (c.low_since && now - *c.low_since >= options_.low_pressure_grace) {
        RaiseFault(now, ClawState::kHoldingDegraded, FaultKind::kPressureLow, i,
                   Cyl(i) + ": pressure " + Kpa(*c.last_valid) + " below " +
                       Kpa(options_.min_hold_kpa) + " for " + Ms(now - *c.low_since) +
                       " (leak beyond the pump's capacity?); still holding, "
                       "not venting");
        break;
      }
    }
  }

  // Reads failing: degraded, valves of that cylinder left as they are.
  if (fault_.kind == FaultKind::kNone) {
    for (int i = 0; i < claw::kCylinderCount; ++i) {
      const CylinderState& c = cyl_[i];
      if (c.consecutive_read_failures >= options_.read_failures_before_degraded) {
        RaiseFault(now, ClawState::kHoldingDegraded, FaultKind::kLinkLost, i,
                   Cyl(i) + ": " + std::to_string(c.consecutive_read_failures) +
                       " pressure reads failed in a row; still holding, "
                       "valves left as they are");
        break;
      }
    }
  }

  // The link is back: all reads valid again.
  if (fault_.kind == FaultKind::kLinkLost) {
    bool all_valid = true;
    for (const CylinderState& c : cyl_) all_valid = all_valid && c.pressure;
    if (all_valid) {
      Log(now, ControlEventKind::kFaultCleared, fault_.cylinder,
          "fault link_lost cleared: all pressure reads valid again");
      fault_ = ClawFault{};
      SetState(now, ClawState::kHolding, "link back");
    }
  }

  std::array<bool, claw::kCylinderCount> skip{};
  for (int i = 0; i < claw::kCylinderCount; ++i) skip[i] = !cyl_[i].pressure;
  (void)ApplyValves(now, skip);
}

void ClawController::TickReleasing(TimePoint now) {
  int first_not_done = -1;
  for (int i = 0; i < claw::kCylinderCount; ++i) {
    const CylinderState& c = cyl_[i];
    if (!c.pressure || *c.pressure > options_.released_kpa) {
      first_not_done = i;
      break;
    }
  }
  if (first_not_done < 0) {
    for (CylinderState& c : cyl_) c.want = claw::ValveCommand::kHold;
    (void)ApplyValves(now);
    SetState(now, ClawState::kIdle, "all cylinders vented");
    return;
  }
  if (now - phase_start_ >= options_.release_timeout) {
    const CylinderState& c = cyl_[first_not_done];
    std::string why = c.pressure ? "at " + Kpa(*c.pressure) : std::string("pressure reads failing");
    if (!c.valves) why += ", vent valve command failing";
    RaiseFault(now, ClawState::kFault, FaultKind::kReleaseTimeout, first_not_done,
               Cyl(first_not_done) + ": did not vent to " + Kpa(options_.released_kpa) +
                   " within " + Ms(options_.release_timeout) + " (" + why +
                   "; vent valve stuck closed?)");
    return;
  }
  (void)ApplyValves(now);
}

// ---- valves, state, log ------------------------------------------------

Status ClawController::SendValves(TimePoint now, int i, claw::ValveCommand command) {
  CylinderState& c = cyl_[i];
  const std::string change = ValveChange(c.valves, command);
  Status st = driver_->CommandValves(AsCylinder(i), command);
  if (st.ok()) {
    std::string msg = Cyl(i) + ": " + change;
    if (c.valve_failures > 0) msg += " after " + std::to_string(c.valve_failures) + " failed";
    c.valves = command;
    c.valve_failures = 0;
    Log(now, ControlEventKind::kValve, i, msg);
    return st;
  }
  c.valves.reset();
  if (c.valve_failures++ == 0) {
    Log(now, ControlEventKind::kIoCommandFailed, i,
        Cyl(i) + ": " + change + " failed: " + st.ToString());
  }
  return st;
}

Status ClawController::ApplyValves(TimePoint now,
                                   const std::array<bool, claw::kCylinderCount>& skip) {
  Status first;
  for (int i = 0; i < claw::kCylinderCount; ++i) {
    if (skip[i]) continue;
    const CylinderState& c = cyl_[i];
    if (c.valves == c.want) continue;
    Status st = SendValves(now, i, c.want);
    if (first.ok() && !st.ok()) first = std::move(st);
  }
  return first;
}

Status ClawController::ApplyValves(TimePoint now) {
  return ApplyValves(now, std::array<bool, claw::kCylinderCount>{});
}

void ClawController::SetState(TimePoint now, ClawState to, const std::string& why) {
  if (to == state_) return;
  ControlEvent e;
  e.time = now;
  e.kind = ControlEventKind::kStateChange;
  e.from = state_;
  e.to = to;
  e.fault = fault_.kind;
  e.cylinder = fault_.cylinder;
  e.message = std::string(ClawStateName(state_)) + " -> " + ClawStateName(to) + ": " + why;
  state_ = to;
  log_.Append(std::move(e));
}

void ClawController::RaiseFault(TimePoint now, ClawState to, FaultKind kind, int cylinder,
                                std::string message) {
  fault_ = ClawFault{kind, cylinder, message};
  ControlEvent e;
  e.time = now;
  e.kind = ControlEventKind::kFault;
  e.from = state_;
  e.to = to;
  e.fault = kind;
  e.cylinder = cylinder;
  e.message = message;
  log_.Append(std::move(e));
  SetState(now, to, std::string(FaultKindName(kind)) + ": " + message);
  if (to == ClawState::kFault) {
    for (CylinderState& c : cyl_) {
      // A release that timed out keeps its vents open (it was commanded).
      const bool keep_vent =
          kind == FaultKind::kReleaseTimeout && c.want == claw::ValveCommand::kVent;
      c.want = keep_vent ? claw::ValveCommand::kVent : claw::ValveCommand::kHold;
    }
    (void)ApplyValves(now);
  }
  // kHoldingDegraded: no valve change here; TickHolding regulates the
  // cylinders it can read and leaves the others alone.
}

void ClawController::Log(TimePoint now, ControlEventKind kind, int cylinder, std::string message) {
  ControlEvent e;
  e.time = now;
  e.kind = kind;
  e.from = state_;
  e.to = state_;
  e.fault = fault_.kind;
  e.cylinder = cylinder;
  e.message = std::move(message);
  log_.Append(std::move(e));
}

Status ClawController::Refuse(TimePoint now, Status status) {
  Log(now, ControlEventKind::kCommandRefused, -1, status.message());
  return status;
}

}  // namespace clawplan::claw_control
