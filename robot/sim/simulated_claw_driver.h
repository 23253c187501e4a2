// SimulatedClawDriver: ClawDriver over an in-process SimulatedPlant, for
// unit tests of code above the driver (the controller) without sockets.
//
// It goes through the same register encoding as the Modbus backend: a
// set-point is rounded to 0.1 kPa, readings are quantised to the register
// resolution and validated by the same decoders, so a sensor dropout is
// DATA_LOSS here exactly as over Modbus. Time does not pass by itself: the
// test steps the plant (or starts its real-time thread).
#pragma once

#include "robot/driver/claw_driver.h"
#include "robot/sim/simulated_plant.h"

namespace clawplan::claw {

class SimulatedClawDriver final : public ClawDriver {
 public:
  // `plant` must outlive the driver.
  explicit SimulatedClawDriver(SimulatedPlant* plant) : plant_(plant) {}

  Status CommandValves(Cylinder cylinder, ValveCommand command) override;
  Status SetPressureSetpoint(Cylinder cylinder, double kpa) override;
  Result<double> ReadPressure(Cylinder cylinder) override;
  Result<double> ReadPosition(Cylinder cylinder) override;
  Result<ClawStatus> ReadStatus() override;

 private:
  SimulatedPlant* plant_;
};

}  // namespace clawplan::claw
