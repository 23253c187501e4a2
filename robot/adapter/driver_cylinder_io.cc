#include "robot/adapter/driver_cylinder_io.h"

#include <string>

namespace clawplan::adapter {
namespace {

Status BadCylinder(int cylinder) {
  return InvalidArgument("cylinder " + std::to_string(cylinder) + " outside 0..3");
}

bool ValidCylinder(int cylinder) {
  return cylinder >= 0 && cylinder < claw_control::kCylinderCount;
}

}  // namespace

DriverCylinderIo::DriverCylinderIo(claw::ClawDriver* driver) : driver_(driver) {}

void DriverCylinderIo::Observe(const Status& status) {
  bool up = link_up_;
  if (status.ok()) {
    up = true;
  } else if (status.code() == StatusCode::kUnavailable ||
             status.code() == StatusCode::kDeadlineExceeded) {
    up = false;
  }
  if (up != link_up_) {
    link_up_ = up;
    if (link_callback_) link_callback_(up, up ? std::string() : status.ToString());
  }
}

Status DriverCylinderIo::SendPair(int cylinder, bool inflate, bool vent) {
  if (!ValidCylinder(cylinder)) return BadCylinder(cylinder);
  if (inflate && vent) {
    return InvalidArgument("cylinder " + std::to_string(cylinder) +
                           ": inflate and vent open at once is not a valve command");
  }
  const claw::ValveCommand command = inflate ? claw::ValveCommand::kInflate
                                     : vent  ? claw::ValveCommand::kVent
                                             : claw::ValveCommand::kHold;
  Status s = driver_->CommandValves(static_cast<claw::Cylinder>(cylinder), command);
  Observe(s);
  if (s.ok()) {
    inflate_[cylinder] = inflate;
    vent_[cylinder] = vent;
  }
  return s;
}

Status DriverCylinderIo::CommandInflate(int cylinder, bool on) {
  if (!ValidCylinder(cylinder)) return BadCylinder(cylinder);
  return SendPair(cylinder, on, vent_[cylinder]);
}

Status DriverCylinderIo::CommandVent(int cylinder, bool on) {
  if (!ValidCylinder(cylinder)) return BadCylinder(cylinder);
  return SendPair(cylinder, inflate_[cylinder], on);
}

Status DriverCylinderIo::SetPressureSetpoint(double kpa) {
  for (claw::Cylinder c : claw::kAllCylinders) {
    Status s = driver_->SetPressureSetpoint(c, kpa);
    Observe(s);
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Result<double> DriverCylinderIo::ReadPressureKpa(int cylinder) {
  if (!ValidCylinder(cylinder)) return BadCylinder(cylinder);
  Result<double> r = driver_->ReadPressure(static_cast<claw::Cylinder>(cylinder));
  Observe(r.ok() ? Status::Ok() : r.status());
  return r;
}

Result<double> DriverCylinderIo::ReadPositionMm(int cylinder) {
  if (!ValidCylinder(cylinder)) return BadCylinder(cylinder);
  Result<double> r = driver_->ReadPosition(static_cast<claw::Cylinder>(cylinder));
  Observe(r.ok() ? Status::Ok() : r.status());
  return r;
}

}  // namespace clawplan::adapter
