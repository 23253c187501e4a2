// FakeClawDriver: a test double of claw::ClawDriver with a crude pneumatic
// plant and fault injection, for ClawController's tests (tests only; the
// simulated plant with real dynamics is robot/sim/).
//
//   FakeClawDriver driver;
//   driver.SetLeak(2, 100.0);           // cylinder 2 loses 100 kPa/s
//   driver.SetInflateStuckClosed(1, true);
//   driver.SetLinkDown(true);           // every call fails UNAVAILABLE
//   driver.DropReads(3, 1);             // the next read of cylinder 3 fails
//   driver.Step(10ms);                  // advance the plant
//
// Plant per cylinder (gauge kPa): an open inflate valve (kInflate) adds
// pump_kpa_per_s up to the cylinder's set-point; an open vent (kVent)
// removes vent_kpa_per_s down to 0; a leak removes its rate down to 0.
// Every valve and set-point command that reached the fake is recorded in
// commands(), accepted or not.
#pragma once

#include <array>
#include <chrono>
#include <vector>

#include "robot/driver/claw_driver.h"

namespace clawplan::claw_control {

class FakeClawDriver : public claw::ClawDriver {
 public:
  struct Command {
    enum Kind { kValves, kSetpoint } kind;
    int cylinder;
    claw::ValveCommand valves;  // kValves only
    double kpa;                 // kSetpoint only
  };

  double pump_kpa_per_s = 800.0;
  double vent_kpa_per_s = 1500.0;

  Status CommandValves(claw::Cylinder cylinder, claw::ValveCommand command) override;
  Status SetPressureSetpoint(claw::Cylinder cylinder, double kpa) override;
  Result<double> ReadPressure(claw::Cylinder cylinder) override;
  Result<double> ReadPosition(claw::Cylinder cylinder) override;
  Result<claw::ClawStatus> ReadStatus() override;

  void Step(std::chrono::milliseconds dt);

  // Injection (cylinder indices 0..3).
  void SetLeak(int cylinder, double kpa_per_s) { leak_[cylinder] = kpa_per_s; }
  void SetInflateStuckClosed(int cylinder, bool stuck) { inflate_stuck_closed_[cylinder] = stuck; }
  void SetVentStuckClosed(int cylinder, bool stuck) { vent_stuck_closed_[cylinder] = stuck; }
  void DropReads(int cylinder, int count) { drop_reads_[cylinder] = count; }
  void SetLinkDown(bool down) { link_down_ = down; }
  void SetPressure(int cylinder, double kpa) { pressure_[cylinder] = kpa; }

  // State.
  double pressure(int cylinder) const { return pressure_[cylinder]; }
  bool inflate_open(int cylinder) const {
    return valves_[cylinder] == claw::ValveCommand::kInflate;
  }
  bool vent_open(int cylinder) const { return valves_[cylinder] == claw::ValveCommand::kVent; }
  const std::vector<Command>& commands() const { return commands_; }
  // kVent commands that reached the fake (accepted or not).
  int vent_open_commands() const;
  void ClearCommands() { commands_.clear(); }

 private:
  Status Check(claw::Cylinder cylinder) const;

  std::array<double, claw::kCylinderCount> pressure_{};
  std::array<claw::ValveCommand, claw::kCylinderCount> valves_{};  // kHold
  std::array<double, claw::kCylinderCount> setpoint_kpa_{};
  std::array<double, claw::kCylinderCount> leak_{};
  std::array<bool, claw::kCylinderCount> inflate_stuck_closed_{};
  std::array<bool, claw::kCylinderCount> vent_stuck_closed_{};
  std::array<int, claw::kCylinderCount> drop_reads_{};
  bool link_down_ = false;
  std::vector<Command> commands_;
};

}  // namespace clawplan::claw_control
