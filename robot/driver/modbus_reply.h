// The reply handling of ModbusClawDriver without the transport: what the
// driver does with the register values a read returned, as plain functions
// (no libmodbus context), so that they can be unit-tested and fuzzed
// (tests/fuzz/modbus_reply_fuzzer.cc). ModbusClawDriver calls exactly these.
#pragma once

#include <cstdint>
#include <string>

#include "clawplan/status.h"
#include "robot/driver/claw_driver.h"

namespace clawplan::claw::modbus_reply {

// The count check of a one-register FC 0x04 read: `n` is what
// modbus_read_input_registers returned (not -1). OK when n == 1, else
// DATA_LOSS "<what> at <peer>: reply holds n registers, asked for 1".
Status CheckRegisterCount(int n, const std::string& what, const std::string& peer);

// Raw input register -> reading, range-checked by register_map.h's
// decoders; an out-of-range value is DATA_LOSS naming the register and the
// raw value, with " (from <peer>)" appended.
Result<double> PressureFromReply(Cylinder cylinder, std::uint16_t raw, const std::string& peer);
Result<double> PositionFromReply(Cylinder cylinder, std::uint16_t raw, const std::string& peer);
Result<ClawStatus> StatusFromReply(std::uint16_t raw, const std::string& peer);

}  // namespace clawplan::claw::modbus_reply
