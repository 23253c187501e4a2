#include "clawplan/claw/holding_force.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace clawplan {

bool IsSelfLocking(double theta_rad, double mu, double alpha_rad) {
  return alpha_rad < (std::numbers::pi / 2 - theta_rad) + std::atan(mu);
}

HoldingEstimate EstimateHolding(const ClawModel& model,
                                const std::array<ClawCatchCount, kSecondaryClawCount>& counts) {
  std::array<double, kSecondaryClawCount> force{};
  std::array<Eigen::Vector2d, kSecondaryClawCount> drag;
  for (int c = 0; c < kSecondaryClawCount; ++c) {
    const ClawCatchCount& k = counts[c];
    drag[c] = k.drag_wall;
    if (k.caught > 0) force[c] = model.driving_force_n * k.locking / k.caught;
  }
  return HoldingFromClawForces(model, force, drag);
}

HoldingEstimate HoldingFromClawForces(const ClawModel& model,
                                      const std::array<double, kSecondaryClawCount>& force_n,
                                      const std::array<Eigen::Vector2d, kSecondaryClawCount>& drag) {
  HoldingEstimate h;
  for (int c = 0; c < kSecondaryClawCount; ++c) {
    const double force = force_n[c];
    h.claw_force_n[c] = force;
    const double up = -drag[c].y() * force;  // reaction along -d, its y part
    if (up > 0) h.up_n += up;
    if (up < 0) h.down_n += -up;
  }
  h.holding_force_n = h.up_n;
  h.weight_n = model.mass_kg * kStandardGravityMps2;
  const double a = std::min(h.up_n / model.mass_kg - kStandardGravityMps2,
                            h.down_n / model.mass_kg + kStandardGravityMps2);
  h.max_wall_acceleration_mps2 = std::max(0.0, a);
  return h;
}

}  // namespace clawplan
