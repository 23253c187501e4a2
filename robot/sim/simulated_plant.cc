#include "robot/sim/simulated_plant.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace clawplan::claw {
namespace {

constexpr double kAtmosphereKpa = 101.325;

bool InflateOpen(bool cmd, ValveFault fault) {
  if (fault == ValveFault::kInflateStuckClosed) return false;
  if (fault == ValveFault::kInflateStuckOpen) return true;
  return cmd;
}

bool VentOpen(bool cmd, ValveFault fault) {
  if (fault == ValveFault::kVentStuckClosed) return false;
  if (fault == ValveFault::kVentStuckOpen) return true;
  return cmd;
}

Status Positive(const char* name, double v) {
  if (!(std::isfinite(v) && v > 0.0)) {
    return InvalidArgument(std::string("PlantOptions.") + name + " must be > 0 (got " +
                           std::to_string(v) + ")");
  }
  return Status::Ok();
}

}  // namespace

SimulatedPlant::SimulatedPlant(PlantOptions options) : options_(options) {}

SimulatedPlant::~SimulatedPlant() { StopRealTime(); }

Status SimulatedPlant::ValidateOptions(const PlantOptions& o) {
  CLAWPLAN_RETURN_IF_ERROR(Positive("supply_pressure_kpa", o.supply_pressure_kpa));
  CLAWPLAN_RETURN_IF_ERROR(Positive("pump_flow_nl_per_min", o.pump_flow_nl_per_min));
  CLAWPLAN_RETURN_IF_ERROR(Positive("nominal_pressure_kpa", o.nominal_pressure_kpa));
  CLAWPLAN_RETURN_IF_ERROR(Positive("driving_force_n", o.driving_force_n));
  CLAWPLAN_RETURN_IF_ERROR(Positive("stroke_mm", o.stroke_mm));
  CLAWPLAN_RETURN_IF_ERROR(Positive("fill_time_constant_s", o.fill_time_constant_s));
  CLAWPLAN_RETURN_IF_ERROR(Positive("vent_time_constant_s", o.vent_time_constant_s));
  CLAWPLAN_RETURN_IF_ERROR(Positive("position_time_constant_s", o.position_time_constant_s));
  CLAWPLAN_RETURN_IF_ERROR(Positive("full_stroke_kpa", o.full_stroke_kpa));
  CLAWPLAN_RETURN_IF_ERROR(Positive("max_step_s", o.max_step_s));
  if (!(o.dead_volume_mm3 >= 0.0)) {
    return InvalidArgument("PlantOptions.dead_volume_mm3 must be >= 0");
  }
  if (!(o.breakaway_kpa >= 0.0 && o.breakaway_kpa < o.full_stroke_kpa)) {
    return InvalidArgument("PlantOptions.breakaway_kpa must be in [0, full_stroke_kpa)");
  }
  return Status::Ok();
}

double SimulatedPlant::PistonAreaMm2() const {
  // N / kPa = 1e-3 m^2 ... F[N] / (p[kPa] * 1e3 [Pa/kPa]) m^2 * 1e6 mm^2/m^2.
  return options_.driving_force_n / options_.nominal_pressure_kpa * 1e3;
}

double SimulatedPlant::BoreMm() const {
  return std::sqrt(4.0 * PistonAreaMm2() / std::numbers::pi);
}

double SimulatedPlant::CylinderVolumeMm3() const {
  return PistonAreaMm2() * options_.stroke_mm + options_.dead_volume_mm3;
}

void SimulatedPlant::SetValves(Cylinder c, bool inflate_open, bool vent_open) {
  std::lock_guard<std::mutex> lock(mu_);
  cylinders_[CylinderIndex(c)].inflate_cmd = inflate_open;
  cylinders_[CylinderIndex(c)].vent_cmd = vent_open;
}

void SimulatedPlant::SetValveCommand(Cylinder c, ValveCommand command) {
  SetValves(c, command == ValveCommand::kInflate, command == ValveCommand::kVent);
}

void SimulatedPlant::SetSetpoint(Cylinder c, double kpa) {
  std::lock_guard<std::mutex> lock(mu_);
  cylinders_[CylinderIndex(c)].setpoint_kpa = std::isfinite(kpa) ? std::max(0.0, kpa) : 0.0;
}

double SimulatedPlant::Setpoint(Cylinder c) const {
  std::lock_guard<std::mutex> lock(mu_);
  return cylinders_[CylinderIndex(c)].setpoint_kpa;
}

void SimulatedPlant::Step(double dt_s) {
  if (!(dt_s > 0.0)) return;
  std::lock_guard<std::mutex> lock(mu_);
  const int n = static_cast<int>(std::ceil(dt_s / options_.max_step_s));
  const double h = dt_s / n;
  for (int i = 0; i < n; ++i) SubStepLocked(h);
}

