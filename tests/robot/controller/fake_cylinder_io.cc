#include "fake_cylinder_io.h"

#include <algorithm>
#include <string>

namespace clawplan::claw_control {

Status FakeCylinderIo::Check(int cylinder) const {
  if (link_down_) return Status(StatusCode::kUnavailable, "fake link down");
  if (cylinder < -1 || cylinder >= kCylinderCount) {
    return InvalidArgument("no cylinder " + std::to_string(cylinder));
  }
  return Status::Ok();
}

Status FakeCylinderIo::CommandInflate(int cylinder, bool on) {
  commands_.push_back({Command::kInflate, cylinder, on, 0.0});
  CLAWPLAN_RETURN_IF_ERROR(Check(cylinder));
  inflate_[cylinder] = on;
  return Status::Ok();
}

Status FakeCylinderIo::CommandVent(int cylinder, bool on) {
  commands_.push_back({Command::kVent, cylinder, on, 0.0});
  CLAWPLAN_RETURN_IF_ERROR(Check(cylinder));
  vent_[cylinder] = on;
  return Status::Ok();
}

Status FakeCylinderIo::SetPressureSetpoint(double kpa) {
  commands_.push_back({Command::kSetpoint, -1, true, kpa});
  CLAWPLAN_RETURN_IF_ERROR(Check(-1));
  setpoint_kpa_ = kpa;
  return Status::Ok();
}

Result<double> FakeCylinderIo::ReadPressureKpa(int cylinder) {
  Status st = Check(cylinder);
  if (!st.ok()) return st;
  if (drop_reads_[cylinder] > 0) {
    --drop_reads_[cylinder];
    return Status(StatusCode::kUnavailable, "fake dropout");
  }
  return pressure_[cylinder];
}

Result<double> FakeCylinderIo::ReadPositionMm(int cylinder) {
  Status st = Check(cylinder);
  if (!st.ok()) return st;
  return pressure_[cylinder] / 40.0;  // 10 mm stroke at 400 kPa
}

void FakeCylinderIo::Step(std::chrono::milliseconds dt) {
  const double s = std::chrono::duration<double>(dt).count();
  for (int i = 0; i < kCylinderCount; ++i) {
    double p = pressure_[i];
    if (inflate_[i] && !inflate_stuck_closed_[i] && p < setpoint_kpa_) {
      p = std::min(setpoint_kpa_, p + pump_kpa_per_s * s);
    }
    if (vent_[i] && !vent_stuck_closed_[i]) p -= vent_kpa_per_s * s;
    p -= leak_[i] * s;
    pressure_[i] = std::max(0.0, p);
  }
}

int FakeCylinderIo::vent_open_commands() const {
  return static_cast<int>(std::count_if(commands_.begin(), commands_.end(), [](const Command& c) {
    return c.kind == Command::kVent && c.on;
  }));
}

}  // namespace clawplan::claw_control
