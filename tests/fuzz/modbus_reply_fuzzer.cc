// libFuzzer target: the Modbus claw driver's reply handling
// (robot/driver/modbus_reply.h, which ModbusClawDriver calls, and the
// register_map.h decoders under it) on arbitrary register arrays.
//
// Input: byte 0 is the register count `n` the "reply" claims (as a signed
// byte, so 0, negative-looking and large counts all occur); the rest is an
// array of little-endian uint16 input register values, taken in register
// map order (0..3 pressures, 4..7 positions, 8 status, then again). Each
// value is decoded as the register its index stands for, and checked:
//   * OK readings are in range and re-encode (device side) to the same raw;
//   * errors are DATA_LOSS naming the register, the raw value and the peer;
// The trailing odd byte, if any, is read as a set-point request to
// EncodeSetpoint (percent of the maximum), which must be in range.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "robot/driver/modbus_reply.h"
#include "robot/driver/register_map.h"

namespace {

namespace reg = clawplan::claw::registers;
namespace reply = clawplan::claw::modbus_reply;
using clawplan::StatusCode;
using clawplan::claw::Cylinder;

const std::string kPeer = "fuzz:1502";

[[noreturn]] void Violated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz invariant violated: %s: %s\n", what, detail.c_str());
  std::abort();
}

void CheckError(const clawplan::Status& s, const std::string& reg_name, std::uint16_t raw) {
  if (s.code() != StatusCode::kDataLoss) Violated("not DATA_LOSS", s.message());
  const std::string& m = s.message();
  if (m.rfind(reg_name, 0) != 0) Violated("message does not name the register", m);
  if (m.find("raw " + std::to_string(raw)) == std::string::npos) {
    Violated("message does not give the raw value", m);
  }
  if (m.find("(from " + kPeer + ")") == std::string::npos) {
    Violated("message does not name the peer", m);
  }
}

void DecodeRegister(int address, std::uint16_t raw) {
  if (address < clawplan::claw::kCylinderCount) {
    const Cylinder c = clawplan::claw::kAllCylinders[address];
    clawplan::Result<double> kpa = reply::PressureFromReply(c, raw, kPeer);
    if (!kpa.ok()) return CheckError(kpa.status(), reg::DescribePressureRegister(c), raw);
    if (!(*kpa >= 0 && *kpa <= reg::kPressureMaxRaw * reg::kPressureKpaPerCount)) {
      Violated("pressure out of range", std::to_string(*kpa));
    }
    if (reg::EncodePressure(*kpa, true) != raw) Violated("pressure does not round-trip", "");
  } else if (address < 2 * clawplan::claw::kCylinderCount) {
    const Cylinder c = clawplan::claw::kAllCylinders[address - clawplan::claw::kCylinderCount];
    clawplan::Result<double> mm = reply::PositionFromReply(c, raw, kPeer);
    if (!mm.ok()) return CheckError(mm.status(), reg::DescribePositionRegister(c), raw);
    if (!(*mm >= 0 && *mm <= reg::kPositionMaxRaw * reg::kPositionMmPerCount)) {
      Violated("position out of range", std::to_string(*mm));
    }
    if (reg::EncodePosition(*mm) != raw) Violated("position does not round-trip", "");
  } else {
    clawplan::Result<clawplan::claw::ClawStatus> st = reply::StatusFromReply(raw, kPeer);
    if (!st.ok()) return CheckError(st.status(), "input register 8 (status)", raw);
    if (st->raw != raw || reg::EncodeStatus(*st) != raw) {
      Violated("status does not round-trip", std::to_string(raw));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int n = static_cast<std::int8_t>(data[0]);
  clawplan::Status count = reply::CheckRegisterCount(n, "input register 0", kPeer);
  if (count.ok() != (n == 1)) Violated("register count check", std::to_string(n));
  if (!count.ok() && count.code() != StatusCode::kDataLoss) Violated("count: not DATA_LOSS", "");

  const std::uint8_t* regs = data + 1;
  const std::size_t values = (size - 1) / 2;
  for (std::size_t i = 0; i < values; ++i) {
    const std::uint16_t raw =
        static_cast<std::uint16_t>(regs[2 * i] | (static_cast<unsigned>(regs[2 * i + 1]) << 8));
    DecodeRegister(static_cast<int>(i % reg::kInputRegisterCount), raw);
  }
  if ((size - 1) % 2 == 1) {
    const double kpa = data[size - 1] / 100.0 * clawplan::claw::kMaxSetpointKpa;
    for (Cylinder c : clawplan::claw::kAllCylinders) {
      clawplan::Result<std::uint16_t> sp = reg::EncodeSetpoint(c, kpa);
      if (!sp.ok()) {
        if (kpa <= clawplan::claw::kMaxSetpointKpa)
          Violated("set-point refused", sp.status().message());
        continue;
      }
      if (*sp > reg::kSetpointMaxRaw) Violated("set-point above max", std::to_string(*sp));
      if (std::abs(reg::DecodeSetpointClamped(*sp) - kpa) > 0.05 + 1e-9) {
        Violated("set-point does not round-trip", std::to_string(kpa));
      }
    }
  }
  return 0;
}
