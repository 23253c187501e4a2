// OccupancyGrid: the occupancy footprint of the boundary rule
// (docs/geometry.md, "Footprints"), which catches holes and ragged edges
// of a scan that the bounding box cannot see.
//
// The plane is cut into square cells of side c anchored at the cloud's
// (x_min, y_min): point p lies in cell (floor((p_x - x_min) / c),
// floor((p_y - y_min) / c)). A cell holding at least one point is
// occupied; every other cell of the unbounded lattice is empty. A contact
// whose centre o has an empty cell closer than r(1 - tau) (the cell's
// closest point, so a ball that exactly touches an empty cell is kept) is a
// boundary contact, in addition to what the rectangle rule says.
#pragma once

#include <cstddef>
#include <vector>

#include "clawplan/points_view.h"
#include "clawplan/status.h"

namespace clawplan {

// Most cells a grid may have over the cloud's bounding box (8 MiB of bits).
inline constexpr std::size_t kMaxOccupancyCells = std::size_t{1} << 26;

class OccupancyGrid {
 public:
  // The grid of `points` (x and y as stored) with cells of side `cell_m`
  // metres. INVALID_ARGUMENT when cell_m is not finite and > 0, when there
  // are no points, or when the bounding box needs more than
  // kMaxOccupancyCells cells (the message gives the count and the cell).
  static Result<OccupancyGrid> Build(PointsView points, double cell_m);

  // A grid with no occupied cell (everything is near an empty cell).
  OccupancyGrid() = default;

  double cell_m() const { return cell_; }
  std::size_t cells_x() const { return nx_; }
  std::size_t cells_y() const { return ny_; }
  std::size_t occupied_cells() const { return occupied_count_; }

  // True iff some empty cell has a closest point at distance < `radius`
  // (metres, > 0) from (x, y).
  bool NearEmptyCell(double x, double y, double radius) const;

  // The lattice: cell (i, j) spans [x_min + i c, x_min + (i + 1) c) x
  // [y_min + j c, ...); CellOccupied is false outside [0, cells_x) x [0,
  // cells_y).
  double x_min() const { return x_min_; }
  double y_min() const { return y_min_; }
  bool CellOccupied(std::size_t i, std::size_t j) const {
    return i < nx_ && j < ny_ && occupied_[j * nx_ + i];
  }

 private:
  bool Occupied(double i, double j) const;  // false outside the grid

  double x_min_ = 0, y_min_ = 0, cell_ = 0;
  std::size_t nx_ = 0, ny_ = 0, occupied_count_ = 0;
  std::vector<bool> occupied_;  // row-major, j * nx_ + i
};

}  // namespace clawplan
