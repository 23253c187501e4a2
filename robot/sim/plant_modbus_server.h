// PlantModbusServer: a SimulatedPlant served as a Modbus TCP device (the
// claw's valve controller as the register map describes it), so tests
// exercise ModbusClawDriver over a real socket. A test fake.
//
// Uses libmodbus's server side (modbus_mapping_new, modbus_receive,
// modbus_reply) on its own thread; several clients may be connected at
// once (served one request at a time). Before each reply the input
// registers are refreshed from the plant, and a write (FC 0x05, 0x06,
// 0x0F, 0x10) is applied to the plant's valves and set-points, so that
// when the driver's call returns the plant already has the command. Requests outside the map get
// the ILLEGAL DATA ADDRESS exception (libmodbus does that).
//
// The plant's time does not pass through the server: step it, or start its
// real-time thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "clawplan/status.h"
#include "robot/sim/simulated_plant.h"

typedef struct _modbus modbus_t;
typedef struct _modbus_mapping_t modbus_mapping_t;

namespace clawplan::claw {

struct PlantModbusServerOptions {
  std::string host = "127.0.0.1";  // loopback only in tests
  int port = 0;                    // 0: the kernel picks a free port (see port())
  int unit_id = 1;
};

class PlantModbusServer {
 public:
  // Binds and starts serving `plant` (which must outlive the server).
  // UNAVAILABLE when the address cannot be bound.
  static Result<std::unique_ptr<PlantModbusServer>> Start(SimulatedPlant* plant,
                                                          PlantModbusServerOptions options = {});
  ~PlantModbusServer();  // Stop()
  PlantModbusServer(const PlantModbusServer&) = delete;
  PlantModbusServer& operator=(const PlantModbusServer&) = delete;

  // The bound TCP port.
  int port() const { return port_; }

  // Closes the listening socket and every connection, joins the thread
  // (within ~50 ms). Idempotent.
  void Stop();

  // Fault injection for driver tests: input register `address` answers
  // `raw` instead of the plant's value until ClearInjectedInputRegisters().
  void InjectInputRegister(int address, std::uint16_t raw);
  void ClearInjectedInputRegisters();

  // Requests answered so far.
  long requests_served() const { return requests_served_.load(); }

 private:
  PlantModbusServer(SimulatedPlant* plant, PlantModbusServerOptions options);
  void Serve();
  void RefreshInputsLocked();
  void ApplyWriteLocked(const std::uint8_t* request, int length);

  SimulatedPlant* const plant_;
  const PlantModbusServerOptions options_;
  modbus_t* ctx_ = nullptr;
  modbus_mapping_t* mapping_ = nullptr;
  int listen_fd_ = -1;
  int port_ = 0;

  std::mutex mu_;  // mapping_ and injected_
  std::map<int, std::uint16_t> injected_;
  std::atomic<bool> stop_{false};
  std::atomic<long> requests_served_{0};
  std::thread thread_;
};

}  // namespace clawplan::claw
