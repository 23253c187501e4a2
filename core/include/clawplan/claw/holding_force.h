// Holding force of a claw pose: a quasi-static estimate (documented model).
//
// Self-locking (Eq. 1 of the paper, as in ThetaMinFromFriction): a caught
// hook whose contact angle is theta (the discriminator's angle between the
// contact normal and -d) has a normal elevation phi = pi/2 - theta against
// the drag direction; with the pulling force at angle alpha from the wall
// normal it is self-locking when alpha < phi + atan(mu).
//
// Force model. The cylinder of a secondary claw pushes its caught hooks
// with driving_force_n, shared equally: each of its k caught hooks carries
// F / k. A self-locking hook transmits its share; a slipping hook transmits
// nothing. So secondary claw c holds H_c = F * locking_c / k_c (0 when it
// catches nothing), and the ground pushes back on it along -d_c (wall
// frame). Summing the parts of these reactions that point up the wall
// (+y) gives the capacity against loads down the wall, `up_n`; the parts
// pointing down give `down_n`. holding_force_n = up_n: the force the claw
// can hold against gravity (weight m g acts along -y).
//
// Wall acceleration (quasi-static). If the wall moves along y with
// acceleration amplitude a, the claw needs m (g + a) from the up-the-wall
// reactions and m (a - g) from the down-the-wall reactions, so
//   max_wall_acceleration = max(0, min(up_n / m - g, down_n / m + g)).
// Dynamics (hook compliance, resonance) are ignored; compare with the
// paper's vibration test, quoted below: at 12.5 Hz the claw survived
// 2.25 mm amplitude with driving force (a = (2 pi f)^2 A = 13.9 m/s^2) and
// 0.69 mm without (4.26 m/s^2).
#pragma once

#include <array>

#include <Eigen/Core>

#include "clawplan/claw/claw_model.h"

namespace clawplan {

inline constexpr double kStandardGravityMps2 = 9.80665;
inline constexpr double kPaperVibrationFrequencyHz = 12.5;
inline constexpr double kPaperVibrationAmplitudeDrivenM = 2.25e-3;
inline constexpr double kPaperVibrationAmplitudeUndrivenM = 0.69e-3;
// (2 pi 12.5)^2 * amplitude, m/s^2.
inline constexpr double kPaperVibrationAccelerationDrivenMps2 =
    (2 * 3.141592653589793 * 12.5) * (2 * 3.141592653589793 * 12.5) * 2.25e-3;
inline constexpr double kPaperVibrationAccelerationUndrivenMps2 =
    (2 * 3.141592653589793 * 12.5) * (2 * 3.141592653589793 * 12.5) * 0.69e-3;

// Eq. 1: alpha < (pi/2 - theta) + atan(mu).
bool IsSelfLocking(double theta_rad, double friction_coefficient, double grasp_force_angle_rad);

// What the holding estimate needs of one secondary claw.
struct ClawCatchCount {
  int caught = 0;                                      // hooks that catch
  int locking = 0;                                     // of which self-locking
  Eigen::Vector2d drag_wall = Eigen::Vector2d(0, -1);  // unit, wall frame
};

struct HoldingEstimate {
  std::array<double, kSecondaryClawCount> claw_force_n{};  // H_c
  double up_n = 0;                                         // capacity against loads down the wall
  double down_n = 0;                                       // capacity against loads up the wall
  double holding_force_n = 0;                              // = up_n
  double weight_n = 0;                                     // m g
  double max_wall_acceleration_mps2 = 0;
};

// The estimate above. Precondition: ValidateClawModel(model).ok().
HoldingEstimate EstimateHolding(const ClawModel& model,
                                const std::array<ClawCatchCount, kSecondaryClawCount>& counts);

// The same from each secondary claw's force H_c (newtons, >= 0) and unit
// wall-frame drag direction: what EstimateHolding does once it has H_c, for
// callers whose H_c is an expectation (the multi-scale planner).
HoldingEstimate HoldingFromClawForces(const ClawModel& model,
                                      const std::array<double, kSecondaryClawCount>& force_n,
                                      const std::array<Eigen::Vector2d, kSecondaryClawCount>& drag);

}  // namespace clawplan
