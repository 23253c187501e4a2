// Wall frame: the coordinate frame every later stage works in.
//
// Contract (docs/geometry.md "Frames and units"): x and y lie in the wall plane,
// y points up the wall (against gravity), z points out of the wall towards
// the robot; heights of the rough surface are z. A scanner reports points in
// its own frame, so the wall frame is estimated from the scan itself: the
// least-squares plane through the points gives z, the caller's "up" vector
// projected onto that plane gives y, and x = y x z makes it right-handed.
//
// Typical use:
//   Result<WallFrame> frame = EstimateWallFrame(patch, {.up = gravity_up});
//   if (!frame.ok()) return frame.status();
//   CLAWPLAN_RETURN_IF_ERROR(ApplyWallFrame(*frame, patch));
#pragma once

#include <cstddef>

#include <Eigen/Core>

#include "clawplan/point_patch.h"
#include "clawplan/status.h"

namespace clawplan {

struct WallFrameOptions {
  // The direction against gravity, in the input's coordinates. Need not be
  // unit length; must be finite, non-zero and not parallel to the wall's
  // normal (a floor or a ceiling has no "up the wall").
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  // Which side of the wall the robot is on, in the input's coordinates. The
  // fitted normal is a line; z is the orientation of it with z . outward > 0.
  // The default, the input's +z, fits a scanner that reports heights as +z
  // (most height-map scanners and the project's sample data). Must be finite,
  // non-zero and not lie in the wall plane.
  Eigen::Vector3d outward = Eigen::Vector3d::UnitZ();
};

// A rigid frame: p_wall = rotation * (p_abs - origin), where p_abs is an
// absolute input position (PointPatch::origin + point).
struct WallFrame {
  // Rows are the unit x, y, z axes of the wall frame in input coordinates;
  // orthonormal with determinant +1.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  // Centroid of the input points, absolute input coordinates, metres. It
  // lies on the fitted plane.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  // RMS and maximum absolute signed distance of the points from the fitted
  // plane, metres (for a rough wall: its Sq and max(Sp, Sv) about the mean
  // plane).
  double rms_residual_m = 0.0;
  double max_abs_residual_m = 0.0;
  // Variances of the points along the frame's x, y, z axes (the eigenvalues
  // of the covariance), m^2. variances_m2.z() == rms_residual_m^2 up to
  // rounding. A z variance close to the y variance means the plane, and so
  // the normal, is poorly determined (a tube, a blob).
  Eigen::Vector3d variances_m2 = Eigen::Vector3d::Zero();
  std::size_t point_count = 0;

  Eigen::Vector3d x_axis() const { return rotation.row(0).transpose(); }
  Eigen::Vector3d y_axis() const { return rotation.row(1).transpose(); }
  Eigen::Vector3d z_axis() const { return rotation.row(2).transpose(); }
};

// Fits the least-squares plane through `patch` (centroid and the covariance's
// eigenvector of the smallest eigenvalue as normal) and builds the wall frame
// from it and `options` as described at the top of this file. Only the points
// are used; the grid shape of an organized patch plays no role.
//
// Errors (INVALID_ARGUMENT): fewer than 3 points; a non-finite coordinate
// (the message gives the point index); all points coincident or collinear
// (the spread across the line is below 1e-9 of the spread along it);
// `up` or `outward` zero or non-finite; `up` within 1e-6 rad of the normal;
// `outward` within 1e-6 rad of the wall plane.
Result<WallFrame> EstimateWallFrame(const PointPatch& patch, const WallFrameOptions& options = {});

// Re-expresses every point of `patch` in the wall frame: afterwards the
// points are relative to the frame's origin (the fitted plane's centroid),
// so a point's z is its height above the fitted plane, and
// patch.origin = frame.rotation * frame.origin. Hence, for every point,
// new origin + new point == rotation * (old origin + old point) up to
// rounding: absolute positions are rotated, never shifted, and the map is
// inverted by p_abs_in = rotation^T * (origin + point). Point order, width
// and height are unchanged (an organized cloud stays organized; its x, y
// are in general no longer a regular axis-aligned grid).
//
// Errors (INVALID_ARGUMENT, `patch` left unchanged): a rotation that is not
// finite, orthonormal to 1e-9 and right-handed; a non-finite origin. An
// empty patch is OK and only its origin changes.
Status ApplyWallFrame(const WallFrame& frame, PointPatch& patch);

}  // namespace clawplan
