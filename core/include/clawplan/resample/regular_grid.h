// Recognising an organized patch whose x, y form a regular grid.
//
// A height map (gridded profilometer, a DEM, the output of Resample) stores
// point (col, row) at origin + col * col_step + row * row_step in x, y with z
// as the height. Such a patch can be interpolated bicubically in index space
// (core/resample/bicubic.h). The grid may be rotated or sheared (it stays
// regular after a rotation about z), but must be regular to within a small
// tolerance: organized clouds from structured-light or ToF cameras are
// organized by pixel, not by x, y, and their x, y wander by a fraction of the
// spacing. Those are not regular grids here and are resampled as scattered
// data.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "clawplan/point_patch.h"

namespace clawplan {

struct RegularGrid {
  std::size_t width = 0;   // columns
  std::size_t height = 0;  // rows
  // x, y of node (0, 0) and the x, y steps from column c to c + 1 and from
  // row r to r + 1, metres, patch coordinates (least-squares fit over all
  // nodes).
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  Eigen::Vector2d col_step = Eigen::Vector2d::Zero();
  Eigen::Vector2d row_step = Eigen::Vector2d::Zero();
  // Largest x, y distance of a point from its nominal node, metres.
  double max_deviation_m = 0.0;
};

// Default for DetectRegularGrid's tolerance: deviations up to 1e-4 of the
// grid step are rounding of the stored coordinates (e.g. a text file with 6
// decimals), not irregularity.
inline constexpr double kDefaultGridTolerance = 1e-4;

// Returns the grid when `patch` is organized, at least 2 x 2, all its
// coordinates are finite, the fitted steps are non-zero and not nearly
// parallel (the angle between them is at least ~0.6 degrees: sine >= 0.01),
// and every point lies within `relative_tolerance` times the shorter step of
// its nominal node. Otherwise returns nullopt and, when `why_not` is given,
// stores a one-line reason there (e.g. "point 17 is 0.03 steps off the
// grid"). Never fails otherwise; O(size).
std::optional<RegularGrid> DetectRegularGrid(const PointPatch& patch, double relative_tolerance,
                                             std::string* why_not = nullptr);

// The same test on `points` taken as a `width` x `height` grid, row-major
// (point (col, row) is points[row * width + col]), whatever shape their
// patch declares; rejected ("N points do not fill a W x H grid") when width
// or height is 0 or width * height differs from points.size(). Never fails
// otherwise; O(size).
std::optional<RegularGrid> DetectRegularGrid(const std::vector<Eigen::Vector3d>& points,
                                             std::size_t width, std::size_t height,
                                             double relative_tolerance,
                                             std::string* why_not = nullptr);

}  // namespace clawplan
