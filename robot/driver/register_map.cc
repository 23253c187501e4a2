#include "robot/driver/register_map.h"

#include <cmath>
#include <cstdio>

namespace clawplan::claw::registers {
namespace {

Status Corrupt(const std::string& what, std::uint16_t raw, const std::string& why) {
  return DataLoss(what + ": raw " + std::to_string(raw) + " " + why);
}

std::uint16_t ClampRound(double value, double per_count, std::uint16_t max_raw) {
  if (!std::isfinite(value) || value <= 0.0) return 0;
  const double counts = std::round(value / per_count);
  if (counts >= max_raw) return max_raw;
  return static_cast<std::uint16_t>(counts);
}

}  // namespace

std::string DescribePressureRegister(Cylinder c) {
  return "input register " + std::to_string(PressureRegister(c)) + " (" + CylinderName(c) +
         " pressure)";
}

std::string DescribePositionRegister(Cylinder c) {
  return "input register " + std::to_string(PositionRegister(c)) + " (" + CylinderName(c) +
         " position)";
}

Result<double> DecodePressure(Cylinder c, std::uint16_t raw) {
  if (raw == kPressureInvalidRaw) {
    return Corrupt(DescribePressureRegister(c), raw, "(0xFFFF): pressure sensor invalid");
  }
  if (raw > kPressureMaxRaw) {
    return Corrupt(DescribePressureRegister(c), raw,
                   "outside 0.." + std::to_string(kPressureMaxRaw));
  }
  return raw * kPressureKpaPerCount;
}

Result<double> DecodePosition(Cylinder c, std::uint16_t raw) {
  if (raw > kPositionMaxRaw) {
    return Corrupt(DescribePositionRegister(c), raw,
                   "outside 0.." + std::to_string(kPositionMaxRaw));
  }
  return raw * kPositionMmPerCount;
}

Result<ClawStatus> DecodeStatus(std::uint16_t raw) {
  if ((raw & ~kDefinedStatusBits) != 0) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "%04X", static_cast<unsigned>(raw));
    return Corrupt("input register " + std::to_string(kStatusRegister) + " (status)", raw,
                   std::string("(0x") + hex + "): reserved bits set");
  }
  ClawStatus status;
  status.raw = raw;
  for (Cylinder c : kAllCylinders) {
    status.pressure_sensor_invalid[CylinderIndex(c)] = (raw & SensorInvalidBit(c)) != 0;
  }
  status.pump_ready = (raw & kPumpReadyBit) != 0;
  return status;
}

Result<std::uint16_t> EncodeSetpoint(Cylinder c, double kpa) {
  if (!std::isfinite(kpa) || kpa < 0.0 || kpa > kMaxSetpointKpa) {
    return InvalidArgument(std::string(CylinderName(c)) + " pressure set-point must be in [0, " +
                           std::to_string(static_cast<int>(kMaxSetpointKpa)) + "] kPa (got " +
                           std::to_string(kpa) + ")");
  }
  return ClampRound(kpa, kPressureKpaPerCount, kSetpointMaxRaw);
}

std::uint16_t EncodePressure(double kpa, bool valid) {
  if (!valid) return kPressureInvalidRaw;
  return ClampRound(kpa, kPressureKpaPerCount, kPressureMaxRaw);
}

std::uint16_t EncodePosition(double mm) {
  return ClampRound(mm, kPositionMmPerCount, kPositionMaxRaw);
}

std::uint16_t EncodeStatus(const ClawStatus& status) {
  std::uint16_t raw = 0;
  for (Cylinder c : kAllCylinders) {
    if (status.pressure_sensor_invalid[CylinderIndex(c)]) raw |= SensorInvalidBit(c);
  }
  if (status.pump_ready) raw |= kPumpReadyBit;
  return raw;
}

double DecodeSetpointClamped(std::uint16_t raw) {
  if (raw > kSetpointMaxRaw) raw = kSetpointMaxRaw;
  return raw * kPressureKpaPerCount;
}

}  // namespace clawplan::claw::registers
