// BandCoverage: whether a hook's band (its lateral tolerance plus the 2 r
// halo) lies on a fine patch's data, answered fast.
//
// The answer is exactly !grid.NearEmptyCell(x, y, band) (occupancy_grid.h):
// no empty cell of the patch's occupancy lattice has a point closer than
// `band` to (x, y). Most queries of the planner and the catch model fall
// deep inside a patch, where every cell within reach is occupied; those are
// answered from a precomputed per-cell flag (a cell whose k = ceil(band / c)
// neighbours in every direction are all occupied cannot have an empty cell
// within `band` of any of its points), the others by NearEmptyCell.
#pragma once

#include <cstddef>
#include <vector>

#include "clawplan/discriminator/occupancy_grid.h"

namespace clawplan {

class BandCoverage {
 public:
  BandCoverage() = default;
  // `grid` must outlive this object. band_m > 0.
  BandCoverage(const OccupancyGrid& grid, double band_m);

  // !grid.NearEmptyCell(x, y, band_m).
  bool Covered(double x, double y) const;

  double band_m() const { return band_; }

 private:
  const OccupancyGrid* grid_ = nullptr;
  double band_ = 0;
  std::vector<char> interior_;  // per cell, row-major
};

}  // namespace clawplan
