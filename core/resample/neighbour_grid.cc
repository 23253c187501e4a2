#include "clawplan/resample/neighbour_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace clawplan {

NeighbourGrid::NeighbourGrid(const std::vector<Eigen::Vector3d>& points, double points_per_cell) {
  const std::size_t n = points.size();
  if (n == 0) {
    start_.assign(2, 0);
    return;
  }
  double xmin = points[0].x(), xmax = xmin, ymin = points[0].y(), ymax = ymin;
  for (const Eigen::Vector3d& p : points) {
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  const double w = xmax - xmin, h = ymax - ymin;
  const double target = std::max(1.0, static_cast<double>(n) / points_per_cell);
  double cell = std::sqrt(w * h / target);
  // A strip (or a line, or one spot) is gridded along its long side only.
  if (!(cell > 0.0) || w < cell || h < cell) cell = std::max(w, h) / target;
  if (!(cell > 0.0) || !std::isfinite(cell)) cell = 1.0;
  auto cells_along = [&](double extent) {
    return static_cast<std::ptrdiff_t>(std::floor(extent / cell)) + 1;
  };
  // Never much more cells than points, whatever the shape.
  while (static_cast<double>(cells_along(w)) * static_cast<double>(cells_along(h)) >
         2.0 * target + 16.0) {
    cell *= 1.25;
  }
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  x0_ = xmin;
  y0_ = ymin;
  nx_ = cells_along(w);
  ny_ = cells_along(h);

  auto cell_of = [&](const Eigen::Vector3d& p) {
    const std::ptrdiff_t i = std::clamp<std::ptrdiff_t>(
        static_cast<std::ptrdiff_t>((p.x() - x0_) * inv_cell_), 0, nx_ - 1);
    const std::ptrdiff_t j = std::clamp<std::ptrdiff_t>(
        static_cast<std::ptrdiff_t>((p.y() - y0_) * inv_cell_), 0, ny_ - 1);
    return static_cast<std::size_t>(j * nx_ + i);
  };
  // Counting sort by cell.
  const std::size_t cells = static_cast<std::size_t>(nx_ * ny_);
  start_.assign(cells + 1, 0);
  for (const Eigen::Vector3d& p : points) ++start_[cell_of(p) + 1];
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  xyz_.resize(3 * n);
  index_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t s = fill[cell_of(points[i])]++;
    xyz_[3 * s] = points[i].x();
    xyz_[3 * s + 1] = points[i].y();
    xyz_[3 * s + 2] = points[i].z();
    index_[s] = static_cast<std::uint32_t>(i);
  }
}

