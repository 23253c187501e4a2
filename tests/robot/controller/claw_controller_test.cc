// ClawController against FakeClawDriver (a fake claw::ClawDriver): the normal cycle, leaks within and
// beyond the pump's capacity, stuck valves, dropouts and link loss, the
// release interlock, emergency stop, and the event log.
#include "robot/controller/claw_controller.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fake_claw_driver.h"

namespace clawplan::claw_control {
namespace {

using std::chrono::milliseconds;
using Cmd = FakeClawDriver::Command;
using claw::kCylinderCount;
using claw::ValveCommand;

constexpr milliseconds kTick{10};

class ClawControllerTest : public ::testing::Test {
 protected:
  void SetUp() override { Make(); }

  void Make() {
    auto r = ClawController::Create(&claw_, options_);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    ctl_ = std::move(r).value();
  }

  void Step() {
    now_ += kTick;
    claw_.Step(kTick);
    ctl_->Tick(now_);
  }

  void Run(milliseconds d) {
    for (milliseconds t{0}; t < d; t += kTick) Step();
  }

  // Ticks until `s` or `max`; true when reached.
  bool RunUntil(ClawState s, milliseconds max) {
    for (milliseconds t{0}; t < max; t += kTick) {
      if (ctl_->state() == s) return true;
      Step();
    }
    return ctl_->state() == s;
  }

  void GoHolding() {
    ASSERT_TRUE(ctl_->Grasp(now_).ok());
    ASSERT_TRUE(RunUntil(ClawState::kHolding, milliseconds(2000)))
        << ClawStateName(ctl_->state()) << " " << ctl_->fault().message;
  }

  std::vector<ClawState> StatePath() const {
    std::vector<ClawState> path{ClawState::kIdle};
    for (const ControlEvent& e : ctl_->log().events()) {
      if (e.kind == ControlEventKind::kStateChange) path.push_back(e.to);
    }
    return path;
  }

  int CountEvents(ControlEventKind kind, int cylinder = -2) const {
    int n = 0;
    for (const ControlEvent& e : ctl_->log().events()) {
      if (e.kind == kind && (cylinder == -2 || e.cylinder == cylinder)) ++n;
    }
    return n;
  }

