#include "clawplan/discriminator/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "clawplan/number_text.h"

namespace clawplan {

Result<OccupancyGrid> OccupancyGrid::Build(PointsView points, double cell_m) {
  if (!(std::isfinite(cell_m) && cell_m > 0)) {
    return InvalidArgument("occupancy_cell_m must be finite and > 0 (got " + NumberText(cell_m) +
                           ")");
  }
  if (points.size() == 0) return InvalidArgument("occupancy grid: no points");
  OccupancyGrid g;
  g.cell_ = cell_m;
  g.x_min_ = points[0].x();
  g.y_min_ = points[0].y();
  double x_max = g.x_min_, y_max = g.y_min_;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector3d p = points[k];
    g.x_min_ = std::min(g.x_min_, p.x());
    g.y_min_ = std::min(g.y_min_, p.y());
    x_max = std::max(x_max, p.x());
    y_max = std::max(y_max, p.y());
  }
  // Cell counts in double first: a tiny cell over a large cloud must be
  // refused, not overflow.
  const double cx = std::floor((x_max - g.x_min_) / cell_m) + 1;
  const double cy = std::floor((y_max - g.y_min_) / cell_m) + 1;
  if (!(cx * cy <= static_cast<double>(kMaxOccupancyCells))) {
    return InvalidArgument("occupancy_cell_m " + NumberText(cell_m) + " m gives " +
                           NumberTextDigits(cx * cy, 3) + " cells over the scan (at most " +
                           std::to_string(kMaxOccupancyCells) + "): use a larger cell");
  }
  g.nx_ = static_cast<std::size_t>(cx);
  g.ny_ = static_cast<std::size_t>(cy);
  g.occupied_.assign(g.nx_ * g.ny_, false);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector3d p = points[k];
    const auto i = static_cast<std::size_t>(std::floor((p.x() - g.x_min_) / cell_m));
    const auto j = static_cast<std::size_t>(std::floor((p.y() - g.y_min_) / cell_m));
    const std::size_t at = std::min(j, g.ny_ - 1) * g.nx_ + std::min(i, g.nx_ - 1);
    if (!g.occupied_[at]) {
      g.occupied_[at] = true;
      ++g.occupied_count_;
    }
  }
  return g;
}

bool OccupancyGrid::Occupied(double i, double j) const {
  if (!(i >= 0 && j >= 0 && i < static_cast<double>(nx_) && j < static_cast<double>(ny_))) {
    return false;
  }
  return occupied_[static_cast<std::size_t>(j) * nx_ + static_cast<std::size_t>(i)];
}

// The cell indices along one axis that can hold the nearest empty cell to
// `v` within `radius`: every index of the grid in range, plus, on each side
// where the range leaves the grid, the outside index nearest to `v`: v's
// own cell when it is outside, else the first one past the edge (all
// outside cells are empty, and the nearest one dominates). One cell to
// spare on each side against rounding; the distance test decides. Indices
// stay doubles: a far-away query must not overflow an integer.
namespace {
std::vector<double> CandidateCells(double v, double radius, double lo, double cell, std::size_t n) {
  const double first = std::floor((v - radius - lo) / cell) - 1;
  const double last = std::floor((v + radius - lo) / cell) + 1;
  const double top = static_cast<double>(n) - 1;
  const double own = std::floor((v - lo) / cell);  // the cell holding v
  std::vector<double> out;
  if (first < 0) out.push_back(std::min(-1.0, own));
  for (double i = std::max(first, 0.0); i <= std::min(last, top); ++i) out.push_back(i);
  if (last > top) out.push_back(std::max(top + 1, own));
  return out;
}
}  // namespace

bool OccupancyGrid::NearEmptyCell(double x, double y, double radius) const {
  const std::vector<double> is = CandidateCells(x, radius, x_min_, cell_, nx_);
  const std::vector<double> js = CandidateCells(y, radius, y_min_, cell_, ny_);
  const double radius2 = radius * radius;
  for (double j : js) {
    const double y0 = y_min_ + j * cell_, y1 = y_min_ + (j + 1) * cell_;
    const double dy = std::max({0.0, y0 - y, y - y1});
    for (double i : is) {
      if (Occupied(i, j)) continue;
      const double x0 = x_min_ + i * cell_, x1 = x_min_ + (i + 1) * cell_;
      const double dx = std::max({0.0, x0 - x, x - x1});
      if (dx * dx + dy * dy < radius2) return true;
    }
  }
  return false;
}

}  // namespace clawplan
