// ModbusClawDriver: ClawDriver over libmodbus, to the claw's valve
// controller (or PlantModbusServer in tests), register map in
// register_map.h / REGISTER_MAP.md.
//
// Transport: Modbus TCP (default) or Modbus RTU over a serial line
// (ModbusClawDriverOptions::transport = kRtu; compiled and documented, not
// exercised by the tests). The connection is opened lazily on the first
// call and reopened on the next call after any transport failure or
// timeout (a late reply must never be taken for the answer to a later
// request). Each call is one Modbus transaction:
//   CommandValves        FC 0x0F write 2 coils (inflate, vent) at once
//   SetPressureSetpoint  FC 0x06 write the cylinder's holding register
//   ReadPressure         FC 0x04 read 1 input register
//   ReadPosition         FC 0x04 read 1 input register
//   ReadStatus           FC 0x04 read 1 input register
// Errors: a response timeout -> DEADLINE_EXCEEDED; refused/reset/closed
// connection -> UNAVAILABLE; a malformed frame or out-of-range value ->
// DATA_LOSS naming the register; a Modbus exception from the device ->
// UNAVAILABLE (busy/failure) or INTERNAL (illegal function/address/value:
// a register-map mismatch). Messages name the register and the device:
// "input register 0 (upper pressure) at 127.0.0.1:1502: no reply within 200 ms",
// "input register 0 (upper pressure): raw 20000 outside 0..10000 (from 127.0.0.1:1502)".
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include "robot/driver/claw_driver.h"

typedef struct _modbus modbus_t;  // <modbus/modbus.h>, kept out of the header

namespace clawplan::claw {

struct ModbusClawDriverOptions {
  enum class Transport { kTcp, kRtu };
  Transport transport = Transport::kTcp;

  // TCP: host (IPv4 address or name) and port.
  std::string host = "127.0.0.1";
  int port = 502;

  // RTU: serial device, line settings (8N1 at 115200 baud by default).
  std::string serial_device = "/dev/ttyUSB0";
  int baud = 115200;
  char parity = 'N';  // 'N', 'E' or 'O'
  int data_bits = 8;
  int stop_bits = 1;

  // Modbus unit (slave) id of the valve controller, 1..247.
  int unit_id = 1;
  // How long one request waits for its reply (also bounds the TCP connect).
  std::chrono::milliseconds response_timeout{200};
};

class ModbusClawDriver final : public ClawDriver {
 public:
  // INVALID_ARGUMENT naming the first bad option; does not connect.
  static Result<std::unique_ptr<ModbusClawDriver>> Create(ModbusClawDriverOptions options);
  ~ModbusClawDriver() override;

  Status CommandValves(Cylinder cylinder, ValveCommand command) override;
  Status SetPressureSetpoint(Cylinder cylinder, double kpa) override;
  Result<double> ReadPressure(Cylinder cylinder) override;
  Result<double> ReadPosition(Cylinder cylinder) override;
  Result<ClawStatus> ReadStatus() override;

  // Opens the connection now (calls do it lazily anyway).
  Status Connect();

 private:
  explicit ModbusClawDriver(ModbusClawDriverOptions options);
  Status ConnectLocked();
  void DisconnectLocked();
  // Maps the errno of a failed libmodbus call; drops the connection when
  // the failure leaves the stream in an unknown state.
  Status FailureLocked(const std::string& what, int error);
  Result<std::uint16_t> ReadInputRegister(int address, const std::string& what);
  std::string Peer() const;

  const ModbusClawDriverOptions options_;
  std::mutex mu_;
  modbus_t* ctx_ = nullptr;
  bool connected_ = false;
};

}  // namespace clawplan::claw
