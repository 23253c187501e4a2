// Coverage test of the pose planner (pose_planner.h, step 3): whether a
// hook's path lies inside the scanned area.
//
// The scanned area is the points' x-y bounding box shrunk by a margin (the
// hook tip radius: the discriminator's boundary rule) and, inside it, the
// occupied cells of an x-y occupancy grid of the points, so that holes and
// the empty corners of a rotated scan do not count.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "clawplan/points_view.h"

namespace clawplan {

class PoseCoverage {
 public:
  // Occupancy of `points` in cells of side `cell` (0: twice the mean point
  // spacing sqrt(bounding-box area / points); coarsened so that the grid has
  // at most ~2^24 cells), the box shrunk by `margin`. With no points, or
  // points of zero x-y area, nothing is covered.
  PoseCoverage(PointsView points, double cell, double margin);

  // Every sample of the segment a -> b (spacing <= half a cell, ends
  // included) inside the shrunk box and in an occupied cell.
  bool Segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    if (!valid_) return false;
    const double len = (b - a).norm();
    // A segment longer than the box's diagonal cannot lie inside it; NaN
    // (hooks at overflowing positions: 10,000 hooks 1e308 m apart) cannot
    // either. Returning early also keeps n in int's range: converting a
    // huge or NaN count to int would be undefined behaviour.
    if (!(len <= std::hypot(ix1_ - ix0_, iy1_ - iy0_))) return false;
    const int n = static_cast<int>(std::ceil(len / (0.5 * cell_))) + 1;
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d q = a + (b - a) * (static_cast<double>(k) / n);
      if (!(q.x() >= ix0_ && q.x() <= ix1_ && q.y() >= iy0_ && q.y() <= iy1_)) return false;
      if (!occupied_[Cell(q.x(), q.y())]) return false;
    }
    return true;
  }

  // True when the square of half-side `half` around c lies inside the
  // shrunk box and every cell it touches is occupied: then Segment() is
  // true for every segment inside the square (a sufficient condition only).
  bool Square(const Eigen::Vector2d& c, double half) const {
    if (!valid_) return false;
    if (!(c.x() - half >= ix0_ && c.x() + half <= ix1_ && c.y() - half >= iy0_ &&
          c.y() + half <= iy1_)) {
      return false;
    }
    const std::size_t a = Cell(c.x() - half, c.y() - half), b = Cell(c.x() + half, c.y() + half);
    const std::size_t i0 = a % nx_, j0 = a / nx_, i1 = b % nx_ + 1, j1 = b / nx_ + 1;
    const std::size_t w = nx_ + 1;
    return empty_sum_[j1 * w + i1] - empty_sum_[j0 * w + i1] - empty_sum_[j1 * w + i0] +
               empty_sum_[j0 * w + i0] ==
           0;
  }

  // The occupancy cell used (metres; after any coarsening), 1 when invalid.
  double cell() const { return cell_; }
  bool valid() const { return valid_; }

  // The points' x-y bounding box (not shrunk); all 0 without points.
  double x0() const { return x0_; }
  double x1() const { return x1_; }
  double y0() const { return y0_; }
  double y1() const { return y1_; }

 private:
  std::size_t Cell(double x, double y) const {
    const std::size_t i =
        std::min(nx_ - 1, static_cast<std::size_t>(std::max(0.0, (x - x0_) / cell_)));
    const std::size_t j =
        std::min(ny_ - 1, static_cast<std::size_t>(std::max(0.0, (y - y0_) / cell_)));
    return j * nx_ + i;
  }
  bool valid_ = false;
  double x0_ = 0, x1_ = 0, y0_ = 0, y1_ = 0, ix0_ = 0, ix1_ = 0, iy0_ = 0, iy1_ = 0;
  double cell_ = 1;
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> occupied_;
  std::vector<std::int64_t> empty_sum_;  // summed-area table of empty cells
};

}  // namespace clawplan
