// The adapter's pieces without processes: command parsing, controller
// events as JSON, plan events, LinkWatchingDriver over the simulated
// driver and a failing one, scan sources.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "robot/adapter/link_watching_driver.h"
#include "robot/adapter/motion_protocol.h"
#include "robot/adapter/scan_source.h"
#include "robot/sim/simulated_claw_driver.h"
#include "robot/sim/simulated_plant.h"
#include "support/temp_dir.h"

namespace clawplan::adapter {
namespace {

TEST(MotionProtocolTest, ParsesTheFourCommands) {
  auto g = ParseCommand(R"({"command":"grasp"})");
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(g->kind, CommandKind::kGrasp);
  auto r = ParseCommand(R"({"command":"release","other_claws_holding":true})");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->kind, CommandKind::kRelease);
  EXPECT_TRUE(r->other_claws_holding);
  auto r2 = ParseCommand(R"({"command":"release"})");
  ASSERT_TRUE(r2.ok());
  EXPECT_FALSE(r2->other_claws_holding);
  EXPECT_EQ(ParseCommand(R"({"command":"estop"})")->kind, CommandKind::kEmergencyStop);
  EXPECT_EQ(ParseCommand(R"({"command":"reset"})")->kind, CommandKind::kReset);
}

TEST(MotionProtocolTest, RefusesBadLines) {
  EXPECT_FALSE(ParseCommand("grasp").ok());
  EXPECT_FALSE(ParseCommand("[1]").ok());
  EXPECT_FALSE(ParseCommand(R"({"cmd":"grasp"})").ok());
  EXPECT_FALSE(ParseCommand(R"({"command":"fly"})").ok());
  EXPECT_FALSE(ParseCommand(R"({"command":"release","other_claws_holding":"yes"})").ok());
  auto typo = ParseCommand(R"({"command":"release","other_claw_holding":true})");
  ASSERT_FALSE(typo.ok());
  EXPECT_NE(typo.status().message().find("other_claw_holding"), std::string::npos);
  EXPECT_FALSE(ParseCommand(R"({"command":"grasp","other_claws_holding":true})").ok());
}

TEST(MotionProtocolTest, StateAndFaultEvents) {
  claw_control::ControlEvent e;
  e.kind = claw_control::ControlEventKind::kStateChange;
  e.from = claw_control::ClawState::kPressurising;
  e.to = claw_control::ClawState::kHolding;
  e.message = "x";
  nlohmann::json j = ControlEventJson(e);
  EXPECT_EQ(j["event"], "state");
  EXPECT_EQ(j["state"], "holding");
  EXPECT_EQ(j["from"], "pressurising");
  e.kind = claw_control::ControlEventKind::kFault;
  e.fault = claw_control::FaultKind::kLinkLost;
  e.to = claw_control::ClawState::kHoldingDegraded;
  e.cylinder = 2;
  j = ControlEventJson(e);
  EXPECT_EQ(j["event"], "fault");
  EXPECT_EQ(j["fault"], "link_lost");
  EXPECT_EQ(j["cylinder"], 2);
}

TEST(MotionProtocolTest, PlanEventCarriesTheBestPoseOrTheError) {
  grasp::v1::PatchResult r;
  r.set_sequence_id(7);
  auto* p1 = r.mutable_response()->add_poses();
  p1->set_x_m(0.5);
  p1->set_feasible(true);
  r.mutable_response()->add_poses()->set_x_m(0.9);
  nlohmann::json j = PlanEventJson(r, "a.xyz");
  EXPECT_EQ(j["event"], "plan");
  EXPECT_EQ(j["sequence_id"], 7);
  ASSERT_EQ(j["poses"].size(), 1u);
  EXPECT_EQ(j["poses"][0]["x_m"], 0.5);
  EXPECT_EQ(j["poses"][0]["feasible"], true);

  grasp::v1::PatchResult bad;
  bad.set_sequence_id(8);
  bad.set_status_code(3);
  bad.set_status_message("cloud.xyz: length 10 is not a multiple of 3");
  j = PlanEventJson(bad, "b.xyz");
  EXPECT_EQ(j["error"]["code"], 3);
  EXPECT_TRUE(j["poses"].empty());
}

// A driver whose every call fails UNAVAILABLE while `down`.
class FlakyDriver final : public claw::ClawDriver {
 public:
  bool down = false;
  Status CommandValves(claw::Cylinder, claw::ValveCommand) override { return Answer(); }
  Status SetPressureSetpoint(claw::Cylinder, double) override { return Answer(); }
  Result<double> ReadPressure(claw::Cylinder) override {
    if (down) return Answer();
    return 1.0;
  }
  Result<double> ReadPosition(claw::Cylinder) override {
    if (down) return Answer();
    return 2.0;
  }
  Result<claw::ClawStatus> ReadStatus() override {
    if (down) return Answer();
    return claw::ClawStatus{};
  }

