#include "fake_claw_driver.h"

#include <algorithm>

namespace clawplan::claw_control {

Status FakeClawDriver::Check(claw::Cylinder cylinder) const {
  if (link_down_) return Status(StatusCode::kUnavailable, "fake link down");
  return claw::CheckCylinder(cylinder);
}

Status FakeClawDriver::CommandValves(claw::Cylinder cylinder, claw::ValveCommand command) {
  commands_.push_back({Command::kValves, claw::CylinderIndex(cylinder), command, 0.0});
  CLAWPLAN_RETURN_IF_ERROR(Check(cylinder));
  valves_[claw::CylinderIndex(cylinder)] = command;
  return Status::Ok();
}

Status FakeClawDriver::SetPressureSetpoint(claw::Cylinder cylinder, double kpa) {
  commands_.push_back(
      {Command::kSetpoint, claw::CylinderIndex(cylinder), claw::ValveCommand::kHold, kpa});
  CLAWPLAN_RETURN_IF_ERROR(Check(cylinder));
  setpoint_kpa_[claw::CylinderIndex(cylinder)] = kpa;
  return Status::Ok();
}

Result<double> FakeClawDriver::ReadPressure(claw::Cylinder cylinder) {
  CLAWPLAN_RETURN_IF_ERROR(Check(cylinder));
  const int i = claw::CylinderIndex(cylinder);
  if (drop_reads_[i] > 0) {
    --drop_reads_[i];
    return Status(StatusCode::kUnavailable, "fake dropout");
  }
  return pressure_[i];
}

Result<double> FakeClawDriver::ReadPosition(claw::Cylinder cylinder) {
  CLAWPLAN_RETURN_IF_ERROR(Check(cylinder));
  return pressure_[claw::CylinderIndex(cylinder)] / 40.0;  // 10 mm stroke at 400 kPa
}

Result<claw::ClawStatus> FakeClawDriver::ReadStatus() {
  if (link_down_) return Status(StatusCode::kUnavailable, "fake link down");
  claw::ClawStatus status;
  status.pump_ready = true;
  return status;
}

void FakeClawDriver::Step(std::chrono::milliseconds dt) {
  const double s = std::chrono::duration<double>(dt).count();
  for (int i = 0; i < claw::kCylinderCount; ++i) {
    double p = pressure_[i];
    if (inflate_open(i) && !inflate_stuck_closed_[i] && p < setpoint_kpa_[i]) {
      p = std::min(setpoint_kpa_[i], p + pump_kpa_per_s * s);
    }
    if (vent_open(i) && !vent_stuck_closed_[i]) p -= vent_kpa_per_s * s;
    p -= leak_[i] * s;
    pressure_[i] = std::max(0.0, p);
  }
}

int FakeClawDriver::vent_open_commands() const {
  return static_cast<int>(std::count_if(commands_.begin(), commands_.end(), [](const Command& c) {
    return c.kind == Command::kValves && c.valves == claw::ValveCommand::kVent;
  }));
}

}  // namespace clawplan::claw_control
