// DriverCylinderIo: claw::ClawDriver (Modbus or simulated) seen as the
// controller's claw_control::CylinderIo.
//
// The driver sets a cylinder's inflate and vent coils together
// (ValveCommand kHold / kInflate / kVent); the controller moves them one at
// a time. The adapter keeps the last confirmed state of both valves per
// cylinder and sends the pair that results; a failed command changes
// nothing it remembers. Asking for both valves open is refused
// (FAILED_PRECONDITION as INVALID_ARGUMENT) without touching the device:
// the controller always closes before it opens, so that never happens.
// SetPressureSetpoint writes the same set-point to all four cylinders.
//
// Link state: every call's outcome updates link_up(); UNAVAILABLE and
// DEADLINE_EXCEEDED put it down, any success puts it up. The optional
// callback runs on each transition (on the caller's thread).
#pragma once

#include <array>
#include <functional>
#include <string>

#include "robot/controller/cylinder_io.h"
#include "robot/driver/claw_driver.h"

namespace clawplan::adapter {

class DriverCylinderIo final : public claw_control::CylinderIo {
 public:
  // `driver` must outlive this object.
  explicit DriverCylinderIo(claw::ClawDriver* driver);

  Status CommandInflate(int cylinder, bool on) override;
  Status CommandVent(int cylinder, bool on) override;
  Status SetPressureSetpoint(double kpa) override;
  Result<double> ReadPressureKpa(int cylinder) override;
  Result<double> ReadPositionMm(int cylinder) override;

  bool link_up() const { return link_up_; }
  // (up, the error that put it down or "").
  void SetLinkCallback(std::function<void(bool, const std::string&)> callback) {
    link_callback_ = std::move(callback);
  }

 private:
  Status SendPair(int cylinder, bool inflate, bool vent);
  void Observe(const Status& status);

  claw::ClawDriver* driver_;
  std::array<bool, claw_control::kCylinderCount> inflate_{};
  std::array<bool, claw_control::kCylinderCount> vent_{};
  bool link_up_ = true;
  std::function<void(bool, const std::string&)> link_callback_;
};

}  // namespace clawplan::adapter
