// The claw's four pneumatic cylinders and the valve commands they take.
//
// Each secondary claw (upper, lower, left, right; see the README's
// --claw-directions) is driven by one single-acting cylinder behind an
// inflate valve and a vent valve. Pressures are gauge, in kPa; piston
// positions are in mm from the retracted end of the 17.5 mm stroke.
#pragma once

#include <array>

#include "clawplan/status.h"

namespace clawplan::claw {

enum class Cylinder { kUpper = 0, kLower = 1, kLeft = 2, kRight = 3 };

inline constexpr int kCylinderCount = 4;
inline constexpr std::array<Cylinder, kCylinderCount> kAllCylinders = {
    Cylinder::kUpper, Cylinder::kLower, Cylinder::kLeft, Cylinder::kRight};

// 0 for kUpper ... 3 for kRight: the cylinder's slot in the register map.
constexpr int CylinderIndex(Cylinder c) { return static_cast<int>(c); }

// False for a value cast from an integer outside 0..3; drivers answer such a
// cylinder with INVALID_ARGUMENT.
constexpr bool IsValidCylinder(Cylinder c) {
  return CylinderIndex(c) >= 0 && CylinderIndex(c) < kCylinderCount;
}

// OK, or INVALID_ARGUMENT naming the index when !IsValidCylinder(c).
Status CheckCylinder(Cylinder c);

// "upper", "lower", "left", "right".
const char* CylinderName(Cylinder c);

// What the valve pair of one cylinder does:
//   kInflate: inflate valve open, vent closed (the pressure-control valve
//             drives the cylinder towards its set-point);
//   kHold:    both closed (the trapped air stays, leaks apart);
//   kVent:    vent open, inflate closed (the cylinder exhausts to ambient).
enum class ValveCommand { kHold = 0, kInflate = 1, kVent = 2 };

// "hold", "inflate", "vent".
const char* ValveCommandName(ValveCommand command);

// Piston stroke of every cylinder (the paper's prototype), mm.
inline constexpr double kStrokeMm = 17.5;

// Largest pressure set-point a driver accepts, kPa gauge. A set-point above
// the pump's supply pressure is accepted but cannot be reached.
inline constexpr double kMaxSetpointKpa = 700.0;

}  // namespace clawplan::claw
