#include "robot/sim/plant_modbus_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <vector>

#include <modbus/modbus.h>

#include "robot/driver/register_map.h"

namespace clawplan::claw {

Result<std::unique_ptr<PlantModbusServer>> PlantModbusServer::Start(
    SimulatedPlant* plant, PlantModbusServerOptions options) {
  if (plant == nullptr) return InvalidArgument("PlantModbusServer needs a plant");
  if (options.port < 0 || options.port > 65535) {
    return InvalidArgument("PlantModbusServerOptions.port must be in 0..65535");
  }
  if (options.unit_id < 1 || options.unit_id > 247) {
    return InvalidArgument("PlantModbusServerOptions.unit_id must be in 1..247");
  }
  std::unique_ptr<PlantModbusServer> server(new PlantModbusServer(plant, options));
  const std::string where = options.host + ":" + std::to_string(options.port);
  server->ctx_ = modbus_new_tcp(options.host.c_str(), options.port);
  if (server->ctx_ == nullptr) {
    return Internal("modbus server context for " + where + ": " + modbus_strerror(errno));
  }
  modbus_set_slave(server->ctx_, options.unit_id);
  modbus_set_indication_timeout(server->ctx_, 1, 0);
  server->mapping_ = modbus_mapping_new(registers::kCoilCount, 0, registers::kHoldingRegisterCount,
                                        registers::kInputRegisterCount);
  if (server->mapping_ == nullptr) {
    return Internal(std::string("modbus_mapping_new: ") + modbus_strerror(errno));
  }
  for (Cylinder c : kAllCylinders) {
    server->mapping_->tab_registers[registers::SetpointRegister(c)] =
        registers::EncodePressure(plant->Setpoint(c), true);
  }
  server->listen_fd_ = modbus_tcp_listen(server->ctx_, 8);
  if (server->listen_fd_ == -1) {
    return Status(StatusCode::kUnavailable, "listen on " + where + ": " + modbus_strerror(errno));
  }
  sockaddr_in addr{};
  socklen_t len = sizeof addr;
  if (getsockname(server->listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    return Internal(std::string("getsockname: ") + std::strerror(errno));
  }
  server->port_ = ntohs(addr.sin_port);
  {
    std::lock_guard<std::mutex> lock(server->mu_);
    server->RefreshInputsLocked();
  }
  server->thread_ = std::thread([s = server.get()] { s->Serve(); });
  return server;
}

PlantModbusServer::PlantModbusServer(SimulatedPlant* plant, PlantModbusServerOptions options)
    : plant_(plant), options_(std::move(options)) {}

PlantModbusServer::~PlantModbusServer() {
  Stop();
  if (mapping_ != nullptr) modbus_mapping_free(mapping_);
  if (ctx_ != nullptr) modbus_free(ctx_);
}

void PlantModbusServer::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (listen_fd_ != -1) {
    close(listen_fd_);
    listen_fd_ = -1;
  }
}

void PlantModbusServer::InjectInputRegister(int address, std::uint16_t raw) {
  std::lock_guard<std::mutex> lock(mu_);
  injected_[address] = raw;
  RefreshInputsLocked();
}

void PlantModbusServer::ClearInjectedInputRegisters() {
  std::lock_guard<std::mutex> lock(mu_);
  injected_.clear();
  RefreshInputsLocked();
}

void PlantModbusServer::RefreshInputsLocked() {
  std::uint16_t* in = mapping_->tab_input_registers;
  for (Cylinder c : kAllCylinders) {
    const CylinderReading r = plant_->Read(c);
    in[registers::PressureRegister(c)] =
        registers::EncodePressure(r.pressure_kpa, r.pressure_valid);
    in[registers::PositionRegister(c)] = registers::EncodePosition(r.position_mm);
  }
  in[registers::kStatusRegister] = registers::EncodeStatus(plant_->ReadStatus());
  for (const auto& [address, raw] : injected_) {
    if (address >= 0 && address < registers::kInputRegisterCount) in[address] = raw;
  }
}

void PlantModbusServer::ApplyWriteLocked(const std::uint8_t* req, int length) {
  // The coils and holding registers as they will be once modbus_reply has
  // executed this request (same checks as libmodbus: a request it answers
  // with an exception changes nothing).
  std::array<std::uint8_t, registers::kCoilCount> bits;
  std::array<std::uint16_t, registers::kHoldingRegisterCount> regs;
  std::copy_n(mapping_->tab_bits, bits.size(), bits.begin());
  std::copy_n(mapping_->tab_registers, regs.size(), regs.begin());
  const int h = modbus_get_header_length(ctx_);
  if (length < h + 5) return;
  const int function = req[h];
  const int address = (req[h + 1] << 8) | req[h + 2];
  const int word = (req[h + 3] << 8) | req[h + 4];  // value or count
  switch (function) {
    case MODBUS_FC_WRITE_SINGLE_COIL:
      if (address >= static_cast<int>(bits.size()) || (word != 0xFF00 && word != 0)) return;
      bits[address] = word == 0xFF00 ? 1 : 0;
      break;
    case MODBUS_FC_WRITE_MULTIPLE_COILS:
      if (word < 1 || address + word > static_cast<int>(bits.size()) ||
          length < h + 6 + (word + 7) / 8) {
        return;
      }
      for (int k = 0; k < word; ++k) bits[address + k] = (req[h + 6 + k / 8] >> (k % 8)) & 1;
      break;
    case MODBUS_FC_WRITE_SINGLE_REGISTER:
      if (address >= static_cast<int>(regs.size())) return;
      regs[address] = static_cast<std::uint16_t>(word);
      break;
    case MODBUS_FC_WRITE_MULTIPLE_REGISTERS:
      if (word < 1 || address + word > static_cast<int>(regs.size()) || length < h + 6 + 2 * word) {
        return;
      }
      for (int k = 0; k < word; ++k) {
        regs[address + k] =
            static_cast<std::uint16_t>((req[h + 6 + 2 * k] << 8) | req[h + 7 + 2 * k]);
      }
      break;
    default:
      return;  // reads (and FC 0x17, unused by the driver) change nothing here
  }
  for (Cylinder c : kAllCylinders) {
    plant_->SetValves(c, bits[registers::InflateCoil(c)] != 0, bits[registers::VentCoil(c)] != 0);
    plant_->SetSetpoint(c, registers::DecodeSetpointClamped(regs[registers::SetpointRegister(c)]));
  }
}

void PlantModbusServer::Serve() {
  std::vector<int> clients;
  std::vector<std::uint8_t> query(MODBUS_TCP_MAX_ADU_LENGTH);
  while (!stop_.load()) {
    fd_set readable;
    FD_ZERO(&readable);
    FD_SET(listen_fd_, &readable);
    int max_fd = listen_fd_;
    for (int fd : clients) {
      FD_SET(fd, &readable);
      if (fd > max_fd) max_fd = fd;
    }
    timeval tv{0, 50000};  // bounds how long Stop() waits
    const int ready = select(max_fd + 1, &readable, nullptr, nullptr, &tv);
    if (ready <= 0) continue;  // timeout or EINTR
    if (FD_ISSET(listen_fd_, &readable)) {
      sockaddr_in peer{};
      socklen_t len = sizeof peer;
      const int fd = accept(listen_fd_, reinterpret_cast<sockaddr*>(&peer), &len);
      if (fd != -1) clients.push_back(fd);
    }
    for (auto it = clients.begin(); it != clients.end();) {
      const int fd = *it;
      if (!FD_ISSET(fd, &readable)) {
        ++it;
        continue;
      }
      modbus_set_socket(ctx_, fd);
      const int rc = modbus_receive(ctx_, query.data());
      if (rc > 0) {
        std::lock_guard<std::mutex> lock(mu_);
        // A write reaches the plant before its acknowledgement leaves, as on
        // a real device: once the driver's call returns, the plant has it.
        ApplyWriteLocked(query.data(), rc);
        RefreshInputsLocked();
        if (modbus_reply(ctx_, query.data(), rc, mapping_) != -1) ++requests_served_;
        ++it;
      } else if (rc == 0) {
        ++it;  // a request for another unit: ignored
      } else {
        close(fd);  // peer closed or sent garbage
        it = clients.erase(it);
      }
    }
  }
  for (int fd : clients) close(fd);
  modbus_set_socket(ctx_, -1);
}

}  // namespace clawplan::claw
