// The claw valve controller's Modbus register map (REGISTER_MAP.md is the
// prose version; this header is the one both ModbusClawDriver and
// PlantModbusServer use, so the two cannot drift apart).
//
// Addresses are 0-based protocol addresses. Cylinder index i: 0 upper,
// 1 lower, 2 left, 3 right.
//   coils             2i      inflate valve of cylinder i (1 = open)
//                     2i+1    vent valve of cylinder i (1 = open)
//   holding registers i       pressure set-point, 0.1 kPa per count, 0..7000
//   input registers   i       pressure, 0.1 kPa per count, 0..10000,
//                             0xFFFF = sensor invalid
//                     4+i     piston position, 0.01 mm per count, 0..1750
//                     8       status/fault word (bits below)
#pragma once

#include <cstdint>
#include <string>

#include "clawplan/status.h"
#include "robot/driver/claw_driver.h"
#include "robot/driver/cylinder.h"

namespace clawplan::claw::registers {

inline constexpr int kCoilCount = 2 * kCylinderCount;
inline constexpr int kHoldingRegisterCount = kCylinderCount;
inline constexpr int kInputRegisterCount = 2 * kCylinderCount + 1;

constexpr int InflateCoil(Cylinder c) { return 2 * CylinderIndex(c); }
constexpr int VentCoil(Cylinder c) { return 2 * CylinderIndex(c) + 1; }
constexpr int SetpointRegister(Cylinder c) { return CylinderIndex(c); }
constexpr int PressureRegister(Cylinder c) { return CylinderIndex(c); }
constexpr int PositionRegister(Cylinder c) { return kCylinderCount + CylinderIndex(c); }
inline constexpr int kStatusRegister = 2 * kCylinderCount;

// Scaling: engineering value = raw * scale.
inline constexpr double kPressureKpaPerCount = 0.1;
inline constexpr double kPositionMmPerCount = 0.01;
inline constexpr std::uint16_t kPressureMaxRaw = 10000;  // 1000.0 kPa
inline constexpr std::uint16_t kPressureInvalidRaw = 0xFFFF;
inline constexpr std::uint16_t kPositionMaxRaw = 1750;  // 17.50 mm
inline constexpr std::uint16_t kSetpointMaxRaw = 7000;  // 700.0 kPa

// Status word bits. Bits 0..3: pressure sensor of cylinder 0..3 invalid.
// Bit 8: pump ready. Every other bit is reserved and must read 0.
constexpr std::uint16_t SensorInvalidBit(Cylinder c) {
  return static_cast<std::uint16_t>(1u << CylinderIndex(c));
}
inline constexpr std::uint16_t kPumpReadyBit = 1u << 8;
inline constexpr std::uint16_t kDefinedStatusBits = 0x000F | kPumpReadyBit;

// The pressure a raw input register value stands for, kPa; DATA_LOSS naming
// the register and the raw value when it is the invalid marker or above
// kPressureMaxRaw.
Result<double> DecodePressure(Cylinder c, std::uint16_t raw);

// The piston position, mm; DATA_LOSS when raw > kPositionMaxRaw.
Result<double> DecodePosition(Cylinder c, std::uint16_t raw);

// The status word; DATA_LOSS when a reserved bit is set.
Result<ClawStatus> DecodeStatus(std::uint16_t raw);

// The raw set-point for `kpa`, rounded to the nearest count; INVALID_ARGUMENT
// when `kpa` is not finite or outside [0, kMaxSetpointKpa].
Result<std::uint16_t> EncodeSetpoint(Cylinder c, double kpa);

// Device side: the raw registers for a measured value, clamped into range.
std::uint16_t EncodePressure(double kpa, bool valid);
std::uint16_t EncodePosition(double mm);
std::uint16_t EncodeStatus(const ClawStatus& status);
double DecodeSetpointClamped(std::uint16_t raw);  // kPa, raw clamped to max

// "input register 0 (upper pressure)", for messages.
std::string DescribePressureRegister(Cylinder c);
std::string DescribePositionRegister(Cylinder c);

}  // namespace clawplan::claw::registers
