// PointPatch: a scanned patch of wall, the unit of work of the whole project.
//
// Coordinates are double precision metres relative to `origin`, so that
// 10 µm hook radii keep their precision even when the scanner reports
// coordinates of 0.1 m or more. The absolute position of point i is
// origin + points[i]. An organized (gridded) cloud keeps its grid shape:
// point (col, row) is points[row * width + col].
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace clawplan {

struct PointPatch {
  std::vector<Eigen::Vector3d> points;               // metres, relative to origin
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // metres
  // Grid shape of an organized cloud; both 0 for an unorganized one.
  std::size_t width = 0;
  std::size_t height = 0;
  // Where the patch came from (file name), used in messages.
  std::string source;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool organized() const { return width > 0 && height > 0 && width * height == points.size(); }
};

// Moves the patch's local origin to the centre of its bounding box, rounded
// to a multiple of 2^-10 m (~1 mm), so that the shift itself is a short
// binary number. The absolute positions are unchanged (up to rounding of the
// subtraction, which is exact when coordinates share the binary exponent of
// the shift). Returns the shift applied (added to origin).
Eigen::Vector3d CentreOrigin(PointPatch& patch);

// Axis-aligned bounding box of the patch's points (relative coordinates).
struct BoundingBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};
BoundingBox ComputeBoundingBox(const std::vector<Eigen::Vector3d>& points);

}  // namespace clawplan
