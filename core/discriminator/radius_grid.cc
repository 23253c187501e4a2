#include "discriminator/radius_grid.h"

#include <algorithm>
#include <cmath>

namespace clawplan {

RadiusGrid::RadiusGrid(PointsView points, double min_cell_size) {
  const std::size_t n = points.size();
  if (n == 0) {
    offsets_.assign(2, 0);
    return;
  }
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (std::size_t i = 1; i < n; ++i) {
    const Eigen::Vector3d p = points[i];
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  min_ = lo;
  const Eigen::Vector3d extent = hi - lo;
  // Cap the cell count near 4 per point (plus a floor for tiny clouds):
  // scattered outliers would otherwise blow a dense grid up.
  const double max_cells = 4.0 * static_cast<double>(n) + 1024.0;
  cell_ = min_cell_size;
  for (;;) {
    const double cells = (std::floor(extent.x() / cell_) + 1) *
                         (std::floor(extent.y() / cell_) + 1) *
                         (std::floor(extent.z() / cell_) + 1);
    if (cells <= max_cells) break;
    cell_ *= 1.25;
  }
  inv_cell_ = 1.0 / cell_;
  nx_ = static_cast<int>(std::floor(extent.x() * inv_cell_)) + 1;
  ny_ = static_cast<int>(std::floor(extent.y() * inv_cell_)) + 1;
  nz_ = static_cast<int>(std::floor(extent.z() * inv_cell_)) + 1;

  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_ * nz_;
  std::vector<std::uint32_t> cell_of(n);
  offsets_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = points[i];
    const std::size_t c =
        (static_cast<std::size_t>(CellY(p.y())) * nx_ + CellX(p.x())) * nz_ + CellZ(p.z());
    cell_of[i] = static_cast<std::uint32_t>(c);
    ++offsets_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) offsets_[c + 1] += offsets_[c];
  indices_.resize(n);
  xyz_.resize(3 * n);
  std::vector<std::uint32_t> cursor(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = cursor[cell_of[i]]++;
    indices_[k] = static_cast<std::uint32_t>(i);
    xyz_[3 * k] = points.x(i);
    xyz_[3 * k + 1] = points.y(i);
    xyz_[3 * k + 2] = points.z(i);
  }
}

}  // namespace clawplan