  FakeClawDriver claw_;
  ClawControllerOptions options_;
  std::unique_ptr<ClawController> ctl_;
  ClawController::TimePoint now_{};
};

TEST_F(ClawControllerTest, FullCycle) {
  EXPECT_EQ(ctl_->state(), ClawState::kIdle);
  ASSERT_TRUE(ctl_->Grasp(now_).ok());
  EXPECT_EQ(ctl_->state(), ClawState::kPressurising);
  for (int i = 0; i < kCylinderCount; ++i) {
    EXPECT_TRUE(claw_.inflate_open(i));
    EXPECT_FALSE(claw_.vent_open(i));
  }
  ASSERT_TRUE(RunUntil(ClawState::kHolding, milliseconds(2000)));
  for (int i = 0; i < kCylinderCount; ++i) {
    EXPECT_GE(claw_.pressure(i), options_.setpoint_kpa - options_.tolerance_kpa);
    EXPECT_FALSE(claw_.inflate_open(i)) << i;
    ASSERT_TRUE(ctl_->pressure_kpa(i).has_value());
  }
  Run(milliseconds(500));
  EXPECT_EQ(ctl_->state(), ClawState::kHolding);
  EXPECT_EQ(claw_.vent_open_commands(), 0);

  ASSERT_TRUE(ctl_->Release(now_, /*other_claws_holding=*/true).ok());
  EXPECT_EQ(ctl_->state(), ClawState::kReleasing);
  for (int i = 0; i < kCylinderCount; ++i) EXPECT_TRUE(claw_.vent_open(i));
  ASSERT_TRUE(RunUntil(ClawState::kIdle, milliseconds(2000)));
  for (int i = 0; i < kCylinderCount; ++i) {
    EXPECT_LE(claw_.pressure(i), options_.released_kpa);
    EXPECT_FALSE(claw_.vent_open(i));
    EXPECT_FALSE(claw_.inflate_open(i));
  }
  EXPECT_EQ(StatePath(),
            (std::vector<ClawState>{ClawState::kIdle, ClawState::kPressurising, ClawState::kHolding,
                                    ClawState::kReleasing, ClawState::kIdle}));
  EXPECT_EQ(CountEvents(ControlEventKind::kCommand), 2);  // Grasp, Release
  EXPECT_EQ(ctl_->fault().kind, FaultKind::kNone);
}

TEST_F(ClawControllerTest, EventLogTimestampsAndCallback) {
  std::vector<ControlEvent> seen;
  ctl_->log().SetCallback([&](const ControlEvent& e) { seen.push_back(e); });
  now_ += milliseconds(1234);
  ASSERT_TRUE(ctl_->Grasp(now_).ok());
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front().kind, ControlEventKind::kCommand);
  EXPECT_EQ(seen.front().message, "Grasp");
  EXPECT_EQ(seen.front().time, now_);
  ASSERT_TRUE(RunUntil(ClawState::kHolding, milliseconds(2000)));
  EXPECT_EQ(seen.size(), ctl_->log().events().size());
  for (size_t i = 1; i < seen.size(); ++i) {
    EXPECT_LE(seen[i - 1].time, seen[i].time);
  }
  const ControlEvent& last = seen.back();
  EXPECT_EQ(last.kind, ControlEventKind::kStateChange);
  EXPECT_EQ(last.from, ClawState::kPressurising);
  EXPECT_EQ(last.to, ClawState::kHolding);
  EXPECT_EQ(last.time, now_);
}

TEST_F(ClawControllerTest, LeakWithinPumpCapacityIsCompensated) {
  GoHolding();
  claw_.ClearCommands();
  claw_.SetLeak(1, 150.0);  // pump 800 kPa/s
  double min_p = 1e9;
  for (int k = 0; k < 500; ++k) {  // 5 s
    Step();
    min_p = std::min(min_p, claw_.pressure(1));
  }
  EXPECT_EQ(ctl_->state(), ClawState::kHolding);
  EXPECT_EQ(ctl_->fault().kind, FaultKind::kNone);
  EXPECT_GE(min_p, options_.setpoint_kpa - options_.hysteresis_kpa - 5.0);
  int reinflates = 0;
  for (const Cmd& c : claw_.commands()) {
    if (c.kind == Cmd::kValves && c.valves == ValveCommand::kInflate) {
      EXPECT_EQ(c.cylinder, 1);
      ++reinflates;
    }
  }
  EXPECT_GE(reinflates, 5);
  EXPECT_EQ(claw_.vent_open_commands(), 0);
}

TEST_F(ClawControllerTest, LeakBeyondCapacityFaultsWithoutVenting) {
  GoHolding();
  claw_.ClearCommands();
  claw_.SetLeak(3, 2000.0);
  Run(milliseconds(2000));
  EXPECT_EQ(ctl_->state(), ClawState::kHoldingDegraded);
  EXPECT_EQ(ctl_->fault().kind, FaultKind::kPressureLow);
  EXPECT_EQ(ctl_->fault().cylinder, 3);
  EXPECT_NE(ctl_->fault().message.find("cylinder 3"), std::string::npos) << ctl_->fault().message;
  EXPECT_EQ(claw_.vent_open_commands(), 0);
  for (int i = 0; i < kCylinderCount; ++i) EXPECT_FALSE(claw_.vent_open(i));
  EXPECT_TRUE(claw_.inflate_open(3));  // still trying to keep the force
  EXPECT_EQ(CountEvents(ControlEventKind::kFault, 3), 1);

  // Latched: the leak stopping does not clear it; ResetFault does.
  claw_.SetLeak(3, 0.0);
  Run(milliseconds(1000));
  EXPECT_EQ(ctl_->state(), ClawState::kHoldingDegraded);
  ASSERT_TRUE(ctl_->ResetFault(now_).ok());
  EXPECT_EQ(ctl_->state(), ClawState::kHolding);
  Run(milliseconds(1000));
  EXPECT_EQ(ctl_->state(), ClawState::kHolding);
  EXPECT_EQ(claw_.vent_open_commands(), 0);
}

TEST_F(ClawControllerTest, ResetWhileStillLeakingRaisesAgain) {
  GoHolding();
  claw_.SetLeak(0, 2000.0);
  Run(milliseconds(1500));
  ASSERT_EQ(ctl_->state(), ClawState::kHoldingDegraded);
  ASSERT_TRUE(ctl_->ResetFault(now_).ok());
  EXPECT_EQ(ctl_->state(), ClawState::kHolding);
  Run(milliseconds(1000));
  EXPECT_EQ(ctl_->state(), ClawState::kHoldingDegraded);
  EXPECT_EQ(ctl_->fault().cylinder, 0);
  EXPECT_EQ(claw_.vent_open_commands(), 0);
}

TEST_F(ClawControllerTest, StuckInflateValveIsAFaultNamingTheCylinder) {
  claw_.SetInflateStuckClosed(2, true);
  ASSERT_TRUE(ctl_->Grasp(now_).ok());
  ASSERT_TRUE(RunUntil(ClawState::kFault, milliseconds(2000)));
  EXPECT_EQ(ctl_->fault().kind, FaultKind::kValveStuck);
  EXPECT_EQ(ctl_->fault().cylinder, 2);
  EXPECT_NE(ctl_->fault().message.find("cylinder 2"), std::string::npos);
  // Before the pressurise timeout; air kept in, nothing vented.
  EXPECT_LT(now_ - ClawController::TimePoint{}, options_.pressurise_timeout);
  EXPECT_EQ(claw_.vent_open_commands(), 0);
  for (int i = 0; i < kCylinderCount; ++i) EXPECT_FALSE(claw_.inflate_open(i));
  EXPECT_GT(claw_.pressure(0), 300.0);
  ASSERT_TRUE(ctl_->ResetFault(now_).ok());
  EXPECT_EQ(ctl_->state(), ClawState::kIdle);
}

TEST_F(ClawControllerTest, SlowCylinderTimesOutNamingIt) {
  claw_.SetLeak(1, 700.0);  // net +100 kPa/s: rises, but too slowly
  ASSERT_TRUE(ctl_->Grasp(now_).ok());
  ASSERT_TRUE(RunUntil(ClawState::kFault, milliseconds(5000)));
  EXPECT_EQ(ctl_->fault().kind, FaultKind::kPressuriseTimeout);
  EXPECT_EQ(ctl_->fault().cylinder, 1);
  EXPECT_GE(now_ - ClawController::TimePoint{}, options_.pressurise_timeout);
  EXPECT_EQ(claw_.vent_open_commands(), 0);
}

TEST_F(ClawControllerTest, StuckVentValveFailsTheRelease) {
  GoHolding();
  claw_.SetVentStuckClosed(0, true);
  ASSERT_TRUE(ctl_->Release(now_, true).ok());
  ASSERT_TRUE(RunUntil(ClawState::kFault, milliseconds(5000)));
  EXPECT_EQ(ctl_->fault().kind, FaultKind::kReleaseTimeout);
  EXPECT_EQ(ctl_->fault().cylinder, 0);
  EXPECT_NE(ctl_->fault().message.find("cylinder 0"), std::string::npos);
}

TEST_F(ClawControllerTest, SingleDropoutIsReportedNotActedOn) {
  GoHolding();
  claw_.ClearCommands();
  claw_.DropReads(1, 1);
  Run(milliseconds(200));
  EXPECT_EQ(ctl_->state(), ClawState::kHolding);
  EXPECT_EQ(CountEvents(ControlEventKind::kReadFailed, 1), 1);
  EXPECT_EQ(CountEvents(ControlEventKind::kReadRecovered, 1), 1);
  EXPECT_TRUE(claw_.commands().empty());
}

TEST_F(ClawControllerTest, DropoutDuringDroopDoesNotUseAStaleValue) {
  GoHolding();
  claw_.ClearCommands();
  // Drooping cylinder whose reads drop out: no command for it while its
  // reads fail, even though it is below the re-inflate threshold.
  claw_.SetPressure(2, 340.0);
  claw_.DropReads(2, 2);
  Step();
  Step();
  EXPECT_TRUE(claw_.commands().empty());
  EXPECT_FALSE(ctl_->pressure_kpa(2).has_value());
  Step();  // valid again: re-inflate
  ASSERT_EQ(claw_.commands().size(), 1u);
  EXPECT_EQ(claw_.commands()[0].kind, Cmd::kValves);
  EXPECT_EQ(claw_.commands()[0].cylinder, 2);
  EXPECT_EQ(claw_.commands()[0].valves, ValveCommand::kInflate);
}

TEST_F(ClawControllerTest, LinkLossWhileHoldingKeepsHoldingAndRecovers) {
  GoHolding();
  claw_.ClearCommands();
  claw_.SetLinkDown(true);
  Run(milliseconds(1000));
  EXPECT_EQ(ctl_->state(), ClawState::kHoldingDegraded);
  EXPECT_EQ(ctl_->fault().kind, FaultKind::kLinkLost);
  EXPECT_TRUE(claw_.commands().empty()) << "no valve command while link is down";
  EXPECT_EQ(claw_.vent_open_commands(), 0);
  for (int i = 0; i < kCylinderCount; ++i) {
    EXPECT_FALSE(ctl_->pressure_kpa(i).has_value());
    EXPECT_GE(claw_.pressure(i), options_.setpoint_kpa - options_.tolerance_kpa);
    EXPECT_EQ(CountEvents(ControlEventKind::kReadFailed, i), 1);
  }
  // Commands other than Release / EmergencyStop do not vent either.
  EXPECT_FALSE(ctl_->Grasp(now_).ok());

  claw_.SetLinkDown(false);
  Step();
  EXPECT_EQ(ctl_->state(), ClawState::kHolding);
  EXPECT_EQ(ctl_->fault().kind, FaultKind::kNone);
  EXPECT_EQ(CountEvents(ControlEventKind::kFaultCleared), 1);
  for (int i = 0; i < kCylinderCount; ++i) {
    EXPECT_EQ(CountEvents(ControlEventKind::kReadRecovered, i), 1);
  }
  Run(milliseconds(500));
  EXPECT_EQ(ctl_->state(), ClawState::kHolding);
  EXPECT_EQ(claw_.vent_open_commands(), 0);
}

TEST_F(ClawControllerTest, LinkLossWithLeakReinflatesWhenLinkReturns) {
  GoHolding();
  claw_.SetLeak(2, 100.0);
  claw_.SetLinkDown(true);
  Run(milliseconds(600));  // drops ~60 kPa unseen
  EXPECT_EQ(ctl_->state(), ClawState::kHoldingDegraded);
  EXPECT_LT(claw_.pressure(2), options_.setpoint_kpa - options_.hysteresis_kpa);
  claw_.ClearCommands();
  claw_.SetLinkDown(false);
  Step();
  EXPECT_EQ(ctl_->state(), ClawState::kHolding);
  ASSERT_FALSE(claw_.commands().empty());
  EXPECT_EQ(claw_.commands()[0].kind, Cmd::kValves);
  EXPECT_EQ(claw_.commands()[0].cylinder, 2);
  EXPECT_EQ(claw_.commands()[0].valves, ValveCommand::kInflate);
  Run(milliseconds(200));
  EXPECT_GE(claw_.pressure(2), options_.setpoint_kpa - options_.hysteresis_kpa - 5.0);
  EXPECT_EQ(claw_.vent_open_commands(), 0);
}

TEST_F(ClawControllerTest, ReleaseRefusedWhileAnotherClawIsNotHolding) {
  GoHolding();
  claw_.ClearCommands();
  Status st = ctl_->Release(now_, /*other_claws_holding=*/false);
  EXPECT_EQ(st.code(), StatusCode::kPermissionDenied);
  EXPECT_EQ(ctl_->state(), ClawState::kHolding);
  EXPECT_TRUE(claw_.commands().empty());
  EXPECT_EQ(CountEvents(ControlEventKind::kCommandRefused), 1);
  Run(milliseconds(300));
  EXPECT_EQ(ctl_->state(), ClawState::kHolding);
  EXPECT_TRUE(ctl_->Release(now_, true).ok());
  EXPECT_EQ(ctl_->state(), ClawState::kReleasing);
}

TEST_F(ClawControllerTest, ReleaseRefusedInDegradedWhileOtherClawNotHolding) {
  GoHolding();
  claw_.SetLinkDown(true);
  Run(milliseconds(100));
  ASSERT_EQ(ctl_->state(), ClawState::kHoldingDegraded);
  EXPECT_EQ(ctl_->Release(now_, false).code(), StatusCode::kPermissionDenied);
  EXPECT_EQ(ctl_->state(), ClawState::kHoldingDegraded);
}

TEST_F(ClawControllerTest, EmergencyStopVentsAll) {
  GoHolding();
  ASSERT_TRUE(ctl_->EmergencyStop(now_).ok());
  EXPECT_EQ(ctl_->state(), ClawState::kEmergencyStop);
  for (int i = 0; i < kCylinderCount; ++i) {
    EXPECT_TRUE(claw_.vent_open(i));
    EXPECT_FALSE(claw_.inflate_open(i));
  }
  Run(milliseconds(1000));
  EXPECT_EQ(ctl_->state(), ClawState::kEmergencyStop);
  for (int i = 0; i < kCylinderCount; ++i) EXPECT_EQ(claw_.pressure(i), 0.0);
  EXPECT_FALSE(ctl_->Grasp(now_).ok());
  ASSERT_TRUE(ctl_->ResetFault(now_).ok());
  EXPECT_EQ(ctl_->state(), ClawState::kIdle);
  for (int i = 0; i < kCylinderCount; ++i) EXPECT_FALSE(claw_.vent_open(i));
}

TEST_F(ClawControllerTest, EmergencyStopDuringLinkLossVentsWhenLinkReturns) {
  GoHolding();
  claw_.SetLinkDown(true);
  Run(milliseconds(100));
  EXPECT_FALSE(ctl_->EmergencyStop(now_).ok());
  EXPECT_EQ(ctl_->state(), ClawState::kEmergencyStop);
  Run(milliseconds(100));
  claw_.SetLinkDown(false);
  Step();
  for (int i = 0; i < kCylinderCount; ++i) {
    EXPECT_TRUE(claw_.vent_open(i)) << i;
    EXPECT_FALSE(claw_.inflate_open(i)) << i;
  }
}

TEST_F(ClawControllerTest, EmergencyStopDuringPressurising) {
  ASSERT_TRUE(ctl_->Grasp(now_).ok());
  Run(milliseconds(100));
  ASSERT_TRUE(ctl_->EmergencyStop(now_).ok());
  for (int i = 0; i < kCylinderCount; ++i) {
    EXPECT_TRUE(claw_.vent_open(i));
    EXPECT_FALSE(claw_.inflate_open(i));
  }
}

TEST_F(ClawControllerTest, CommandsRefusedInTheWrongState) {
  EXPECT_EQ(ctl_->Release(now_, true).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(ctl_->ResetFault(now_).code(), StatusCode::kInvalidArgument);
  GoHolding();
  EXPECT_EQ(ctl_->Grasp(now_).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(ctl_->state(), ClawState::kHolding);
  EXPECT_EQ(CountEvents(ControlEventKind::kCommandRefused), 3);
}

TEST_F(ClawControllerTest, NeverVentsOnItsOwnUnderAnyInjectedFault) {
  GoHolding();
  claw_.ClearCommands();
  claw_.SetLeak(0, 3000.0);
  claw_.DropReads(1, 50);
  claw_.SetVentStuckClosed(2, true);
  Run(milliseconds(2000));
  claw_.SetLinkDown(true);
  Run(milliseconds(2000));
  claw_.SetLinkDown(false);
  Run(milliseconds(2000));
  EXPECT_EQ(ctl_->state(), ClawState::kHoldingDegraded);
  EXPECT_EQ(claw_.vent_open_commands(), 0);
}

TEST_F(ClawControllerTest, ReleaseDuringPressurisingAborts) {
  ASSERT_TRUE(ctl_->Grasp(now_).ok());
  Run(milliseconds(200));
  ASSERT_TRUE(ctl_->Release(now_, true).ok());
  for (int i = 0; i < kCylinderCount; ++i) {
    EXPECT_FALSE(claw_.inflate_open(i));
    EXPECT_TRUE(claw_.vent_open(i));
  }
  EXPECT_TRUE(RunUntil(ClawState::kIdle, milliseconds(2000)));
}

TEST_F(ClawControllerTest, ResetFaultWhileLinkStillDownReRaises) {
  GoHolding();
  claw_.SetLinkDown(true);
  Run(milliseconds(100));
  ASSERT_EQ(ctl_->state(), ClawState::kHoldingDegraded);
  ASSERT_TRUE(ctl_->ResetFault(now_).ok());
  EXPECT_EQ(ctl_->state(), ClawState::kHolding);
  Step();
  EXPECT_EQ(ctl_->state(), ClawState::kHoldingDegraded);
  EXPECT_EQ(ctl_->fault().kind, FaultKind::kLinkLost);
  EXPECT_EQ(claw_.vent_open_commands(), 0);
}

// One CommandValves per cylinder and change; the valve events name the
// valves that change, as PROTOCOL.md shows them ("cylinder 2: inflate on").
TEST_F(ClawControllerTest, ValveEventsNameTheValvesThatChange) {
  auto valve_messages = [&] {
    std::vector<std::string> m;
    for (const ControlEvent& e : ctl_->log().events()) {
      if (e.kind == ControlEventKind::kValve && e.cylinder == 0) m.push_back(e.message);
    }
    return m;
  };
  ASSERT_TRUE(ctl_->Grasp(now_).ok());
  EXPECT_EQ(valve_messages(), (std::vector<std::string>{"cylinder 0: inflate on"}));
  EXPECT_EQ(ctl_->valves(0), ValveCommand::kInflate);
  Run(milliseconds(100));
  ASSERT_EQ(ctl_->state(), ClawState::kPressurising);
  claw_.ClearCommands();
  ASSERT_TRUE(ctl_->Release(now_, true).ok());
  EXPECT_EQ(valve_messages().back(), "cylinder 0: inflate off, vent on");
  ASSERT_EQ(claw_.commands().size(), static_cast<std::size_t>(kCylinderCount));
  for (const Cmd& c : claw_.commands()) {
    EXPECT_EQ(c.kind, Cmd::kValves);
    EXPECT_EQ(c.valves, ValveCommand::kVent);
  }
  ASSERT_TRUE(RunUntil(ClawState::kIdle, milliseconds(2000)));
  EXPECT_EQ(valve_messages().back(), "cylinder 0: vent off");
  EXPECT_EQ(ctl_->valves(0), ValveCommand::kHold);
  EXPECT_EQ(ctl_->valves(4), std::nullopt);
}

TEST(ClawControllerOptionsTest, Validation) {
  FakeClawDriver claw;
  ClawControllerOptions o;
  EXPECT_TRUE(ValidateClawControllerOptions(o).ok());
  EXPECT_FALSE(ClawController::Create(nullptr, o).ok());
  o.hysteresis_kpa = o.tolerance_kpa;
  Status st = ValidateClawControllerOptions(o);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("hysteresis_kpa"), std::string::npos);
  EXPECT_FALSE(ClawController::Create(&claw, o).ok());
  o = ClawControllerOptions{};
  o.min_hold_kpa = 390.0;
  EXPECT_FALSE(ValidateClawControllerOptions(o).ok());
  o = ClawControllerOptions{};
  o.read_failures_before_degraded = 0;
  EXPECT_FALSE(ValidateClawControllerOptions(o).ok());
}

TEST(ControlEventLogTest, DropsOldestHalfWhenFull) {
  ControlEventLog log(4);
  int calls = 0;
  log.SetCallback([&](const ControlEvent&) { ++calls; });
  for (int i = 0; i < 9; ++i) {
    ControlEvent e;
    e.cylinder = i;
    log.Append(e);
  }
  EXPECT_EQ(calls, 9);
  EXPECT_EQ(log.total_appended(), 9u);
  EXPECT_LE(log.events().size(), 4u);
  EXPECT_EQ(log.events().back().cylinder, 8);
}

}  // namespace
}  // namespace clawplan::claw_control
