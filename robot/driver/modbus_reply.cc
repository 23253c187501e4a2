#include "robot/driver/modbus_reply.h"

#include "robot/driver/register_map.h"

namespace clawplan::claw::modbus_reply {

Status CheckRegisterCount(int n, const std::string& what, const std::string& peer) {
  if (n == 1) return Status::Ok();
  return DataLoss(what + " at " + peer + ": reply holds " + std::to_string(n) +
                  " registers, asked for 1");
}

Result<double> PressureFromReply(Cylinder cylinder, std::uint16_t raw, const std::string& peer) {
  Result<double> kpa = registers::DecodePressure(cylinder, raw);
  if (!kpa.ok()) return DataLoss(kpa.status().message() + " (from " + peer + ")");
  return kpa;
}

Result<double> PositionFromReply(Cylinder cylinder, std::uint16_t raw, const std::string& peer) {
  Result<double> mm = registers::DecodePosition(cylinder, raw);
  if (!mm.ok()) return DataLoss(mm.status().message() + " (from " + peer + ")");
  return mm;
}

Result<ClawStatus> StatusFromReply(std::uint16_t raw, const std::string& peer) {
  Result<ClawStatus> status = registers::DecodeStatus(raw);
  if (!status.ok()) return DataLoss(status.status().message() + " (from " + peer + ")");
  return status;
}

}  // namespace clawplan::claw::modbus_reply
