// LinkWatchingDriver: a claw::ClawDriver decorator that passes every call
// through to the driver it wraps and keeps track of the link to the device.
//
//   LinkWatchingDriver link(modbus.get());
//   link.SetCallback([](bool up, const std::string& error) { ... });
//   ClawController::Create(&link, options);
//
// Every call's outcome updates link_up(): UNAVAILABLE and DEADLINE_EXCEEDED
// put it down, any success puts it up, other errors (DATA_LOSS: the device
// answered something unusable; INVALID_ARGUMENT) leave it as it is. The
// link is assumed up at construction. The callback runs on each transition,
// on the calling thread, after the call returned.
//
// Threads: as safe as the wrapped driver; link_up() may be read from any
// thread. The callback is not called concurrently with itself.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <string>

#include "robot/driver/claw_driver.h"

namespace clawplan::adapter {

class LinkWatchingDriver final : public claw::ClawDriver {
 public:
  // (up, the error that put it down or "").
  using LinkCallback = std::function<void(bool up, const std::string& error)>;

  // `driver` must outlive this object.
  explicit LinkWatchingDriver(claw::ClawDriver* driver) : driver_(driver) {}

  // Set before the first call.
  void SetCallback(LinkCallback callback) { callback_ = std::move(callback); }

  bool link_up() const { return link_up_.load(); }

  Status CommandValves(claw::Cylinder cylinder, claw::ValveCommand command) override;
  Status SetPressureSetpoint(claw::Cylinder cylinder, double kpa) override;
  Result<double> ReadPressure(claw::Cylinder cylinder) override;
  Result<double> ReadPosition(claw::Cylinder cylinder) override;
  Result<claw::ClawStatus> ReadStatus() override;

 private:
  void Observe(const Status& status);

  claw::ClawDriver* driver_;
  LinkCallback callback_;
  std::mutex mu_;  // serialises transitions and the callback
  std::atomic<bool> link_up_{true};
};

}  // namespace clawplan::adapter
