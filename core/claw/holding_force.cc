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
  HoldingEstimate h;
  for (int c = 0; c < kSecondaryClawCount; ++c) {
    const ClawCatchCount& k = counts[c];
    if (k.caught <= 0) continue;
    const double force = model.driving_force_n * k.locking / k.caught;
    h.claw_force_n[c] = force;
    const double up = -k.drag_wall.y() * force;  // reaction along -d, its y part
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
