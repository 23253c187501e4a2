#include "clawplan/multiscale/band_coverage.h"

#include <cmath>
#include <cstdint>

namespace clawplan {

BandCoverage::BandCoverage(const OccupancyGrid& grid, double band_m) : grid_(&grid), band_(band_m) {
  const std::size_t nx = grid.cells_x(), ny = grid.cells_y();
  if (nx == 0 || ny == 0) return;
  const double k_d = std::ceil(band_m / grid.cell_m());
  // A reach as wide as the grid leaves no interior cell.
  if (!(k_d < static_cast<double>(std::max(nx, ny)))) {
    interior_.assign(nx * ny, 0);
    return;
  }
  const std::size_t k = static_cast<std::size_t>(k_d);
  // Summed-area table of empty cells.
  std::vector<std::uint32_t> sat((nx + 1) * (ny + 1), 0);
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      sat[(j + 1) * (nx + 1) + i + 1] = sat[j * (nx + 1) + i + 1] + sat[(j + 1) * (nx + 1) + i] -
                                        sat[j * (nx + 1) + i] + (grid.CellOccupied(i, j) ? 0 : 1);
    }
  }
  interior_.assign(nx * ny, 0);
  for (std::size_t j = k; j + k < ny; ++j) {
    for (std::size_t i = k; i + k < nx; ++i) {
      const std::size_t i0 = i - k, i1 = i + k + 1, j0 = j - k, j1 = j + k + 1;
      const std::uint32_t empty = sat[j1 * (nx + 1) + i1] - sat[j0 * (nx + 1) + i1] -
                                  sat[j1 * (nx + 1) + i0] + sat[j0 * (nx + 1) + i0];
      interior_[j * nx + i] = empty == 0 ? 1 : 0;
    }
  }
}

bool BandCoverage::Covered(double x, double y) const {
  if (grid_ == nullptr) return false;
  const double u = (x - grid_->x_min()) / grid_->cell_m();
  const double v = (y - grid_->y_min()) / grid_->cell_m();
  if (u >= 0 && v >= 0 && u < static_cast<double>(grid_->cells_x()) &&
      v < static_cast<double>(grid_->cells_y())) {
    const std::size_t i = static_cast<std::size_t>(u), j = static_cast<std::size_t>(v);
    if (interior_[j * grid_->cells_x() + i]) return true;
  }
  return !grid_->NearEmptyCell(x, y, band_);
}

}  // namespace clawplan
