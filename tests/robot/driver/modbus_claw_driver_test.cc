// ModbusClawDriver against PlantModbusServer (a SimulatedPlant behind a
// libmodbus TCP server) on 127.0.0.1: round trips, faults, a stopped and a
// silent server, out-of-range register values injected into the mapping.
#include "robot/driver/modbus_claw_driver.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <thread>

#include <gtest/gtest.h>

#include "robot/driver/register_map.h"
#include "robot/sim/plant_modbus_server.h"
#include "robot/sim/simulated_plant.h"

namespace clawplan::claw {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

bool Contains(const Status& st, const std::string& text) {
  return st.message().find(text) != std::string::npos;
}

class ModbusClawDriverTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<std::unique_ptr<PlantModbusServer>> server = PlantModbusServer::Start(&plant_);
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    server_ = std::move(server).value();
    ASSERT_GT(server_->port(), 0);
    ModbusClawDriverOptions options;
    options.host = "127.0.0.1";
    options.port = server_->port();
    options.response_timeout = std::chrono::milliseconds(200);
    Result<std::unique_ptr<ModbusClawDriver>> driver = ModbusClawDriver::Create(options);
    ASSERT_TRUE(driver.ok()) << driver.status().ToString();
    driver_ = std::move(driver).value();
  }

  SimulatedPlant plant_;
  std::unique_ptr<PlantModbusServer> server_;
  std::unique_ptr<ModbusClawDriver> driver_;
};

TEST_F(ModbusClawDriverTest, SetPointsValvesPressuresAndPositionsRoundTrip) {
  const double setpoints[] = {400.0, 350.5, 300.0, 123.4};
  for (Cylinder c : kAllCylinders) {
    ASSERT_TRUE(driver_->SetPressureSetpoint(c, setpoints[CylinderIndex(c)]).ok());
    Status st = driver_->CommandValves(c, ValveCommand::kInflate);
    ASSERT_TRUE(st.ok()) << st.ToString();
  }
  for (Cylinder c : kAllCylinders) {
    EXPECT_NEAR(plant_.Setpoint(c), setpoints[CylinderIndex(c)], 0.05) << CylinderName(c);
  }
  plant_.Step(2.0);
  for (Cylinder c : kAllCylinders) {
    Result<double> p = driver_->ReadPressure(c);
    ASSERT_TRUE(p.ok()) << p.status().ToString();
    EXPECT_NEAR(*p, plant_.Read(c).pressure_kpa, 0.05 + 1e-9);
    EXPECT_NEAR(*p, setpoints[CylinderIndex(c)], 1.0) << CylinderName(c);
    Result<double> x = driver_->ReadPosition(c);
    ASSERT_TRUE(x.ok()) << x.status().ToString();
    EXPECT_NEAR(*x, plant_.Read(c).position_mm, 0.005 + 1e-9);
  }
  EXPECT_NEAR(*driver_->ReadPosition(Cylinder::kUpper), kStrokeMm, 0.01);
  // 123.4 kPa is part way between breakaway (30) and full stroke (200).
  EXPECT_NEAR(*driver_->ReadPosition(Cylinder::kRight), (123.4 - 30.0) / 170.0 * kStrokeMm, 0.05);

  ASSERT_TRUE(driver_->CommandValves(Cylinder::kUpper, ValveCommand::kVent).ok());
  ASSERT_TRUE(driver_->CommandValves(Cylinder::kLower, ValveCommand::kHold).ok());
  plant_.Step(1.0);
  EXPECT_LT(*driver_->ReadPressure(Cylinder::kUpper), 1.0);
  EXPECT_LT(*driver_->ReadPosition(Cylinder::kUpper), 0.05);
  EXPECT_NEAR(*driver_->ReadPressure(Cylinder::kLower), 350.5, 1.0);

  Result<ClawStatus> status = driver_->ReadStatus();
  ASSERT_TRUE(status.ok()) << status.status().ToString();
  EXPECT_TRUE(status->pump_ready);
  EXPECT_FALSE(status->any_sensor_invalid());
  EXPECT_GE(server_->requests_served(), 20);
}

TEST_F(ModbusClawDriverTest, RealTimePlantReachesTheSetPointOverModbus) {
  ASSERT_TRUE(plant_.StartRealTime(std::chrono::milliseconds(2), 20.0).ok());
  ASSERT_TRUE(driver_->SetPressureSetpoint(Cylinder::kLeft, 300.0).ok());
  ASSERT_TRUE(driver_->CommandValves(Cylinder::kLeft, ValveCommand::kInflate).ok());
  double p = 0.0;
  const auto start = Clock::now();
  while (MsSince(start) < 2000.0) {
    Result<double> r = driver_->ReadPressure(Cylinder::kLeft);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    p = *r;
    if (p > 299.0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  plant_.StopRealTime();
  EXPECT_NEAR(p, 300.0, 1.0);
}

TEST_F(ModbusClawDriverTest, SensorDropoutIsDataLossNamingTheRegister) {
  plant_.SetSensorDropout(Cylinder::kLower, true);
  Result<double> p = driver_->ReadPressure(Cylinder::kLower);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), StatusCode::kDataLoss);
  EXPECT_TRUE(Contains(p.status(), "input register 1 (lower pressure)")) << p.status().message();
  EXPECT_TRUE(Contains(p.status(), "65535")) << p.status().message();
  Result<ClawStatus> status = driver_->ReadStatus();
  ASSERT_TRUE(status.ok());
  EXPECT_TRUE(status->pressure_sensor_invalid[1]);
  EXPECT_EQ(status->raw, registers::kPumpReadyBit | registers::SensorInvalidBit(Cylinder::kLower));
  EXPECT_TRUE(driver_->ReadPressure(Cylinder::kUpper).ok());  // the connection is fine
}