void SimulatedPlant::SubStepLocked(double h) {
  // The pressure rise each open inflate valve asks for; when together they
  // ask for more than the pump delivers (isothermal: dp/dt = p_atm * Q / V
  // for one cylinder), every one gets the same fraction of its demand.
  std::array<double, kCylinderCount> rate{};
  double demand = 0.0;
  for (int i = 0; i < kCylinderCount; ++i) {
    const CylinderState& s = cylinders_[i];
    if (!InflateOpen(s.inflate_cmd, s.fault) || !pump_running_) continue;
    const double target = std::min(s.setpoint_kpa, options_.supply_pressure_kpa);
    rate[i] = (target - s.pressure_kpa) / options_.fill_time_constant_s;
    if (rate[i] > 0.0) demand += rate[i];
  }
  const double q_mm3_per_s = options_.pump_flow_nl_per_min * 1e6 / 60.0;
  const double capacity_kpa_per_s = kAtmosphereKpa * q_mm3_per_s / CylinderVolumeMm3();
  const double share = demand > capacity_kpa_per_s ? capacity_kpa_per_s / demand : 1.0;

  for (int i = 0; i < kCylinderCount; ++i) {
    CylinderState& s = cylinders_[i];
    double dp = rate[i] > 0.0 ? rate[i] * share : rate[i];
    if (VentOpen(s.vent_cmd, s.fault)) dp -= s.pressure_kpa / options_.vent_time_constant_s;
    dp -= s.leak_kpa_per_s * s.pressure_kpa / options_.nominal_pressure_kpa;
    s.pressure_kpa = std::max(0.0, s.pressure_kpa + dp * h);

    const double span = options_.full_stroke_kpa - options_.breakaway_kpa;
    const double frac = std::clamp((s.pressure_kpa - options_.breakaway_kpa) / span, 0.0, 1.0);
    const double target_mm = frac * options_.stroke_mm;
    const double a = std::min(1.0, h / options_.position_time_constant_s);
    s.position_mm =
        std::clamp(s.position_mm + (target_mm - s.position_mm) * a, 0.0, options_.stroke_mm);
  }
  time_s_ += h;
}

double SimulatedPlant::TimeS() const {
  std::lock_guard<std::mutex> lock(mu_);
  return time_s_;
}

CylinderReading SimulatedPlant::Read(Cylinder c) const {
  std::lock_guard<std::mutex> lock(mu_);
  const CylinderState& s = cylinders_[CylinderIndex(c)];
  CylinderReading r;
  r.pressure_valid = !s.dropout;
  r.pressure_kpa = s.dropout ? 0.0 : s.pressure_kpa;
  r.position_mm = s.position_mm;
  return r;
}

ClawStatus SimulatedPlant::ReadStatus() const {
  std::lock_guard<std::mutex> lock(mu_);
  ClawStatus status;
  for (int i = 0; i < kCylinderCount; ++i)
    status.pressure_sensor_invalid[i] = cylinders_[i].dropout;
  status.pump_ready = pump_running_;
  return status;
}

double SimulatedPlant::DrivingForceN(Cylinder c) const {
  std::lock_guard<std::mutex> lock(mu_);
  return cylinders_[CylinderIndex(c)].pressure_kpa * 1e3 * PistonAreaMm2() * 1e-6;
}

void SimulatedPlant::SetLeakRate(Cylinder c, double kpa_per_s_at_nominal) {
  std::lock_guard<std::mutex> lock(mu_);
  cylinders_[CylinderIndex(c)].leak_kpa_per_s =
      std::isfinite(kpa_per_s_at_nominal) ? std::max(0.0, kpa_per_s_at_nominal) : 0.0;
}

void SimulatedPlant::SetValveFault(Cylinder c, ValveFault fault) {
  std::lock_guard<std::mutex> lock(mu_);
  cylinders_[CylinderIndex(c)].fault = fault;
}

void SimulatedPlant::SetSensorDropout(Cylinder c, bool dropout) {
  std::lock_guard<std::mutex> lock(mu_);
  cylinders_[CylinderIndex(c)].dropout = dropout;
}

void SimulatedPlant::SetPumpRunning(bool running) {
  std::lock_guard<std::mutex> lock(mu_);
  pump_running_ = running;
}

Status SimulatedPlant::StartRealTime(std::chrono::milliseconds period, double time_scale) {
  if (real_time_thread_.joinable()) {
    return InvalidArgument("SimulatedPlant real-time thread already running");
  }
  if (period.count() <= 0 || !(time_scale > 0.0)) {
    return InvalidArgument("SimulatedPlant real-time period and time_scale must be > 0");
  }
  real_time_stop_ = false;
  real_time_thread_ = std::thread([this, period, time_scale] {
    auto last = std::chrono::steady_clock::now();
    while (!real_time_stop_.load()) {
      std::this_thread::sleep_for(period);
      const auto now = std::chrono::steady_clock::now();
      Step(std::chrono::duration<double>(now - last).count() * time_scale);
      last = now;
    }
  });
  return Status::Ok();
}

void SimulatedPlant::StopRealTime() {
  real_time_stop_ = true;
  if (real_time_thread_.joinable()) real_time_thread_.join();
}

}  // namespace clawplan::claw
