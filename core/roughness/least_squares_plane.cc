#include "clawplan/roughness/least_squares_plane.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include "clawplan/number_text.h"

namespace clawplan {
namespace {

std::string PointLabel(std::size_t i, const Eigen::Vector3d& p) {
  return "point " + std::to_string(i) + " (" + NumberText(p.x()) + ", " + NumberText(p.y()) + ", " +
         NumberText(p.z()) + ")";
}

Status CheckFinite(PointsView points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points.x(i)) || !std::isfinite(points.y(i)) || !std::isfinite(points.z(i))) {
      return InvalidArgument(PointLabel(i, points[i]) + " has a non-finite coordinate");
    }
  }
  return Status::Ok();
}

// Centroid computed relative to the first point, then refined once, so that
// a large common offset does not cost precision. Plain loops, fixed order.
Eigen::Vector3d Centroid(PointsView points) {
  const std::size_t n = points.size();
  const double inv_n = 1.0 / static_cast<double>(n);
  double c[3] = {points.x(0), points.y(0), points.z(0)};
  for (int pass = 0; pass < 2; ++pass) {
    double s[3] = {0, 0, 0};
    for (std::size_t i = 0; i < n; ++i) {
      s[0] += points.x(i) - c[0];
      s[1] += points.y(i) - c[1];
      s[2] += points.z(i) - c[2];
    }
    for (int k = 0; k < 3; ++k) c[k] += s[k] * inv_n;
  }
  return Eigen::Vector3d(c[0], c[1], c[2]);
}

// Centred second moments of x, y (sums, not means).
struct XyMoments {
  double sxx = 0, sxy = 0, syy = 0;
};

}  // namespace

Result<HeightLine> FitHeightLine(std::span<const double> positions_m,
                                 std::span<const double> heights_m) {
  const std::size_t n = positions_m.size();
  if (heights_m.size() != n) {
    return InvalidArgument("line fit: " + std::to_string(n) + " positions but " +
                           std::to_string(heights_m.size()) + " heights");
  }
  if (n < 2) {
    return InvalidArgument("line fit needs at least 2 samples (got " + std::to_string(n) + ")");
  }
  double u_min = positions_m[0], u_max = positions_m[0];
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(positions_m[i]) || !std::isfinite(heights_m[i])) {
      return InvalidArgument("line fit: sample " + std::to_string(i) + " is not finite");
    }
    u_min = std::min(u_min, positions_m[i]);
    u_max = std::max(u_max, positions_m[i]);
  }
  const double magnitude = std::max(std::fabs(u_min), std::fabs(u_max));
  if (!(u_max - u_min > 1e-12 * magnitude)) {
    return InvalidArgument("line fit: all " + std::to_string(n) +
                           " positions are equal (to 1e-12 relative); no height line exists");
  }
  const double inv_n = 1.0 / static_cast<double>(n);
  double cu = positions_m[0], cz = heights_m[0];
  for (int pass = 0; pass < 2; ++pass) {
    double su = 0, sz = 0;
    for (std::size_t i = 0; i < n; ++i) {
      su += positions_m[i] - cu;
      sz += heights_m[i] - cz;
    }
    cu += su * inv_n;
    cz += sz * inv_n;
  }
  HeightLine line;
  line.centre_u = cu;
  line.centre_z = cz;
  // Two passes: fit, then fit the residuals and add the correction.
  for (int pass = 0; pass < 2; ++pass) {
    double suu = 0, suz = 0, sz = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double du = positions_m[i] - cu;
      const double dz = heights_m[i] - line.HeightAt(positions_m[i]);
      suu += du * du;
      suz += du * dz;
      sz += dz;
    }
    line.slope += suz / suu;
    line.centre_z += sz * inv_n;
  }
  return line;
}