TEST_F(ModbusClawDriverTest, OutOfRangeRegisterValuesAreErrorsNamingTheRegister) {
  server_->InjectInputRegister(registers::PressureRegister(Cylinder::kUpper), 20000);
  server_->InjectInputRegister(registers::PositionRegister(Cylinder::kLeft), 1800);
  server_->InjectInputRegister(registers::kStatusRegister, 0x0400);

  Result<double> p = driver_->ReadPressure(Cylinder::kUpper);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), StatusCode::kDataLoss);
  EXPECT_TRUE(Contains(p.status(), "input register 0 (upper pressure): raw 20000"))
      << p.status().message();

  Result<double> x = driver_->ReadPosition(Cylinder::kLeft);
  ASSERT_FALSE(x.ok());
  EXPECT_EQ(x.status().code(), StatusCode::kDataLoss);
  EXPECT_TRUE(Contains(x.status(), "input register 6 (left position): raw 1800"))
      << x.status().message();

  Result<ClawStatus> s = driver_->ReadStatus();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), StatusCode::kDataLoss);
  EXPECT_TRUE(Contains(s.status(), "input register 8 (status)")) << s.status().message();

  // Other registers still read; once the bogus values go, so do these.
  EXPECT_TRUE(driver_->ReadPressure(Cylinder::kLower).ok());
  server_->ClearInjectedInputRegisters();
  EXPECT_TRUE(driver_->ReadPressure(Cylinder::kUpper).ok());
  EXPECT_TRUE(driver_->ReadPosition(Cylinder::kLeft).ok());
  EXPECT_TRUE(driver_->ReadStatus().ok());
}

TEST_F(ModbusClawDriverTest, StoppedServerIsAnErrorPromptlyNeverAValue) {
  ASSERT_TRUE(driver_->ReadPressure(Cylinder::kUpper).ok());  // connected
  server_->Stop();
  for (int i = 0; i < 3; ++i) {
    const auto start = Clock::now();
    Result<double> p = driver_->ReadPressure(Cylinder::kUpper);
    const double ms = MsSince(start);
    ASSERT_FALSE(p.ok()) << "attempt " << i;
    EXPECT_TRUE(p.status().code() == StatusCode::kUnavailable ||
                p.status().code() == StatusCode::kDeadlineExceeded)
        << p.status().ToString();
    EXPECT_LT(ms, 600.0) << p.status().ToString();
  }
  const auto start = Clock::now();
  Status st = driver_->CommandValves(Cylinder::kUpper, ValveCommand::kVent);
  EXPECT_EQ(st.code(), StatusCode::kUnavailable) << st.ToString();
  EXPECT_LT(MsSince(start), 600.0);
}

// A peer that accepts the connection (kernel backlog) but never answers.
TEST(ModbusClawDriverSilentPeerTest, NoReplyIsDeadlineExceededAfterTheResponseTimeout) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  ASSERT_EQ(listen(fd, 4), 0);
  socklen_t len = sizeof addr;
  ASSERT_EQ(getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len), 0);

  ModbusClawDriverOptions options;
  options.port = ntohs(addr.sin_port);
  options.response_timeout = std::chrono::milliseconds(200);
  auto driver = ModbusClawDriver::Create(options);
  ASSERT_TRUE(driver.ok());
  const auto start = Clock::now();
  Result<double> p = (*driver)->ReadPressure(Cylinder::kRight);
  const double ms = MsSince(start);
  close(fd);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), StatusCode::kDeadlineExceeded) << p.status().ToString();
  EXPECT_TRUE(Contains(p.status(), "input register 3 (right pressure)")) << p.status().message();
  EXPECT_GE(ms, 150.0);
  EXPECT_LT(ms, 700.0);
}

TEST(ModbusClawDriverOptionsTest, BadOptionsAndNoServer) {
  ModbusClawDriverOptions options;
  options.port = 0;
  EXPECT_EQ(ModbusClawDriver::Create(options).status().code(), StatusCode::kInvalidArgument);
  options.port = 1502;
  options.unit_id = 0;
  EXPECT_EQ(ModbusClawDriver::Create(options).status().code(), StatusCode::kInvalidArgument);
  options.unit_id = 1;
  options.response_timeout = std::chrono::milliseconds(0);
  EXPECT_EQ(ModbusClawDriver::Create(options).status().code(), StatusCode::kInvalidArgument);

  ModbusClawDriverOptions rtu;
  rtu.transport = ModbusClawDriverOptions::Transport::kRtu;
  rtu.parity = 'X';
  EXPECT_EQ(ModbusClawDriver::Create(rtu).status().code(), StatusCode::kInvalidArgument);
  rtu.parity = 'E';
  EXPECT_TRUE(ModbusClawDriver::Create(rtu).ok());  // does not open the port

  // Nothing listens on a port we just released: refused, UNAVAILABLE.
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  socklen_t len = sizeof addr;
  ASSERT_EQ(getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len), 0);
  close(fd);
  ModbusClawDriverOptions none;
  none.port = ntohs(addr.sin_port);
  auto driver = ModbusClawDriver::Create(none);
  ASSERT_TRUE(driver.ok());
  Result<double> p = (*driver)->ReadPressure(Cylinder::kUpper);
  EXPECT_EQ(p.status().code(), StatusCode::kUnavailable) << p.status().ToString();
  EXPECT_EQ((*driver)->SetPressureSetpoint(Cylinder::kUpper, 800.0).code(),
            StatusCode::kInvalidArgument);  // checked before any I/O
}

}  // namespace
}  // namespace clawplan::claw
