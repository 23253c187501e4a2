#include "robot/adapter/link_watching_driver.h"

namespace clawplan::adapter {

void LinkWatchingDriver::Observe(const Status& status) {
  bool up;
  if (status.ok()) {
    up = true;
  } else if (status.code() == StatusCode::kUnavailable ||
             status.code() == StatusCode::kDeadlineExceeded) {
    up = false;
  } else {
    return;
  }
  std::lock_guard<std::mutex> lock(mu_);
  if (link_up_.load() == up) return;
  link_up_.store(up);
  if (callback_) callback_(up, up ? std::string() : status.ToString());
}

Status LinkWatchingDriver::CommandValves(claw::Cylinder cylinder, claw::ValveCommand command) {
  Status s = driver_->CommandValves(cylinder, command);
  Observe(s);
  return s;
}

Status LinkWatchingDriver::SetPressureSetpoint(claw::Cylinder cylinder, double kpa) {
  Status s = driver_->SetPressureSetpoint(cylinder, kpa);
  Observe(s);
  return s;
}

Result<double> LinkWatchingDriver::ReadPressure(claw::Cylinder cylinder) {
  Result<double> r = driver_->ReadPressure(cylinder);
  Observe(r.ok() ? Status::Ok() : r.status());
  return r;
}

Result<double> LinkWatchingDriver::ReadPosition(claw::Cylinder cylinder) {
  Result<double> r = driver_->ReadPosition(cylinder);
  Observe(r.ok() ? Status::Ok() : r.status());
  return r;
}

Result<claw::ClawStatus> LinkWatchingDriver::ReadStatus() {
  Result<claw::ClawStatus> r = driver_->ReadStatus();
  Observe(r.ok() ? Status::Ok() : r.status());
  return r;
}

}  // namespace clawplan::adapter
