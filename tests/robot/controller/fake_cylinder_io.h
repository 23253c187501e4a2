// FakeCylinderIo: a test double of CylinderIo with a crude pneumatic plant
// and fault injection, for ClawController's tests.
//
//   FakeCylinderIo io;
//   io.SetLeak(2, 100.0);           // cylinder 2 loses 100 kPa/s
//   io.SetInflateStuckClosed(1, true);
//   io.SetLinkDown(true);           // every call fails UNAVAILABLE
//   io.DropReads(3, 1);             // the next read of cylinder 3 fails
//   io.Step(10ms);                  // advance the plant
//
// Plant per cylinder (gauge kPa): an open inflate valve adds pump_kpa_per_s
// up to the regulator set-point; an open vent removes vent_kpa_per_s down
// to 0; a leak removes its rate down to 0. Every valve command that reached
// the fake is recorded in commands().
#pragma once

#include <array>
#include <chrono>
#include <vector>

#include "robot/controller/cylinder_io.h"

namespace clawplan::claw_control {

class FakeCylinderIo : public CylinderIo {
 public:
  struct Command {
    enum Kind { kInflate, kVent, kSetpoint } kind;
    int cylinder;  // -1 for kSetpoint
    bool on;
    double kpa;  // kSetpoint only
  };

  double pump_kpa_per_s = 800.0;
  double vent_kpa_per_s = 1500.0;

  Status CommandInflate(int cylinder, bool on) override;
  Status CommandVent(int cylinder, bool on) override;
  Status SetPressureSetpoint(double kpa) override;
  Result<double> ReadPressureKpa(int cylinder) override;
  Result<double> ReadPositionMm(int cylinder) override;

  void Step(std::chrono::milliseconds dt);

  // Injection.
  void SetLeak(int cylinder, double kpa_per_s) { leak_[cylinder] = kpa_per_s; }
  void SetInflateStuckClosed(int cylinder, bool stuck) { inflate_stuck_closed_[cylinder] = stuck; }
  void SetVentStuckClosed(int cylinder, bool stuck) { vent_stuck_closed_[cylinder] = stuck; }
  void DropReads(int cylinder, int count) { drop_reads_[cylinder] = count; }
  void SetLinkDown(bool down) { link_down_ = down; }
  void SetPressure(int cylinder, double kpa) { pressure_[cylinder] = kpa; }

  // State.
  double pressure(int cylinder) const { return pressure_[cylinder]; }
  bool inflate_open(int cylinder) const { return inflate_[cylinder]; }
  bool vent_open(int cylinder) const { return vent_[cylinder]; }
  const std::vector<Command>& commands() const { return commands_; }
  // Vent-open commands that reached the fake (accepted or not).
  int vent_open_commands() const;
  void ClearCommands() { commands_.clear(); }

 private:
  Status Check(int cylinder) const;

  std::array<double, kCylinderCount> pressure_{};
  std::array<bool, kCylinderCount> inflate_{};
  std::array<bool, kCylinderCount> vent_{};
  std::array<double, kCylinderCount> leak_{};
  std::array<bool, kCylinderCount> inflate_stuck_closed_{};
  std::array<bool, kCylinderCount> vent_stuck_closed_{};
  std::array<int, kCylinderCount> drop_reads_{};
  double setpoint_kpa_ = 0.0;
  bool link_down_ = false;
  std::vector<Command> commands_;
};

}  // namespace clawplan::claw_control
