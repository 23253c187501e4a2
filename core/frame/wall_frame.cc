#include "clawplan/frame/wall_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Eigenvalues>

namespace clawplan {
namespace {

// Angles below this (radians) count as parallel for the up and outward
// hints: the frame would be decided by rounding noise.
constexpr double kMinHintSine = 1e-6;
// Points whose spread across their principal line is below this fraction of
// the spread along it are collinear: no plane is defined.
constexpr double kCollinearRatio = 1e-9;

std::string VecToString(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", v.x(), v.y(), v.z());
  return buf;
}

Status CheckDirection(const Eigen::Vector3d& v, const char* name) {
  if (!v.allFinite() || v.squaredNorm() == 0.0 || !std::isfinite(v.norm())) {
    return InvalidArgument(std::string("wall frame: ") + name +
                           " must be a finite non-zero vector (got " + VecToString(v) + ")");
  }
  return Status::Ok();
}

}  // namespace

Result<WallFrame> EstimateWallFrame(const PointPatch& patch, const WallFrameOptions& options) {
  CLAWPLAN_RETURN_IF_ERROR(CheckDirection(options.up, "up"));
  CLAWPLAN_RETURN_IF_ERROR(CheckDirection(options.outward, "outward"));
  const std::size_t n = patch.points.size();
  if (n < 3) {
    return InvalidArgument("wall frame: need at least 3 points to fit a plane (got " +
                           std::to_string(n) + ")" +
                           (patch.source.empty() ? "" : " in " + patch.source));
  }
  // Two passes (mean, then centred covariance) in relative coordinates keep
  // the covariance accurate when the patch is far from its origin.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = patch.points[i];
    if (!p.allFinite()) {
      return InvalidArgument("wall frame: point " + std::to_string(i) +
                             " has a non-finite coordinate" +
                             (patch.source.empty() ? "" : " in " + patch.source));
    }
    sum += p;
  }
  const Eigen::Vector3d centroid = sum / static_cast<double>(n);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : patch.points) {
    const Eigen::Vector3d d = p - centroid;
    cov.noalias() += d * d.transpose();
  }
  cov /= static_cast<double>(n);

  // Finite points far apart (near 1e300) overflow the covariance (or its
  // centroid); that is bad input, not the INTERNAL error the failing
  // eigen-decomposition would report.
  if (!cov.allFinite() || !centroid.allFinite()) {
    return InvalidArgument(
        "wall frame: the points' covariance overflows (coordinates too large to fit a plane)" +
        (patch.source.empty() ? std::string() : " in " + patch.source));
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  if (eig.info() != Eigen::Success) {
    return Internal("wall frame: eigen-decomposition of the covariance failed");
  }
  // Ascending eigenvalues: 0 is the normal, 2 the longest in-plane spread.
  const Eigen::Vector3d lambda = eig.eigenvalues().cwiseMax(0.0);
  // Collinearity is measured on the points, not on lambda[1]: the solver's
  // small eigenvalues carry an absolute error of ~eps * lambda[2], i.e. a
  // spread of ~1e-8 of the extent, far above kCollinearRatio.
  double across_sq = 0.0;
  if (lambda[2] > 0.0) {
    const Eigen::Vector3d axis = eig.eigenvectors().col(2).normalized();
    for (const Eigen::Vector3d& p : patch.points) {
      const Eigen::Vector3d d = p - centroid;
      across_sq += (d - d.dot(axis) * axis).squaredNorm();
    }
    across_sq /= static_cast<double>(n);
  }
  if (!(lambda[2] > 0.0) || !(std::sqrt(across_sq) > kCollinearRatio * std::sqrt(lambda[2]))) {
    return InvalidArgument(std::string("wall frame: the ") + std::to_string(n) + " points are " +
                           (lambda[2] > 0.0 ? "collinear" : "all coincident") +
                           ", no plane is defined" +
                           (patch.source.empty() ? "" : " in " + patch.source));
  }
  Eigen::Vector3d z = eig.eigenvectors().col(0).normalized();

  const Eigen::Vector3d outward = options.outward.normalized();
  const double cos_out = z.dot(outward);
  if (std::abs(cos_out) < kMinHintSine) {
    return InvalidArgument("wall frame: outward " + VecToString(options.outward) +
                           " lies in the wall plane (normal " + VecToString(z) +
                           "), cannot tell the wall's outer side");
  }
  if (cos_out < 0.0) z = -z;

  const Eigen::Vector3d up = options.up.normalized();
  Eigen::Vector3d y = up - up.dot(z) * z;
  const double sin_up = y.norm();
  if (!(sin_up >= kMinHintSine)) {
    return InvalidArgument("wall frame: up " + VecToString(options.up) +
                           " is parallel to the wall normal " + VecToString(z) +
                           " (a floor or ceiling has no up-the-wall direction)");
  }
  y /= sin_up;
  // Re-orthogonalise once: y is orthogonal to z up to rounding only.
  y = (y - y.dot(z) * z).normalized();
  const Eigen::Vector3d x = y.cross(z).normalized();

  WallFrame frame;
  frame.rotation.row(0) = x.transpose();
  frame.rotation.row(1) = y.transpose();
  frame.rotation.row(2) = z.transpose();
  frame.origin = patch.origin + centroid;
  frame.point_count = n;

  double sum_sq = 0.0;
  double max_abs = 0.0;
  Eigen::Vector3d var = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : patch.points) {
    const Eigen::Vector3d q = frame.rotation * (p - centroid);
    var += q.cwiseProduct(q);
    sum_sq += q.z() * q.z();
    max_abs = std::max(max_abs, std::abs(q.z()));
  }
  frame.variances_m2 = var / static_cast<double>(n);
  frame.rms_residual_m = std::sqrt(sum_sq / static_cast<double>(n));
  frame.max_abs_residual_m = max_abs;
  return frame;
}

Status ApplyWallFrame(const WallFrame& frame, PointPatch& patch) {
  const Eigen::Matrix3d& r = frame.rotation;
  if (!r.allFinite() ||
      !(((r * r.transpose()) - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-9) ||
      !(r.determinant() > 0.0)) {
    return InvalidArgument("wall frame: rotation must be finite, orthonormal and right-handed");
  }
  if (!frame.origin.allFinite()) {
    return InvalidArgument("wall frame: origin must be finite (got " + VecToString(frame.origin) +
                           ")");
  }
  // One shift for all points, computed once: relative coordinates stay small.
  const Eigen::Vector3d shift = patch.origin - frame.origin;
  for (Eigen::Vector3d& p : patch.points) p = r * (p + shift);
  patch.origin = r * frame.origin;
  return Status::Ok();
}

}  // namespace clawplan
