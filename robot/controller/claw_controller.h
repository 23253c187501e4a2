// ClawController: the state machine of one claw's four pneumatic cylinders.
// It is driven by commands (Grasp, Release, EmergencyStop, ResetFault) and
// by Tick(now), called periodically (e.g. every 10 ms); it reads the
// cylinders and moves their valves only through claw::ClawDriver (the one
// hardware interface, robot/driver/claw_driver.h: Modbus in the adapter, a
// simulated plant or a fake in tests), and only inside those calls. Time
// comes in as arguments, so it is deterministic.
//
//   auto ctl = ClawController::Create(&driver, ClawControllerOptions{});
//   (*ctl)->log().SetCallback(EmitJsonLine);
//   (*ctl)->Grasp(ControlClock::now());
//   for (;;) { (*ctl)->Tick(ControlClock::now()); sleep(10ms); }
//
// States and transitions:
//
//   idle --Grasp--> pressurising --all 4 >= setpoint-tol--> holding
//   pressurising --timeout / valve stuck (cylinder named)--> fault
//   holding --pressure < min_hold longer than grace (cylinder named)-->
//       holding_degraded(pressure_low)
//   holding --reads of a cylinder fail N ticks in a row-->
//       holding_degraded(link_lost)
//   holding_degraded(link_lost) --all reads valid again--> holding
//   holding_degraded --ResetFault--> holding
//   holding | holding_degraded | pressurising | fault --Release, when
//       other_claws_holding--> releasing
//   releasing --all 4 <= released_kpa--> idle
//   releasing --timeout (cylinder named)--> fault
//   fault --ResetFault--> idle
//   any --EmergencyStop--> emergency_stop --ResetFault--> idle
//
// Valves: each cylinder's inflate/vent pair is set by one
// ClawDriver::CommandValves (kInflate, kHold or kVent), so the two valves of
// a cylinder are never open together. The set-point goes to all four
// cylinders (ClawDriver::SetPressureSetpoint per cylinder).
//
// Valves per state:
//   idle: inflate and vent closed.
//   pressurising: vent closed, inflate open until the cylinder reaches
//     the set-point, then closed.
//   holding: vent closed; inflate opened below setpoint - hysteresis,
//     closed at setpoint - tolerance.
//   holding_degraded: the claw is still holding and NEVER vents. Cylinders
//     whose reads are valid keep being regulated exactly as in holding
//     (inflate only; a leak beyond the pump's capacity keeps inflating);
//     a cylinder whose read failed gets no valve command at all: its valves
//     stay as they were last commanded. No vent valve is ever opened.
//   releasing: inflate closed, vent open.
//   fault: inflate and vent closed: the air already in stays in (after a
//     release timeout the vents stay open: the release was commanded).
//   emergency_stop: inflate closed, vent open on all four (the claw lets
//     go: e-stop means "depressurise now"; the robot's e-stop policy must
//     decide whether the claw may be e-stopped while the robot hangs on
//     it). Failed vent commands are retried on every Tick.
//
// The controller never vents on its own: only Release (refused unless
// other_claws_holding) and EmergencyStop open a vent. Losing the planner or
// the motion side has no input here, so the claw goes on holding; losing
// the I/O link is holding_degraded(link_lost) as above. A failed read is
// logged (read_failed on the first failure of a run, read_recovered when
// it comes back) and never used as a value: regulation, the low-pressure
// timer and the reached test only look at valid reads.
//
// Every command (accepted or refused), state change, fault, failed I/O and
// valve command is appended to log() with its time. A failed command is
// retried on every Tick; a run of failures (of one valve, of the set-point,
// of one cylinder's reads) is logged once, at its first failure, and its
// end once (read_recovered, or the valve event of the command that passed).
//
// Refused commands return INVALID_ARGUMENT (not allowed in this state) or
// PERMISSION_DENIED (Release while another claw is not holding); the state
// does not change.
//
// Threads: not thread-safe; call everything from one thread.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "clawplan/status.h"
#include "robot/controller/claw_controller_options.h"
#include "robot/controller/claw_state.h"
#include "robot/controller/control_event_log.h"
#include "robot/driver/claw_driver.h"
#include "robot/driver/cylinder.h"

namespace clawplan::claw_control {

// The active fault; kind kNone when there is none.
struct ClawFault {
  FaultKind kind = FaultKind::kNone;
  int cylinder = -1;  // the cylinder at fault, -1 for none in particular
  std::string message;
};

class ClawController {
 public:
  using TimePoint = ControlClock::time_point;

