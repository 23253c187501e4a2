// NeighbourGrid: k-nearest-neighbour queries in x, y over a point set.
//
// A uniform grid of square cells over the points' x, y bounding box, sized
// for a few points per cell, with the points copied in cell order (x, y, z
// side by side) so a query reads contiguous memory. Queries visit square
// rings of cells around the query's cell and stop as soon as the k-th
// candidate is provably nearer than every unvisited cell. Distances are in
// x, y only (heights play no role). Good for the data the project sees
// (scans with roughly uniform density); strongly clustered data still gives
// exact answers, only slower.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace clawplan {

class NeighbourGrid {
 public:
  struct Neighbour {
    std::uint32_t index;  // into the points given to the constructor
    double d2;            // squared x, y distance to the query, m^2
    double x, y, z;       // the point, copied
  };

  // Builds the grid over `points`, aiming at `points_per_cell` points per
  // cell on average over the bounding box. Preconditions: all coordinates
  // finite, fewer than 2^32 points, points_per_cell > 0. O(n) time and
  // memory; never fails. An empty set gives a grid whose queries find
  // nothing.
  explicit NeighbourGrid(const std::vector<Eigen::Vector3d>& points, double points_per_cell = 4.0);

  // Finds the min(k, size()) points nearest to (x, y) in x, y and writes
  // them to out[0..count) sorted by increasing distance (ties in any
  // order); returns count. `out` must have room for k entries.
  // When the nearest point is farther than `max_nearest` (metres; pass
  // +infinity for no limit) returns 0 instead, and gives up early: a query
  // far from the data costs only the cells within max_nearest.
  // Thread-safe; allocates only when k > 72.
  std::size_t Nearest(double x, double y, std::size_t k, double max_nearest, Neighbour* out) const;

  std::size_t size() const { return xyz_.size() / 3; }
  double cell_size() const { return cell_; }

 private:
  double x0_ = 0.0, y0_ = 0.0;  // lower-left corner of cell (0, 0)
  double cell_ = 1.0;           // cell edge, metres
  double inv_cell_ = 1.0;
  std::ptrdiff_t nx_ = 1, ny_ = 1;  // cells per axis
  // cell c = j * nx + i holds sorted points [start_[c], start_[c + 1]).
  std::vector<std::uint32_t> start_;
  std::vector<double> xyz_;           // 3 doubles per point, cell order
  std::vector<std::uint32_t> index_;  // original index per sorted point
};

}  // namespace clawplan
