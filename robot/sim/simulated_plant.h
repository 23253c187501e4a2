// SimulatedPlant: a test fake of the claw's pneumatics (pump, one
// pressure-control valve and inflate/vent valve pair per cylinder, four
// cylinders), with fault injection. Not a model to tune a controller on
// beyond "does it react sensibly": the dynamics are first order.
//
// Model (PlantOptions gives every number; all pressures gauge, kPa):
// - Cylinder: bore chosen so that nominal_pressure_kpa x piston area equals
//   driving_force_n: 12.7 N at 400 kPa gives an area of 31.75 mm^2, bore
//   6.36 mm (BoreMm()). Stroke 17.5 mm. The piston position follows the
//   pressure against a light return spring: it starts moving at
//   breakaway_kpa and reaches the end of the stroke at full_stroke_kpa,
//   linearly in between, with time constant position_time_constant_s.
// - Inflate valve open: the pressure-control valve drives the pressure
//   towards min(set-point, supply) with time constant fill_time_constant_s
//   (and relieves when above it). The pump delivers at most
//   pump_flow_nl_per_min (normal litres per minute) shared by all cylinders
//   filling at once: with cylinder volume V (swept + dead_volume_mm3) the
//   pump supports a total pressure rise of atm * Q / V (1689 kPa/s with the
//   defaults: one cylinder 0 -> 400 kPa in about 0.3 s, four in about 1 s);
//   when the open valves ask for more, each gets the same fraction of its
//   demand.
// - Vent valve open: exhausts towards 0 with time constant vent_time_constant_s.
// - Both closed (hold): only the leak, leak_kpa_per_s at nominal pressure,
//   proportional to the pressure.
// Faults: a leak per cylinder, a valve stuck open or closed (the command is
// ignored), pressure sensor dropout (the reading is marked invalid; the
// physics go on), pump stopped.
//
// Thread-safe: every method locks. Time advances only through Step() or
// the real-time thread (StartRealTime), never both at once.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "clawplan/status.h"
#include "robot/driver/claw_driver.h"
#include "robot/driver/cylinder.h"

namespace clawplan::claw {

struct PlantOptions {
  double supply_pressure_kpa = 600.0;
  double pump_flow_nl_per_min = 2.0;
  double nominal_pressure_kpa = 400.0;
  double driving_force_n = 12.7;  // at nominal pressure
  double stroke_mm = kStrokeMm;
  double dead_volume_mm3 = 1500.0;  // tubing and valve volume per cylinder
  double fill_time_constant_s = 0.05;
  double vent_time_constant_s = 0.04;
  double position_time_constant_s = 0.03;
  double breakaway_kpa = 30.0;
  double full_stroke_kpa = 200.0;
  double max_step_s = 0.001;  // Step() integrates in sub-steps this long
};

enum class ValveFault {
  kNone,
  kInflateStuckClosed,
  kInflateStuckOpen,
  kVentStuckClosed,
  kVentStuckOpen,
};

// One cylinder as its sensors see it.
struct CylinderReading {
  double pressure_kpa = 0.0;
  bool pressure_valid = true;
  double position_mm = 0.0;
};

class SimulatedPlant {
 public:
  explicit SimulatedPlant(PlantOptions options = {});
  ~SimulatedPlant();  // stops the real-time thread
  SimulatedPlant(const SimulatedPlant&) = delete;
  SimulatedPlant& operator=(const SimulatedPlant&) = delete;

  // INVALID_ARGUMENT naming the first field out of range (time constants and
  // pressures must be > 0, full_stroke_kpa > breakaway_kpa, ...).
  static Status ValidateOptions(const PlantOptions& options);

  const PlantOptions& options() const { return options_; }
  double BoreMm() const;  // from driving force and nominal pressure
  double PistonAreaMm2() const;
  double CylinderVolumeMm3() const;  // swept + dead volume

  // Commanded valve states (what the coils say); faults may override them.
  void SetValves(Cylinder c, bool inflate_open, bool vent_open);
  void SetValveCommand(Cylinder c, ValveCommand command);
  // Set-point of the pressure-control valve, kPa, clamped to >= 0.
  void SetSetpoint(Cylinder c, double kpa);
  double Setpoint(Cylinder c) const;

  // Advances the simulation by dt seconds (dt <= 0 does nothing).
  void Step(double dt_s);
  double TimeS() const;  // simulated seconds since construction

  CylinderReading Read(Cylinder c) const;
  ClawStatus ReadStatus() const;
  // Driving force of the cylinder now, N (pressure x area).
  double DrivingForceN(Cylinder c) const;

  // Fault injection.
  void SetLeakRate(Cylinder c, double kpa_per_s_at_nominal);
  void SetValveFault(Cylinder c, ValveFault fault);
  void SetSensorDropout(Cylinder c, bool dropout);
  void SetPumpRunning(bool running);

  // Real-time mode: a thread steps the plant every `period` by the elapsed
  // wall time x `time_scale` (2.0 runs the plant twice as fast as real time).
  // INVALID_ARGUMENT when already running or the arguments are not positive.
  Status StartRealTime(std::chrono::milliseconds period = std::chrono::milliseconds(5),
                       double time_scale = 1.0);
  void StopRealTime();  // idempotent

 private:
  struct CylinderState {
    double pressure_kpa = 0.0;
    double position_mm = 0.0;
    double setpoint_kpa = 0.0;
    bool inflate_cmd = false;
    bool vent_cmd = false;
    double leak_kpa_per_s = 0.0;
    ValveFault fault = ValveFault::kNone;
    bool dropout = false;
  };

  void SubStepLocked(double dt_s);

  const PlantOptions options_;
  mutable std::mutex mu_;
  std::array<CylinderState, kCylinderCount> cylinders_{};
  bool pump_running_ = true;
  double time_s_ = 0.0;

  std::thread real_time_thread_;
  std::atomic<bool> real_time_stop_{false};
};

}  // namespace clawplan::claw
