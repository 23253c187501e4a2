// CylinderIo: the narrow view of the claw's four pneumatic cylinders that
// ClawController needs. The real claw driver (client/claw/) is adapted to
// it by the adapter daemon; the tests use a fake plant.
//
//   CylinderIo* io = ...;
//   io->SetPressureSetpoint(400.0);       // supply regulator, gauge kPa
//   io->CommandVent(2, false);
//   io->CommandInflate(2, true);          // open cylinder 2's inflate valve
//   Result<double> p = io->ReadPressureKpa(2);
//
// Cylinders are numbered 0 .. kCylinderCount - 1. Pressures are gauge kPa,
// positions millimetres of stroke from fully retracted. Every call may fail
// (link down, timeout, device error); a failed read carries no value and the
// controller never treats it as one.
//
// Threads: the controller calls it from the one thread that drives Tick().
#pragma once

#include "clawplan/status.h"

namespace clawplan::claw_control {

inline constexpr int kCylinderCount = 4;

class CylinderIo {
 public:
  virtual ~CylinderIo() = default;

  // Opens (on) or closes (off) the inflate valve of `cylinder`.
  virtual Status CommandInflate(int cylinder, bool on) = 0;

  // Opens (on) or closes (off) the vent valve of `cylinder`.
  virtual Status CommandVent(int cylinder, bool on) = 0;

  // The supply regulator's set-point, shared by the four cylinders.
  virtual Status SetPressureSetpoint(double kpa) = 0;

  virtual Result<double> ReadPressureKpa(int cylinder) = 0;
  virtual Result<double> ReadPositionMm(int cylinder) = 0;
};

}  // namespace clawplan::claw_control
