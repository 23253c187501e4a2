// PlantModbusServer seen by a plain libmodbus client: single-coil and
// multiple-register writes reach the plant before they are acknowledged,
// reads outside the register map get the ILLEGAL DATA ADDRESS exception.
#include "robot/sim/plant_modbus_server.h"

#include <cerrno>
#include <memory>

#include <gtest/gtest.h>
#include <modbus/modbus.h>

#include "robot/driver/register_map.h"

namespace clawplan::claw {
namespace {

class PlantModbusServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto server = PlantModbusServer::Start(&plant_);
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    server_ = std::move(server).value();
    ctx_ = modbus_new_tcp("127.0.0.1", server_->port());
    ASSERT_NE(ctx_, nullptr);
    modbus_set_slave(ctx_, 1);
    modbus_set_response_timeout(ctx_, 0, 500000);
    ASSERT_EQ(modbus_connect(ctx_), 0) << modbus_strerror(errno);
  }
  void TearDown() override {
    if (ctx_ != nullptr) {
      modbus_close(ctx_);
      modbus_free(ctx_);
    }
  }

  SimulatedPlant plant_;
  std::unique_ptr<PlantModbusServer> server_;
  modbus_t* ctx_ = nullptr;
};

TEST_F(PlantModbusServerTest, WritesReachThePlantBeforeTheyAreAcknowledged) {
  const std::uint16_t setpoints[] = {4000, 3000, 2500, 1234};
  ASSERT_EQ(modbus_write_registers(ctx_, 0, 4, setpoints), 4) << modbus_strerror(errno);
  EXPECT_DOUBLE_EQ(plant_.Setpoint(Cylinder::kUpper), 400.0);
  EXPECT_DOUBLE_EQ(plant_.Setpoint(Cylinder::kRight), 123.4);
  ASSERT_EQ(modbus_write_bit(ctx_, registers::InflateCoil(Cylinder::kLeft), 1), 1);
  plant_.Step(2.0);
  EXPECT_NEAR(plant_.Read(Cylinder::kLeft).pressure_kpa, 250.0, 1.0);
  EXPECT_LT(plant_.Read(Cylinder::kUpper).pressure_kpa, 1e-9);

  std::uint8_t coils[registers::kCoilCount] = {};
  ASSERT_EQ(modbus_read_bits(ctx_, 0, registers::kCoilCount, coils), registers::kCoilCount);
  EXPECT_EQ(coils[registers::InflateCoil(Cylinder::kLeft)], 1);
  EXPECT_EQ(coils[registers::VentCoil(Cylinder::kLeft)], 0);
  std::uint16_t in[registers::kInputRegisterCount] = {};
  ASSERT_EQ(modbus_read_input_registers(ctx_, 0, registers::kInputRegisterCount, in),
            registers::kInputRegisterCount);
  EXPECT_NEAR(in[registers::PressureRegister(Cylinder::kLeft)], 2500, 10);
  EXPECT_EQ(in[registers::PositionRegister(Cylinder::kLeft)], 1750);
  EXPECT_EQ(in[registers::kStatusRegister], registers::kPumpReadyBit);
}

TEST_F(PlantModbusServerTest, OutsideTheMapIsAnIllegalAddressAndChangesNothing) {
  std::uint16_t value = 0;
  EXPECT_EQ(modbus_read_input_registers(ctx_, registers::kInputRegisterCount, 1, &value), -1);
  EXPECT_EQ(errno, EMBXILADD);
  const std::uint16_t five[] = {1, 2, 3, 4, 5};
  EXPECT_EQ(modbus_write_registers(ctx_, 0, 5, five), -1);
  EXPECT_EQ(errno, EMBXILADD);
  EXPECT_DOUBLE_EQ(plant_.Setpoint(Cylinder::kUpper), 0.0);
  EXPECT_EQ(modbus_write_bit(ctx_, registers::kCoilCount, 1), -1);
  EXPECT_EQ(errno, EMBXILADD);
  // The connection survives exceptions.
  EXPECT_EQ(modbus_read_input_registers(ctx_, 0, 1, &value), 1);
}

TEST(PlantModbusServerStopTest, StopIsPromptAndIdempotent) {
  SimulatedPlant plant;
  auto server = PlantModbusServer::Start(&plant);
  ASSERT_TRUE(server.ok());
  const int port = (*server)->port();
  (*server)->Stop();
  (*server)->Stop();
  modbus_t* ctx = modbus_new_tcp("127.0.0.1", port);
  EXPECT_EQ(modbus_connect(ctx), -1);  // nothing listens any more
  modbus_free(ctx);
  // Two servers at once get different ports.
  auto a = PlantModbusServer::Start(&plant);
  auto b = PlantModbusServer::Start(&plant);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE((*a)->port(), (*b)->port());
}

}  // namespace
}  // namespace clawplan::claw
