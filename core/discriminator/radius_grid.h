// RadiusGrid: a uniform 3D grid of cubic cells over a point set, for
// fixed-radius queries: "every point within distance D of p", D <= the
// cell size.
//
// Cells are stored in compressed rows (CSR): one offset per cell and the
// point indices of all cells in one array, each cell's indices increasing.
// The grid is immutable after construction and safe to query from many
// threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "clawplan/points_view.h"

namespace clawplan {

class RadiusGrid {
 public:
  // Builds the grid with cells of at least `min_cell_size` (metres, > 0).
  // When the bounding box would need more than about 4 cells per point the
  // cells are enlarged, which keeps memory linear and queries correct
  // (just slower). Points must be finite.
  RadiusGrid(PointsView points, double min_cell_size);

  double cell_size() const { return cell_; }

  // Calls visit(j, q) for every point j whose cell is within one cell of
  // the cell containing `p` in x, y and z, q pointing at its x, y, z (a copy
  // kept in cell order, so the scan reads memory in sequence): a superset of
  // the points within cell_size() of p. Order: by cell, then by index.
  template <typename Visit>
  void ForEachCandidate(const Eigen::Vector3d& p, Visit&& visit) const {
    const int cx = CellX(p.x()), cy = CellY(p.y()), cz = CellZ(p.z());
    const int x0 = cx > 0 ? cx - 1 : 0, x1 = cx + 1 < nx_ ? cx + 1 : nx_ - 1;
    const int y0 = cy > 0 ? cy - 1 : 0, y1 = cy + 1 < ny_ ? cy + 1 : ny_ - 1;
    const int z0 = cz > 0 ? cz - 1 : 0, z1 = cz + 1 < nz_ ? cz + 1 : nz_ - 1;
    for (int y = y0; y <= y1; ++y) {
      // Cells (x0..x1, y, z0..z1) are not contiguous across x; each x is.
      for (int x = x0; x <= x1; ++x) {
        const std::size_t column = (static_cast<std::size_t>(y) * nx_ + x) * nz_;
        const std::uint32_t begin = offsets_[column + z0];
        const std::uint32_t end = offsets_[column + z1 + 1];
        for (std::uint32_t k = begin; k < end; ++k) visit(indices_[k], &xyz_[3 * k]);
      }
    }
  }

  // Calls visit(j) for every point j in cells that overlap the vertical
  // prism |p_xy - centre_xy| <= radius, z >= z_min.
  // A superset of the points in that prism.
  template <typename Visit>
  void ForEachInColumnAbove(const Eigen::Vector3d& centre, double radius, double z_min,
                            Visit&& visit) const {
    const int x0 = CellX(centre.x() - radius), x1 = CellX(centre.x() + radius);
    const int y0 = CellY(centre.y() - radius), y1 = CellY(centre.y() + radius);
    const int z0 = CellZ(z_min);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const std::size_t column = (static_cast<std::size_t>(y) * nx_ + x) * nz_;
        const std::uint32_t begin = offsets_[column + z0];
        const std::uint32_t end = offsets_[column + nz_];
        for (std::uint32_t k = begin; k < end; ++k) visit(indices_[k]);
      }
    }
  }

 private:
  int Clamp(long v, int n) const { return v < 0 ? 0 : (v >= n ? n - 1 : static_cast<int>(v)); }
  int CellX(double x) const {
    return Clamp(static_cast<long>(std::floor((x - min_.x()) * inv_cell_)), nx_);
  }
  int CellY(double y) const {
    return Clamp(static_cast<long>(std::floor((y - min_.y()) * inv_cell_)), ny_);
  }
  int CellZ(double z) const {
    return Clamp(static_cast<long>(std::floor((z - min_.z()) * inv_cell_)), nz_);
  }

  Eigen::Vector3d min_ = Eigen::Vector3d::Zero();
  double cell_ = 1;
  double inv_cell_ = 1;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::uint32_t> offsets_;  // nx*ny*nz + 1, cell order (y, x, z)
  std::vector<std::uint32_t> indices_;  // point indices grouped by cell
  std::vector<double> xyz_;             // their coordinates, same order
};

}  // namespace clawplan