  // `driver` must outlive the controller. INVALID_ARGUMENT for bad options
  // or a null driver. Creating sends nothing: the valves are assumed closed
  // (kHold on all four).
  static Result<std::unique_ptr<ClawController>> Create(claw::ClawDriver* driver,
                                                        const ClawControllerOptions& options);

  // idle -> pressurising: sets the set-point, closes the vents, opens the
  // inflate valves. A failed command is logged and retried on every Tick;
  // if it keeps failing, the pressurise timeout names the cylinder.
  Status Grasp(TimePoint now);

  // -> releasing, from holding, holding_degraded, pressurising or fault;
  // refused (PERMISSION_DENIED) unless `other_claws_holding` (the motion
  // side's word that every other claw of the robot is holding).
  Status Release(TimePoint now, bool other_claws_holding);

  // From any state: close inflates, open vents -> emergency_stop. Returns
  // the first failed valve command (the state changes anyway and the
  // commands are retried on Tick).
  Status EmergencyStop(TimePoint now);

  // fault -> idle, emergency_stop -> idle (vents closed),
  // holding_degraded -> holding (the fault is re-raised if still present).
  Status ResetFault(TimePoint now);

  // One control step: reads the four pressures, runs the current state.
  void Tick(TimePoint now);

  ClawState state() const { return state_; }
  const ClawFault& fault() const { return fault_; }
  // The last valid pressure of `cylinder`; nullopt before the first valid
  // read or while its reads fail.
  std::optional<double> pressure_kpa(int cylinder) const;
  // The valve command of `cylinder` (0 .. claw::kCylinderCount - 1) last
  // acknowledged by the driver; nullopt when the last command for it failed
  // (unknown) or for a bad index.
  std::optional<claw::ValveCommand> valves(int cylinder) const;
  // The same, per valve: whether the inflate (vent) valve is open.
  std::optional<bool> inflate_open(int cylinder) const;
  std::optional<bool> vent_open(int cylinder) const;

  ControlEventLog& log() { return log_; }
  const ControlEventLog& log() const { return log_; }
  const ClawControllerOptions& options() const { return options_; }

 private:
  struct CylinderState {
    std::optional<double> pressure;    // this tick's valid read, kPa
    std::optional<double> last_valid;  // last valid read, kPa
    int consecutive_read_failures = 0;
    claw::ValveCommand want = claw::ValveCommand::kHold;
    // Acknowledged by the driver; nullopt after a failed command.
    std::optional<claw::ValveCommand> valves = claw::ValveCommand::kHold;
    int valve_failures = 0;       // consecutive failed commands
    bool reached = false;         // pressurising: reached set-point
    double start_pressure = 0.0;  // pressurising: first valid read
    bool have_start_pressure = false;
    std::optional<TimePoint> low_since;  // holding: below min_hold since
  };

  ClawController(claw::ClawDriver* driver, const ClawControllerOptions& options);

  void ReadPressures(TimePoint now);
  // Sends the valve commands whose wanted state differs from the confirmed
  // one; skips cylinders in `skip`. Returns the first failure.
  Status ApplyValves(TimePoint now, const std::array<bool, claw::kCylinderCount>& skip);
  Status ApplyValves(TimePoint now);
  Status SendValves(TimePoint now, int cylinder, claw::ValveCommand command);
  void EnsureSetpoint(TimePoint now);

  void TickPressurising(TimePoint now);
  void TickHolding(TimePoint now);
  void TickReleasing(TimePoint now);
  // Holding and holding_degraded regulation of the cylinders with valid
  // reads; a cylinder without one keeps its valves.
  void Regulate(TimePoint now);

  void SetState(TimePoint now, ClawState to, const std::string& why);
  void RaiseFault(TimePoint now, ClawState to, FaultKind kind, int cylinder, std::string message);
  void Log(TimePoint now, ControlEventKind kind, int cylinder, std::string message);
  Status Refuse(TimePoint now, Status status);

  claw::ClawDriver* driver_;
  ClawControllerOptions options_;
  ControlEventLog log_;
  ClawState state_ = ClawState::kIdle;
  ClawFault fault_;
  std::array<CylinderState, claw::kCylinderCount> cyl_;
  std::array<bool, claw::kCylinderCount> setpoint_sent_{};  // this phase
  int setpoint_failures_ = 0;
  TimePoint phase_start_{};  // pressurising / releasing started
};

}  // namespace clawplan::claw_control