Result<HeightPlane> FitHeightPlane(PointsView points) {
  const std::size_t n = points.size();
  if (n < 3) {
    return InvalidArgument("height plane fit needs at least 3 points (got " + std::to_string(n) +
                           ")");
  }
  CLAWPLAN_RETURN_IF_ERROR(CheckFinite(points));
  HeightPlane plane;
  plane.centre = Centroid(points);
  const double cx = plane.centre.x(), cy = plane.centre.y();
  XyMoments m;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = points.x(i) - cx, dy = points.y(i) - cy;
    m.sxx += dx * dx;
    m.sxy += dx * dy;
    m.syy += dy * dy;
  }
  // Eigenvalues of the 2x2 xy scatter matrix, closed form.
  const double half_trace = 0.5 * (m.sxx + m.syy);
  const double half_diff = 0.5 * (m.sxx - m.syy);
  const double radius = std::hypot(half_diff, m.sxy);
  const double lambda_max = half_trace + radius;
  // det / lambda_max is the accurate way to get the small eigenvalue.
  const double det = m.sxx * m.syy - m.sxy * m.sxy;
  const double lambda_min = lambda_max > 0 ? det / lambda_max : 0.0;
  if (!(lambda_max > 0) || !(lambda_min > kDegenerateVarianceRatio * lambda_max)) {
    return InvalidArgument("height plane fit: the x,y of the " + std::to_string(n) +
                           " points are collinear or coincident (xy variance ratio " +
                           NumberText(lambda_max > 0 ? lambda_min / lambda_max : 0.0) +
                           " <= 1e-12); heights over a line define no plane (use FitPlane for "
                           "a vertical strip)");
  }
  const double inv_n = 1.0 / static_cast<double>(n);
  // Fit, then refine once on the residuals of the first fit.
  for (int pass = 0; pass < 2; ++pass) {
    double sxz = 0, syz = 0, sz = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = points.x(i) - cx, dy = points.y(i) - cy;
      const double dz = points.z(i) - plane.HeightAt(points.x(i), points.y(i));
      sxz += dx * dz;
      syz += dy * dz;
      sz += dz;
    }
    plane.slope_x += (m.syy * sxz - m.sxy * syz) / det;
    plane.slope_y += (m.sxx * syz - m.sxy * sxz) / det;
    plane.centre.z() += sz * inv_n;
  }
  return plane;
}

Result<PlaneFit> FitPlane(PointsView points) {
  const std::size_t n = points.size();
  if (n < 3) {
    return InvalidArgument("plane fit needs at least 3 points (got " + std::to_string(n) + ")");
  }
  CLAWPLAN_RETURN_IF_ERROR(CheckFinite(points));
  PlaneFit fit;
  fit.centroid = Centroid(points);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = points[i] - fit.centroid;
    cov.noalias() += d * d.transpose();
  }
  cov /= static_cast<double>(n);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  if (solver.info() != Eigen::Success) {
    return Internal("plane fit: eigen decomposition of the covariance failed");
  }
  const Eigen::Vector3d ev = solver.eigenvalues().cwiseMax(0.0);  // ascending
  if (!(ev[2] > 0)) {
    return InvalidArgument("plane fit: all " + std::to_string(n) + " points coincide");
  }
  if (!(ev[1] > kDegenerateVarianceRatio * ev[2])) {
    return InvalidArgument(
        "plane fit: the " + std::to_string(n) + " points are collinear (variance ratio " +
        std::to_string(ev[1] / ev[2]) + " <= 1e-12); a line lies in many planes");
  }
  Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();
  const bool flip = normal.z() < 0 ||
                    (normal.z() == 0 && (normal.y() < 0 || (normal.y() == 0 && normal.x() < 0)));
  if (flip) normal = -normal;
  fit.normal = normal;
  fit.eigenvalues = ev;
  // Directly from the distances: ev[0] only has an absolute accuracy of
  // ~1e-16 * ev[2].
  double sum_sq = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (points[i] - fit.centroid).dot(normal);
    sum_sq += d * d;
  }
  fit.rms_distance_m = std::sqrt(sum_sq / static_cast<double>(n));
  return fit;
}

}  // namespace clawplan
