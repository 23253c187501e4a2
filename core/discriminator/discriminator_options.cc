#include "clawplan/discriminator/discriminator_options.h"

#include <cmath>
#include <numbers>
#include <string>

#include "clawplan/number_text.h"

namespace clawplan {

Status ValidateDiscriminatorOptions(const DiscriminatorOptions& o) {
  if (!std::isfinite(o.hook_radius_m) || o.hook_radius_m <= 0) {
    return InvalidArgument("hook_radius_m must be finite and > 0 (got " +
                           NumberText(o.hook_radius_m) + ")");
  }
  if (!(o.theta_min_rad >= 0 && o.theta_min_rad < std::numbers::pi / 2)) {
    return InvalidArgument("theta_min_rad must be in [0, pi/2) (got " +
                           NumberText(o.theta_min_rad) + ")");
  }
  if (o.drag_directions.empty()) {
    return InvalidArgument("drag_directions is empty: give at least one direction");
  }
  for (std::size_t i = 0; i < o.drag_directions.size(); ++i) {
    const Eigen::Vector3d& d = o.drag_directions[i];
    if (!d.allFinite() || d.squaredNorm() == 0) {
      return InvalidArgument("drag_directions[" + std::to_string(i) +
                             "] must be finite and non-zero");
    }
  }
  if (!(o.tolerance >= 0 && o.tolerance <= 1e-3)) {
    return InvalidArgument("tolerance must be in [0, 1e-3] (got " + NumberText(o.tolerance) + ")");
  }
  if (o.footprint) {
    const FootprintRect& f = *o.footprint;
    if (!std::isfinite(f.x_min) || !std::isfinite(f.x_max) || !std::isfinite(f.y_min) ||
        !std::isfinite(f.y_max) || f.x_min > f.x_max || f.y_min > f.y_max) {
      return InvalidArgument("footprint must have finite bounds with min <= max");
    }
  }
  if (!(std::isfinite(o.occupancy_cell_m) && o.occupancy_cell_m >= 0)) {
    return InvalidArgument("occupancy_cell_m must be finite and >= 0 (got " +
                           NumberText(o.occupancy_cell_m) + ")");
  }
  if (o.num_threads < 0) {
    return InvalidArgument("num_threads must be >= 0 (got " + std::to_string(o.num_threads) + ")");
  }
  return Status::Ok();
}

Result<double> ThetaMinFromFriction(double mu, double alpha) {
  if (!std::isfinite(mu) || mu < 0) {
    return InvalidArgument("friction coefficient mu must be finite and >= 0 (got " +
                           NumberText(mu) + ")");
  }
  if (!(alpha >= 0 && alpha <= std::numbers::pi / 2)) {
    return InvalidArgument("grasp force angle must be in [0, pi/2] (got " + NumberText(alpha) +
                           ")");
  }
  const double theta_min = std::max(0.0, alpha - std::atan(mu));
  if (theta_min >= std::numbers::pi / 2) {
    return OutOfRange("mu = " + NumberText(mu) +
                      " with a force along the wall leaves no graspable contact");
  }
  return theta_min;
}

}  // namespace clawplan