std::size_t NeighbourGrid::Nearest(double x, double y, std::size_t k, double max_nearest,
                                   Neighbour* out) const {
  const std::size_t n = size();
  if (n == 0 || k == 0) return 0;
  k = std::min(k, n);
  const double max2 = max_nearest * max_nearest;
  // Quick reject: the query is farther than max_nearest from the grid box.
  {
    const double xe = x0_ + static_cast<double>(nx_) * cell_;
    const double ye = y0_ + static_cast<double>(ny_) * cell_;
    const double dx = std::max({x0_ - x, 0.0, x - xe});
    const double dy = std::max({y0_ - y, 0.0, y - ye});
    if (dx * dx + dy * dy > max2) return 0;
  }
  const std::ptrdiff_t ci = std::clamp<std::ptrdiff_t>(
      static_cast<std::ptrdiff_t>(std::floor((x - x0_) * inv_cell_)), 0, nx_ - 1);
  const std::ptrdiff_t cj = std::clamp<std::ptrdiff_t>(
      static_cast<std::ptrdiff_t>(std::floor((y - y0_) * inv_cell_)), 0, ny_ - 1);

  // Candidates as (squared distance, sorted slot), kept sorted; the
  // neighbours are written out once at the end.
  constexpr std::size_t kStack = 72;
  double cand_d2[kStack];
  std::uint32_t cand_slot[kStack];
  std::vector<double> heap_d2;
  std::vector<std::uint32_t> heap_slot;
  double* d2s = cand_d2;
  std::uint32_t* slots = cand_slot;
  if (k > kStack) {  // large k: the only allocating path
    heap_d2.resize(k);
    heap_slot.resize(k);
    d2s = heap_d2.data();
    slots = heap_slot.data();
  }
  std::size_t count = 0;
  auto scan = [&](std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t s = begin; s < end; ++s) {
      const double dx = xyz_[3 * s] - x, dy = xyz_[3 * s + 1] - y;
      const double d2 = dx * dx + dy * dy;
      std::size_t pos;
      if (count < k) {
        pos = count++;
      } else if (d2 < d2s[k - 1]) {
        pos = k - 1;
      } else {
        continue;
      }
      while (pos > 0 && d2s[pos - 1] > d2) {
        d2s[pos] = d2s[pos - 1];
        slots[pos] = slots[pos - 1];
        --pos;
      }
      d2s[pos] = d2;
      slots[pos] = s;
    }
  };
  auto scan_row = [&](std::ptrdiff_t j, std::ptrdiff_t i_lo, std::ptrdiff_t i_hi) {
    if (j < 0 || j >= ny_) return;
    i_lo = std::max<std::ptrdiff_t>(i_lo, 0);
    i_hi = std::min<std::ptrdiff_t>(i_hi, nx_ - 1);
    if (i_lo > i_hi) return;
    // Cells of one row are adjacent in memory: one contiguous range.
    scan(start_[static_cast<std::size_t>(j * nx_ + i_lo)],
         start_[static_cast<std::size_t>(j * nx_ + i_hi + 1)]);
  };
  // Slack against rounding of the cell boundaries (1e-12 of a cell).
  const double slack = 1e-12 * cell_;
  const double inf = std::numeric_limits<double>::infinity();
  for (std::ptrdiff_t r = 0;; ++r) {
    const std::ptrdiff_t i_lo = ci - r, i_hi = ci + r, j_lo = cj - r, j_hi = cj + r;
    scan_row(j_lo, i_lo, i_hi);
    if (r > 0) {
      scan_row(j_hi, i_lo, i_hi);
      for (std::ptrdiff_t j = std::max<std::ptrdiff_t>(j_lo + 1, 0),
                          j_end = std::min<std::ptrdiff_t>(j_hi - 1, ny_ - 1);
           j <= j_end; ++j) {
        if (i_lo >= 0) scan_row(j, i_lo, i_lo);
        if (i_hi < nx_) scan_row(j, i_hi, i_hi);
      }
    }
    // Distance from (x, y) to the nearest cell not yet visited.
    double bound = inf;
    if (i_lo > 0) bound = std::min(bound, x - (x0_ + static_cast<double>(i_lo) * cell_));
    if (i_hi < nx_ - 1) {
      bound = std::min(bound, x0_ + static_cast<double>(i_hi + 1) * cell_ - x);
    }
    if (j_lo > 0) bound = std::min(bound, y - (y0_ + static_cast<double>(j_lo) * cell_));
    if (j_hi < ny_ - 1) {
      bound = std::min(bound, y0_ + static_cast<double>(j_hi + 1) * cell_ - y);
    }
    if (bound == inf) break;  // every cell visited
    bound -= slack;
    const double b2 = bound > 0.0 ? bound * bound : 0.0;
    if (count == k && d2s[k - 1] <= b2) break;
    if (bound > max_nearest && (count == 0 || d2s[0] > max2)) return 0;
  }
  if (count == 0 || d2s[0] > max2) return 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t s = slots[i];
    out[i] = Neighbour{index_[s], d2s[i], xyz_[3 * s], xyz_[3 * s + 1], xyz_[3 * s + 2]};
  }
  return count;
}

}  // namespace clawplan
