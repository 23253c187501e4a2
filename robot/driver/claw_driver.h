// ClawDriver: the robot-side interface to the claw's valves and sensors.
//
// One implementation talks Modbus to the claw's valve controller
// (modbus_claw_driver.h); another drives an in-process SimulatedPlant
// (simulated_claw_driver.h). Every call returns a Status or a Result and
// never throws. The codes a caller can rely on:
//   INVALID_ARGUMENT   a set-point outside [0, kMaxSetpointKpa] or not finite;
//   DEADLINE_EXCEEDED  the device did not answer within the response timeout;
//   UNAVAILABLE        no connection (refused, reset, closed);
//   DATA_LOSS          the device answered something that cannot be used: a
//                      value outside its register's documented range, a
//                      pressure sensor that reports itself invalid, reserved
//                      status bits set, a malformed frame. The message names
//                      the register and the raw value, e.g.
//                      "input register 0 (upper pressure): raw 20000 outside 0..10000".
// A driver never returns a value it could not validate.
//
// Implementations are safe to call from several threads (calls serialise).
#pragma once

#include <array>
#include <cstdint>

#include "clawplan/status.h"
#include "robot/driver/cylinder.h"

namespace clawplan::claw {

// The valve controller's status/fault word, decoded (REGISTER_MAP.md).
struct ClawStatus {
  std::uint16_t raw = 0;
  // Bit i: the pressure sensor of cylinder i reads invalid (dropout).
  std::array<bool, kCylinderCount> pressure_sensor_invalid{};
  // The pump runs and supplies pressure.
  bool pump_ready = false;

  bool any_sensor_invalid() const {
    for (bool b : pressure_sensor_invalid) {
      if (b) return true;
    }
    return false;
  }
};

class ClawDriver {
 public:
  virtual ~ClawDriver() = default;

  // Sets the valve pair of `cylinder` (see ValveCommand). OK once the
  // device has acknowledged the command.
  virtual Status CommandValves(Cylinder cylinder, ValveCommand command) = 0;

  // Sets the pressure-control valve's set-point of `cylinder`, kPa gauge,
  // in [0, kMaxSetpointKpa]; resolution 0.1 kPa (rounded to nearest).
  virtual Status SetPressureSetpoint(Cylinder cylinder, double kpa) = 0;

  // The cylinder's pressure, kPa gauge, in [0, 1000]; DATA_LOSS when the
  // sensor reports a dropout.
  virtual Result<double> ReadPressure(Cylinder cylinder) = 0;

  // The piston position, mm from the retracted end, in [0, kStrokeMm].
  virtual Result<double> ReadPosition(Cylinder cylinder) = 0;

  // The status/fault word.
  virtual Result<ClawStatus> ReadStatus() = 0;
};

}  // namespace clawplan::claw
