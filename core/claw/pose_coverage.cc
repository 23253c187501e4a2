#include "claw/pose_coverage.h"

namespace clawplan {

PoseCoverage::PoseCoverage(PointsView points, double cell, double margin) {
  if (points.empty()) return;
  x0_ = x1_ = points.x(0);
  y0_ = y1_ = points.y(0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    x0_ = std::min(x0_, points.x(i));
    x1_ = std::max(x1_, points.x(i));
    y0_ = std::min(y0_, points.y(i));
    y1_ = std::max(y1_, points.y(i));
  }
  const double area = (x1_ - x0_) * (y1_ - y0_);
  if (!(area > 0)) return;
  cell_ = cell > 0 ? cell : 2 * std::sqrt(area / static_cast<double>(points.size()));
  // Keep the grid bounded (at most ~2^24 cells): coarser cells only
  // make the test more permissive near holes.
  while (((x1_ - x0_) / cell_ + 1) * ((y1_ - y0_) / cell_ + 1) > double(1 << 24)) cell_ *= 2;
  nx_ = static_cast<std::size_t>((x1_ - x0_) / cell_) + 1;
  ny_ = static_cast<std::size_t>((y1_ - y0_) / cell_) + 1;
  occupied_.assign(nx_ * ny_, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    occupied_[Cell(points.x(i), points.y(i))] = 1;
  }
  // Summed-area table of empty cells, for the whole-claw fast path.
  empty_sum_.assign((nx_ + 1) * (ny_ + 1), 0);
  for (std::size_t j = 0; j < ny_; ++j) {
    for (std::size_t i = 0; i < nx_; ++i) {
      empty_sum_[(j + 1) * (nx_ + 1) + i + 1] =
          (occupied_[j * nx_ + i] ? 0 : 1) + empty_sum_[j * (nx_ + 1) + i + 1] +
          empty_sum_[(j + 1) * (nx_ + 1) + i] - empty_sum_[j * (nx_ + 1) + i];
    }
  }
  ix0_ = x0_ + margin;
  ix1_ = x1_ - margin;
  iy0_ = y0_ + margin;
  iy1_ = y1_ - margin;
  valid_ = true;
}

}  // namespace clawplan
