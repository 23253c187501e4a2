#include "robot/driver/modbus_claw_driver.h"

#include <cerrno>
#include <cstring>

#include <modbus/modbus.h>

#include "robot/driver/modbus_reply.h"
#include "robot/driver/register_map.h"

namespace clawplan::claw {
namespace {

void SetTimeout(modbus_t* ctx, std::chrono::milliseconds t) {
  const auto us = std::chrono::duration_cast<std::chrono::microseconds>(t).count();
  modbus_set_response_timeout(ctx, static_cast<uint32_t>(us / 1000000),
                              static_cast<uint32_t>(us % 1000000));
}

}  // namespace

Result<std::unique_ptr<ModbusClawDriver>> ModbusClawDriver::Create(
    ModbusClawDriverOptions options) {
  using T = ModbusClawDriverOptions::Transport;
  if (options.transport == T::kTcp) {
    if (options.host.empty()) return InvalidArgument("ModbusClawDriverOptions.host is empty");
    if (options.port < 1 || options.port > 65535) {
      return InvalidArgument("ModbusClawDriverOptions.port must be in 1..65535 (got " +
                             std::to_string(options.port) + ")");
    }
  } else if (options.transport == T::kRtu) {
    if (options.serial_device.empty()) {
      return InvalidArgument("ModbusClawDriverOptions.serial_device is empty");
    }
    if (options.baud <= 0) return InvalidArgument("ModbusClawDriverOptions.baud must be > 0");
    if (options.parity != 'N' && options.parity != 'E' && options.parity != 'O') {
      return InvalidArgument("ModbusClawDriverOptions.parity must be 'N', 'E' or 'O'");
    }
    if (options.data_bits < 5 || options.data_bits > 8) {
      return InvalidArgument("ModbusClawDriverOptions.data_bits must be in 5..8");
    }
    if (options.stop_bits != 1 && options.stop_bits != 2) {
      return InvalidArgument("ModbusClawDriverOptions.stop_bits must be 1 or 2");
    }
  } else {
    return InvalidArgument("ModbusClawDriverOptions.transport is unknown");
  }
  if (options.unit_id < 1 || options.unit_id > 247) {
    return InvalidArgument("ModbusClawDriverOptions.unit_id must be in 1..247 (got " +
                           std::to_string(options.unit_id) + ")");
  }
  if (options.response_timeout.count() <= 0) {
    return InvalidArgument("ModbusClawDriverOptions.response_timeout must be > 0");
  }
  return std::unique_ptr<ModbusClawDriver>(new ModbusClawDriver(std::move(options)));
}

ModbusClawDriver::ModbusClawDriver(ModbusClawDriverOptions options)
    : options_(std::move(options)) {}

ModbusClawDriver::~ModbusClawDriver() {
  std::lock_guard<std::mutex> lock(mu_);
  DisconnectLocked();
  if (ctx_ != nullptr) modbus_free(ctx_);
}

std::string ModbusClawDriver::Peer() const {
  if (options_.transport == ModbusClawDriverOptions::Transport::kRtu) {
    return options_.serial_device;
  }
  return options_.host + ":" + std::to_string(options_.port);
}

Status ModbusClawDriver::Connect() {
  std::lock_guard<std::mutex> lock(mu_);
  return ConnectLocked();
}

Status ModbusClawDriver::ConnectLocked() {
  if (connected_) return Status::Ok();
  if (ctx_ == nullptr) {
    if (options_.transport == ModbusClawDriverOptions::Transport::kTcp) {
      ctx_ = modbus_new_tcp_pi(options_.host.c_str(), std::to_string(options_.port).c_str());
    } else {
      ctx_ = modbus_new_rtu(options_.serial_device.c_str(), options_.baud, options_.parity,
                            options_.data_bits, options_.stop_bits);
    }
    if (ctx_ == nullptr) {
      return Internal("modbus context for " + Peer() + ": " + modbus_strerror(errno));
    }
    modbus_set_slave(ctx_, options_.unit_id);
    SetTimeout(ctx_, options_.response_timeout);
  }
  if (modbus_connect(ctx_) == -1) {
    const int e = errno;
    modbus_close(ctx_);
    if (e == ETIMEDOUT || e == EINPROGRESS) {
      return Status(StatusCode::kDeadlineExceeded,
                    "connect to " + Peer() + ": no answer within " +
                        std::to_string(options_.response_timeout.count()) + " ms");
    }
    return Status(StatusCode::kUnavailable, "connect to " + Peer() + ": " + modbus_strerror(e));
  }
  connected_ = true;
  return Status::Ok();
}

void ModbusClawDriver::DisconnectLocked() {
  if (connected_ && ctx_ != nullptr) modbus_close(ctx_);
  connected_ = false;
}

Status ModbusClawDriver::FailureLocked(const std::string& what, int e) {
  const std::string where = what + " at " + Peer() + ": ";
  const std::string text = modbus_strerror(e);
  switch (e) {
    case EMBXILFUN:
    case EMBXILADD:
    case EMBXILVAL:
      // The device refused the request: the register map does not match.
      return Internal(where + "device exception: " + text);
    case EMBXSBUSY:
    case EMBXSFAIL:
    case EMBXGPATH:
    case EMBXGTAR:
    case EMBXACK:
    case EMBXNACK:
    case EMBXMEMPAR:
      return Status(StatusCode::kUnavailable, where + "device exception: " + text);
    default:
      break;
  }
  // Anything else leaves the byte stream in an unknown state: reconnect.
  DisconnectLocked();
  if (e == ETIMEDOUT) {
    return Status(
        StatusCode::kDeadlineExceeded,
        where + "no reply within " + std::to_string(options_.response_timeout.count()) + " ms");
  }
  if (e == EMBBADCRC || e == EMBBADDATA || e == EMBBADEXC || e == EMBUNKEXC || e == EMBMDATA ||
      e == EMBBADSLAVE) {
    return DataLoss(where + "malformed reply: " + text);
  }
  return Status(StatusCode::kUnavailable, where + text);
}

Result<std::uint16_t> ModbusClawDriver::ReadInputRegister(int address, const std::string& what) {
  std::lock_guard<std::mutex> lock(mu_);
  CLAWPLAN_RETURN_IF_ERROR(ConnectLocked());
  std::uint16_t value = 0;
  errno = 0;
  const int n = modbus_read_input_registers(ctx_, address, 1, &value);
  if (n == -1) return FailureLocked(what, errno);
  Status count = modbus_reply::CheckRegisterCount(n, what, Peer());
  if (!count.ok()) {
    DisconnectLocked();
    return count;
  }
  return value;
}

Status ModbusClawDriver::CommandValves(Cylinder cylinder, ValveCommand command) {
  CLAWPLAN_RETURN_IF_ERROR(CheckCylinder(cylinder));
  if (command != ValveCommand::kHold && command != ValveCommand::kInflate &&
      command != ValveCommand::kVent) {
    return InvalidArgument("unknown valve command " + std::to_string(static_cast<int>(command)));
  }
  const int first = registers::InflateCoil(cylinder);
  const std::string what = "coils " + std::to_string(first) + ".." + std::to_string(first + 1) +
                           " (" + CylinderName(cylinder) + " inflate/vent, " +
                           ValveCommandName(command) + ")";
  const std::uint8_t bits[2] = {
      static_cast<std::uint8_t>(command == ValveCommand::kInflate ? 1 : 0),
      static_cast<std::uint8_t>(command == ValveCommand::kVent ? 1 : 0)};
  std::lock_guard<std::mutex> lock(mu_);
  CLAWPLAN_RETURN_IF_ERROR(ConnectLocked());
  errno = 0;
  const int n = modbus_write_bits(ctx_, first, 2, bits);
  if (n == -1) return FailureLocked(what, errno);
  if (n != 2) {
    DisconnectLocked();
    return DataLoss(what + " at " + Peer() + ": device acknowledged " + std::to_string(n) +
                    " coils, wrote 2");
  }
  return Status::Ok();
}

Status ModbusClawDriver::SetPressureSetpoint(Cylinder cylinder, double kpa) {
  CLAWPLAN_RETURN_IF_ERROR(CheckCylinder(cylinder));
  Result<std::uint16_t> raw = registers::EncodeSetpoint(cylinder, kpa);
  if (!raw.ok()) return raw.status();
  const int address = registers::SetpointRegister(cylinder);
  const std::string what = "holding register " + std::to_string(address) + " (" +
                           CylinderName(cylinder) + " set-point, raw " + std::to_string(*raw) + ")";
  std::lock_guard<std::mutex> lock(mu_);
  CLAWPLAN_RETURN_IF_ERROR(ConnectLocked());
  errno = 0;
  // libmodbus checks that the FC 0x06 echo matches what was written.
  if (modbus_write_register(ctx_, address, *raw) == -1) return FailureLocked(what, errno);
  return Status::Ok();
}

Result<double> ModbusClawDriver::ReadPressure(Cylinder cylinder) {
  CLAWPLAN_RETURN_IF_ERROR(CheckCylinder(cylinder));
  Result<std::uint16_t> raw = ReadInputRegister(registers::PressureRegister(cylinder),
                                                registers::DescribePressureRegister(cylinder));
  if (!raw.ok()) return raw.status();
  return modbus_reply::PressureFromReply(cylinder, *raw, Peer());
}

Result<double> ModbusClawDriver::ReadPosition(Cylinder cylinder) {
  CLAWPLAN_RETURN_IF_ERROR(CheckCylinder(cylinder));
  Result<std::uint16_t> raw = ReadInputRegister(registers::PositionRegister(cylinder),
                                                registers::DescribePositionRegister(cylinder));
  if (!raw.ok()) return raw.status();
  return modbus_reply::PositionFromReply(cylinder, *raw, Peer());
}

Result<ClawStatus> ModbusClawDriver::ReadStatus() {
  Result<std::uint16_t> raw = ReadInputRegister(
      registers::kStatusRegister,
      "input register " + std::to_string(registers::kStatusRegister) + " (status)");
  if (!raw.ok()) return raw.status();
  return modbus_reply::StatusFromReply(*raw, Peer());
}

}  // namespace clawplan::claw
