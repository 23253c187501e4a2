#include "robot/sim/simulated_claw_driver.h"

#include <string>

#include "robot/driver/register_map.h"

namespace clawplan::claw {
namespace {}  // namespace

Status SimulatedClawDriver::CommandValves(Cylinder cylinder, ValveCommand command) {
  CLAWPLAN_RETURN_IF_ERROR(CheckCylinder(cylinder));
  if (command != ValveCommand::kHold && command != ValveCommand::kInflate &&
      command != ValveCommand::kVent) {
    return InvalidArgument("unknown valve command " + std::to_string(static_cast<int>(command)));
  }
  plant_->SetValveCommand(cylinder, command);
  return Status::Ok();
}

Status SimulatedClawDriver::SetPressureSetpoint(Cylinder cylinder, double kpa) {
  CLAWPLAN_RETURN_IF_ERROR(CheckCylinder(cylinder));
  Result<std::uint16_t> raw = registers::EncodeSetpoint(cylinder, kpa);
  if (!raw.ok()) return raw.status();
  plant_->SetSetpoint(cylinder, registers::DecodeSetpointClamped(*raw));
  return Status::Ok();
}

Result<double> SimulatedClawDriver::ReadPressure(Cylinder cylinder) {
  CLAWPLAN_RETURN_IF_ERROR(CheckCylinder(cylinder));
  const CylinderReading r = plant_->Read(cylinder);
  return registers::DecodePressure(cylinder,
                                   registers::EncodePressure(r.pressure_kpa, r.pressure_valid));
}

Result<double> SimulatedClawDriver::ReadPosition(Cylinder cylinder) {
  CLAWPLAN_RETURN_IF_ERROR(CheckCylinder(cylinder));
  return registers::DecodePosition(cylinder,
                                   registers::EncodePosition(plant_->Read(cylinder).position_mm));
}

Result<ClawStatus> SimulatedClawDriver::ReadStatus() {
  return registers::DecodeStatus(registers::EncodeStatus(plant_->ReadStatus()));
}

}  // namespace clawplan::claw
