// ModbusClawDriver's reply handling without a device (claw/modbus_reply.h);
// the same functions tests/fuzz/modbus_reply_fuzzer.cc fuzzes.
#include "robot/driver/modbus_reply.h"

#include <gtest/gtest.h>

#include "robot/driver/register_map.h"

namespace clawplan::claw {
namespace {

TEST(ModbusReply, CountMustBeOne) {
  EXPECT_TRUE(modbus_reply::CheckRegisterCount(1, "input register 0", "h:1").ok());
  for (int n : {0, 2, 125, -2}) {
    const Status s = modbus_reply::CheckRegisterCount(n, "input register 0", "h:1");
    EXPECT_EQ(s.code(), StatusCode::kDataLoss);
    EXPECT_EQ(s.message(), "input register 0 at h:1: reply holds " + std::to_string(n) +
                               " registers, asked for 1");
  }
}

TEST(ModbusReply, RangeChecksNameRegisterRawAndPeer) {
  Result<double> kpa = modbus_reply::PressureFromReply(Cylinder::kUpper, 1234, "h:1");
  ASSERT_TRUE(kpa.ok());
  EXPECT_DOUBLE_EQ(*kpa, 123.4);
  kpa = modbus_reply::PressureFromReply(Cylinder::kUpper, 20000, "h:1");
  EXPECT_EQ(kpa.status().code(), StatusCode::kDataLoss);
  EXPECT_EQ(kpa.status().message(),
            "input register 0 (upper pressure): raw 20000 outside 0..10000 (from h:1)");
  kpa = modbus_reply::PressureFromReply(Cylinder::kLower, 0xFFFF, "h:1");
  EXPECT_EQ(kpa.status().code(), StatusCode::kDataLoss);

  Result<double> mm = modbus_reply::PositionFromReply(Cylinder::kRight, 1751, "h:1");
  EXPECT_EQ(mm.status().code(), StatusCode::kDataLoss);
  mm = modbus_reply::PositionFromReply(Cylinder::kRight, 1750, "h:1");
  ASSERT_TRUE(mm.ok());
  EXPECT_DOUBLE_EQ(*mm, 17.5);

  Result<ClawStatus> st = modbus_reply::StatusFromReply(0x0101, "h:1");
  ASSERT_TRUE(st.ok());
  EXPECT_TRUE(st->pump_ready);
  EXPECT_TRUE(st->pressure_sensor_invalid[0]);
  st = modbus_reply::StatusFromReply(0x0200, "h:1");
  EXPECT_EQ(st.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(st.status().message().find("(from h:1)"), std::string::npos);
}

}  // namespace
}  // namespace clawplan::claw