 private:
  Status Answer() const {
    return down ? Status(StatusCode::kUnavailable, "connection refused") : Status::Ok();
  }
};

TEST(LinkWatchingDriverTest, PassesCallsThroughToTheDriver) {
  claw::SimulatedPlant plant;
  claw::SimulatedClawDriver driver(&plant);
  LinkWatchingDriver link(&driver);
  for (claw::Cylinder c : claw::kAllCylinders) ASSERT_TRUE(link.SetPressureSetpoint(c, 400).ok());
  for (claw::Cylinder c : claw::kAllCylinders) EXPECT_EQ(plant.Setpoint(c), 400.0);
  ASSERT_TRUE(link.CommandValves(claw::Cylinder::kLower, claw::ValveCommand::kInflate).ok());
  plant.Step(1.0);
  EXPECT_GT(plant.Read(claw::Cylinder::kLower).pressure_kpa, 390.0);
  EXPECT_EQ(plant.Read(claw::Cylinder::kUpper).pressure_kpa, 0.0);
  ASSERT_TRUE(link.CommandValves(claw::Cylinder::kLower, claw::ValveCommand::kHold).ok());
  plant.Step(0.5);
  EXPECT_GT(plant.Read(claw::Cylinder::kLower).pressure_kpa, 390.0);  // held
  ASSERT_TRUE(link.CommandValves(claw::Cylinder::kLower, claw::ValveCommand::kVent).ok());
  plant.Step(1.0);
  EXPECT_LT(plant.Read(claw::Cylinder::kLower).pressure_kpa, 5.0);
  Result<double> p = link.ReadPressure(claw::Cylinder::kLower);
  ASSERT_TRUE(p.ok());
  EXPECT_LT(*p, 5.0);
  // A cylinder outside 0..3 is the driver's INVALID_ARGUMENT, not a link loss.
  EXPECT_EQ(link.CommandValves(static_cast<claw::Cylinder>(4), claw::ValveCommand::kInflate).code(),
            StatusCode::kInvalidArgument);
  EXPECT_FALSE(link.ReadPressure(static_cast<claw::Cylinder>(-1)).ok());
  EXPECT_TRUE(link.link_up());
}

TEST(LinkWatchingDriverTest, SensorDropoutIsAnErrorNotAValue) {
  claw::SimulatedPlant plant;
  claw::SimulatedClawDriver driver(&plant);
  LinkWatchingDriver link(&driver);
  plant.SetSensorDropout(claw::Cylinder::kLeft, true);
  auto p = link.ReadPressure(claw::Cylinder::kLeft);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), StatusCode::kDataLoss);
  EXPECT_TRUE(link.link_up());  // the device answered
}

TEST(LinkWatchingDriverTest, TransitionsReachTheCallbackOnce) {
  FlakyDriver driver;
  LinkWatchingDriver link(&driver);
  std::vector<std::pair<bool, std::string>> seen;
  link.SetCallback([&](bool up, const std::string& error) { seen.emplace_back(up, error); });
  EXPECT_TRUE(link.ReadPressure(claw::Cylinder::kUpper).ok());
  EXPECT_TRUE(seen.empty());  // up at start: no transition
  driver.down = true;
  EXPECT_FALSE(link.ReadPressure(claw::Cylinder::kUpper).ok());
  EXPECT_FALSE(link.CommandValves(claw::Cylinder::kUpper, claw::ValveCommand::kHold).ok());
  EXPECT_FALSE(link.link_up());
  driver.down = false;
  EXPECT_TRUE(link.ReadStatus().ok());
  EXPECT_TRUE(link.link_up());
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_FALSE(seen[0].first);
  EXPECT_NE(seen[0].second.find("connection refused"), std::string::npos) << seen[0].second;
  EXPECT_TRUE(seen[1].first);
  EXPECT_EQ(seen[1].second, "");
}

TEST(ScanSourceTest, DirectoryInNameOrderPacedAtTheRate) {
  test_support::TempDir dir;
  dir.Write("b.xyz", "0 0 0\n");
  dir.Write("a.xyz", "0 0 0\n");
  dir.Write("notes.md", "x\n");
  auto s = ScanSource::Create(dir.path(), 20.0);
  ASSERT_TRUE(s.ok());
  std::unique_ptr<ScanSource> source = std::move(s).value();
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(source->Next(), dir.File("a.xyz"));
  EXPECT_EQ(source->Next(), dir.File("b.xyz"));
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(45));
  EXPECT_EQ(source->Next(), std::nullopt);
}

TEST(ScanSourceTest, FinePatchesPairWithTheirScanAndAreNoScansOfTheirOwn) {
  test_support::TempDir dir;
  dir.Write("wall1.xyz", "0 0 0\n");
  dir.Write("wall1.fine-upper.xyz", "0 0 0\n");
  dir.Write("wall1.fine-lower.ply", "0 0 0\n");
  dir.Write("wall1.fine-notes.md", "x\n");
  dir.Write("wall10.xyz", "0 0 0\n");  // another scan, not a fine patch of wall1
  EXPECT_EQ(ListScanFiles(dir.path()),
            (std::vector<std::string>{dir.File("wall1.xyz"), dir.File("wall10.xyz")}));
  EXPECT_EQ(FinePatchFilesOf(dir.File("wall1.xyz")),
            (std::vector<std::string>{dir.File("wall1.fine-lower.ply"),
                                      dir.File("wall1.fine-upper.xyz")}));
  EXPECT_TRUE(FinePatchFilesOf(dir.File("wall10.xyz")).empty());
}

TEST(ScanSourceTest, StdinPathsAndErrors) {
  auto s = ScanSource::Create("-", 1000.0);
  ASSERT_TRUE(s.ok());
  std::unique_ptr<ScanSource> source = std::move(s).value();
  EXPECT_TRUE(source->from_stdin());
  source->Push("x.pcd");
  source->EndOfInput();
  EXPECT_EQ(source->Next(), "x.pcd");
  EXPECT_EQ(source->Next(), std::nullopt);
  EXPECT_EQ(ScanSource::Create("/nonexistent/scan.xyz", 1).status().code(), StatusCode::kNotFound);
  EXPECT_FALSE(ScanSource::Create("-", 0).ok());
  test_support::TempDir empty;
  EXPECT_FALSE(ScanSource::Create(empty.path(), 1).ok());
}

}  // namespace
}  // namespace clawplan::adapter
