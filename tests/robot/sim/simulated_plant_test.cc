// SimulatedPlant dynamics and fault injection, through SimulatedClawDriver
// where a driver-level behaviour is checked. Deterministic time (Step).
#include "robot/sim/simulated_plant.h"

#include <chrono>
#include <cmath>
#include <thread>

#include <gtest/gtest.h>

#include "robot/driver/register_map.h"
#include "robot/sim/simulated_claw_driver.h"

namespace clawplan::claw {
namespace {

TEST(SimulatedPlantTest, CylinderGeometryGivesTheDrivingForceAtNominalPressure) {
  SimulatedPlant plant;
  EXPECT_NEAR(plant.PistonAreaMm2(), 31.75, 1e-9);
  EXPECT_NEAR(plant.BoreMm(), 6.358, 1e-3);
  SimulatedClawDriver driver(&plant);
  ASSERT_TRUE(driver.SetPressureSetpoint(Cylinder::kUpper, 400.0).ok());
  ASSERT_TRUE(driver.CommandValves(Cylinder::kUpper, ValveCommand::kInflate).ok());
  plant.Step(2.0);
  EXPECT_NEAR(plant.DrivingForceN(Cylinder::kUpper), 12.7, 0.01);
  EXPECT_TRUE(SimulatedPlant::ValidateOptions(plant.options()).ok());
  PlantOptions bad;
  bad.fill_time_constant_s = 0.0;
  Status st = SimulatedPlant::ValidateOptions(bad);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("fill_time_constant_s"), std::string::npos);
}

TEST(SimulatedPlantTest, AllCylindersReachTheirSetPointsAndFullStroke) {
  SimulatedPlant plant;
  SimulatedClawDriver driver(&plant);
  const double setpoints[] = {400.0, 350.0, 300.0, 250.0};
  for (Cylinder c : kAllCylinders) {
    ASSERT_TRUE(driver.SetPressureSetpoint(c, setpoints[CylinderIndex(c)]).ok());
    ASSERT_TRUE(driver.CommandValves(c, ValveCommand::kInflate).ok());
  }
  // Flow-limited: four cylinders share the pump, so it is slower than one.
  plant.Step(0.1);
  for (Cylinder c : kAllCylinders) {
    EXPECT_LT(*driver.ReadPressure(c), setpoints[CylinderIndex(c)] - 50.0) << CylinderName(c);
  }
  plant.Step(2.0);
  for (Cylinder c : kAllCylinders) {
    Result<double> p = driver.ReadPressure(c);
    ASSERT_TRUE(p.ok()) << p.status().ToString();
    EXPECT_NEAR(*p, setpoints[CylinderIndex(c)], 1.0) << CylinderName(c);
    Result<double> x = driver.ReadPosition(c);
    ASSERT_TRUE(x.ok());
    EXPECT_NEAR(*x, kStrokeMm, 0.01) << CylinderName(c);
  }
  // Hold keeps the pressure without a leak; vent empties and retracts.
  ASSERT_TRUE(driver.CommandValves(Cylinder::kUpper, ValveCommand::kHold).ok());
  ASSERT_TRUE(driver.CommandValves(Cylinder::kLower, ValveCommand::kVent).ok());
  plant.Step(1.0);
  EXPECT_NEAR(*driver.ReadPressure(Cylinder::kUpper), 400.0, 1.0);
  EXPECT_LT(*driver.ReadPressure(Cylinder::kLower), 1.0);
  EXPECT_LT(*driver.ReadPosition(Cylinder::kLower), 0.05);
  Result<ClawStatus> status = driver.ReadStatus();
  ASSERT_TRUE(status.ok());
  EXPECT_TRUE(status->pump_ready);
  EXPECT_FALSE(status->any_sensor_invalid());
}

TEST(SimulatedPlantTest, FillingFollowsAFirstOrderApproachOnceFlowNoLongerLimits) {
  PlantOptions options;
  options.pump_flow_nl_per_min = 1e6;  // no flow limit: pure first order
  SimulatedPlant plant(options);
  plant.SetSetpoint(Cylinder::kLeft, 400.0);
  plant.SetValveCommand(Cylinder::kLeft, ValveCommand::kInflate);
  plant.Step(options.fill_time_constant_s);
  EXPECT_NEAR(plant.Read(Cylinder::kLeft).pressure_kpa, 400.0 * (1 - std::exp(-1.0)), 2.0);
}

TEST(SimulatedPlantTest, LeakLowersTheHeldPressure) {
  SimulatedPlant plant;
  SimulatedClawDriver driver(&plant);
  for (Cylinder c : {Cylinder::kUpper, Cylinder::kLower}) {
    ASSERT_TRUE(driver.SetPressureSetpoint(c, 400.0).ok());
    ASSERT_TRUE(driver.CommandValves(c, ValveCommand::kInflate).ok());
  }
  plant.Step(2.0);
  plant.SetLeakRate(Cylinder::kUpper, 20.0);  // kPa/s at 400 kPa
  for (Cylinder c : {Cylinder::kUpper, Cylinder::kLower}) {
    ASSERT_TRUE(driver.CommandValves(c, ValveCommand::kHold).ok());
  }
  plant.Step(5.0);
  const double leaking = *driver.ReadPressure(Cylinder::kUpper);
  // Exponential decay with rate 20/400 per second: 400 * exp(-0.25) = 311.5.
  EXPECT_NEAR(leaking, 400.0 * std::exp(-0.25), 1.0);
  EXPECT_NEAR(*driver.ReadPressure(Cylinder::kLower), 400.0, 0.2);
  // Inflating compensates the leak, a little below the set-point.
  ASSERT_TRUE(driver.CommandValves(Cylinder::kUpper, ValveCommand::kInflate).ok());
  plant.Step(2.0);
  EXPECT_NEAR(*driver.ReadPressure(Cylinder::kUpper), 400.0, 2.0);
}

TEST(SimulatedPlantTest, StuckValvesPreventReachingTheSetPoint) {
  SimulatedPlant plant;
  SimulatedClawDriver driver(&plant);
  plant.SetValveFault(Cylinder::kUpper, ValveFault::kInflateStuckClosed);
  plant.SetValveFault(Cylinder::kLower, ValveFault::kVentStuckOpen);
  for (Cylinder c : kAllCylinders) {
    ASSERT_TRUE(driver.SetPressureSetpoint(c, 400.0).ok());
    ASSERT_TRUE(driver.CommandValves(c, ValveCommand::kInflate).ok());
  }
  plant.Step(3.0);
  EXPECT_LT(*driver.ReadPressure(Cylinder::kUpper), 1.0);
  EXPECT_LT(*driver.ReadPosition(Cylinder::kUpper), 0.05);
  // Fill and vent fight: an equilibrium well below the set-point (the pump's
  // whole flow against the open vent: 0.04 s x 1689 kPa/s = 68 kPa).
  const double lower = *driver.ReadPressure(Cylinder::kLower);
  EXPECT_GT(lower, 20.0);
  EXPECT_LT(lower, 200.0);
  EXPECT_NEAR(*driver.ReadPressure(Cylinder::kLeft), 400.0, 1.0);

  // Vent stuck closed: venting does nothing. Inflate stuck open: holding refills.
  plant.SetValveFault(Cylinder::kLeft, ValveFault::kVentStuckClosed);
  plant.SetValveFault(Cylinder::kRight, ValveFault::kInflateStuckOpen);
  ASSERT_TRUE(driver.CommandValves(Cylinder::kLeft, ValveCommand::kVent).ok());
  ASSERT_TRUE(driver.SetPressureSetpoint(Cylinder::kRight, 500.0).ok());
  ASSERT_TRUE(driver.CommandValves(Cylinder::kRight, ValveCommand::kHold).ok());
  plant.Step(2.0);
  EXPECT_NEAR(*driver.ReadPressure(Cylinder::kLeft), 400.0, 1.0);
  EXPECT_NEAR(*driver.ReadPressure(Cylinder::kRight), 500.0, 1.0);
}

TEST(SimulatedPlantTest, SupplyPressureAndPumpBoundWhatCanBeReached) {
  SimulatedPlant plant;  // 600 kPa supply
  SimulatedClawDriver driver(&plant);
  ASSERT_TRUE(driver.SetPressureSetpoint(Cylinder::kUpper, 700.0).ok());
  ASSERT_TRUE(driver.CommandValves(Cylinder::kUpper, ValveCommand::kInflate).ok());
  plant.SetPumpRunning(false);
  plant.Step(1.0);
  EXPECT_LT(*driver.ReadPressure(Cylinder::kUpper), 1.0);
  EXPECT_FALSE(driver.ReadStatus()->pump_ready);
  plant.SetPumpRunning(true);
  plant.Step(2.0);
  EXPECT_NEAR(*driver.ReadPressure(Cylinder::kUpper), 600.0, 1.0);
}

TEST(SimulatedPlantTest, SensorDropoutIsFlaggedAndNeverReadAsAValue) {
  SimulatedPlant plant;
  SimulatedClawDriver driver(&plant);
  ASSERT_TRUE(driver.SetPressureSetpoint(Cylinder::kRight, 300.0).ok());
  ASSERT_TRUE(driver.CommandValves(Cylinder::kRight, ValveCommand::kInflate).ok());
  plant.Step(1.0);
  plant.SetSensorDropout(Cylinder::kRight, true);
  Result<double> p = driver.ReadPressure(Cylinder::kRight);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(p.status().message().find("input register 3 (right pressure)"), std::string::npos)
      << p.status().message();
  EXPECT_FALSE(plant.Read(Cylinder::kRight).pressure_valid);
  Result<ClawStatus> status = driver.ReadStatus();
  ASSERT_TRUE(status.ok());
  EXPECT_TRUE(status->pressure_sensor_invalid[3]);
  EXPECT_FALSE(status->pressure_sensor_invalid[0]);
  // The physics go on: the position still reads, the other sensors too.
  EXPECT_NEAR(*driver.ReadPosition(Cylinder::kRight), kStrokeMm, 0.01);
  EXPECT_TRUE(driver.ReadPressure(Cylinder::kUpper).ok());
  plant.SetSensorDropout(Cylinder::kRight, false);
  EXPECT_NEAR(*driver.ReadPressure(Cylinder::kRight), 300.0, 1.0);
}

TEST(SimulatedPlantTest, DriverRejectsBadArguments) {
  SimulatedPlant plant;
  SimulatedClawDriver driver(&plant);
  EXPECT_EQ(driver.SetPressureSetpoint(Cylinder::kUpper, -1.0).code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(driver.SetPressureSetpoint(Cylinder::kUpper, 700.1).code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(driver.SetPressureSetpoint(Cylinder::kUpper, std::nan("")).code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(driver.ReadPressure(static_cast<Cylinder>(4)).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(driver.CommandValves(Cylinder::kUpper, static_cast<ValveCommand>(7)).code(),
            StatusCode::kInvalidArgument);
}

TEST(SimulatedPlantTest, RealTimeModeAdvancesTime) {
  SimulatedPlant plant;
  plant.SetSetpoint(Cylinder::kUpper, 400.0);
  plant.SetValveCommand(Cylinder::kUpper, ValveCommand::kInflate);
  ASSERT_TRUE(plant.StartRealTime(std::chrono::milliseconds(2), 10.0).ok());
  EXPECT_FALSE(plant.StartRealTime().ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  plant.StopRealTime();
  EXPECT_GT(plant.TimeS(), 1.0);  // 10x real time
  EXPECT_NEAR(plant.Read(Cylinder::kUpper).pressure_kpa, 400.0, 1.0);
  const double t = plant.TimeS();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(plant.TimeS(), t);
}

TEST(RegisterMapTest, DecodersRejectOutOfRangeValues) {
  EXPECT_DOUBLE_EQ(*registers::DecodePressure(Cylinder::kLeft, 4000), 400.0);
  EXPECT_DOUBLE_EQ(*registers::DecodePosition(Cylinder::kLeft, 1750), 17.5);
  Result<double> p = registers::DecodePressure(Cylinder::kLeft, 10001);
  EXPECT_EQ(p.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(p.status().message().find("input register 2 (left pressure): raw 10001"),
            std::string::npos)
      << p.status().message();
  Result<double> x = registers::DecodePosition(Cylinder::kLower, 1751);
  EXPECT_NE(x.status().message().find("input register 5 (lower position): raw 1751"),
            std::string::npos)
      << x.status().message();
  Result<ClawStatus> s = registers::DecodeStatus(0x8000);
  EXPECT_EQ(s.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(s.status().message().find("input register 8 (status)"), std::string::npos);
  EXPECT_EQ(*registers::EncodeSetpoint(Cylinder::kUpper, 123.44), 1234);
  EXPECT_EQ(registers::EncodePressure(2000.0, true), registers::kPressureMaxRaw);
  EXPECT_EQ(registers::EncodePressure(100.0, false), registers::kPressureInvalidRaw);
}

}  // namespace
}  // namespace clawplan::claw
