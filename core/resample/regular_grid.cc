#include "clawplan/resample/regular_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace clawplan {
namespace {

std::optional<RegularGrid> Reject(std::string* why_not, std::string reason) {
  if (why_not != nullptr) *why_not = std::move(reason);
  return std::nullopt;
}

}  // namespace

std::optional<RegularGrid> DetectRegularGrid(const PointPatch& patch, double relative_tolerance,
                                             std::string* why_not) {
  if (!patch.organized()) return Reject(why_not, "the patch is not organized");
  return DetectRegularGrid(patch.points, patch.width, patch.height, relative_tolerance, why_not);
}

std::optional<RegularGrid> DetectRegularGrid(const std::vector<Eigen::Vector3d>& points,
                                             std::size_t width, std::size_t height,
                                             double relative_tolerance, std::string* why_not) {
  const std::size_t n = points.size();
  // width * height == n, without overflow.
  if (width == 0 || height == 0 || n % width != 0 || n / width != height) {
    return Reject(why_not, std::to_string(n) + " points do not fill a " + std::to_string(width) +
                               " x " + std::to_string(height) + " grid");
  }
  const std::size_t w = width, h = height;
  if (w < 2 || h < 2) {
    return Reject(why_not, "the grid is " + std::to_string(w) + " x " + std::to_string(h) +
                               ", at least 2 x 2 is needed");
  }
  // Least-squares fit of xy = origin + col * a + row * b. On a complete grid
  // the centred column and row indices are orthogonal, so the fit separates.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = points[i];
    if (!p.allFinite()) {
      return Reject(why_not, "point " + std::to_string(i) + " is not finite");
    }
    mean += p.head<2>();
  }
  mean /= static_cast<double>(n);
  const double mc = 0.5 * static_cast<double>(w - 1);
  const double mr = 0.5 * static_cast<double>(h - 1);
  Eigen::Vector2d cov_c = Eigen::Vector2d::Zero(), cov_r = Eigen::Vector2d::Zero();
  for (std::size_t row = 0; row < h; ++row) {
    for (std::size_t col = 0; col < w; ++col) {
      const Eigen::Vector2d d = points[row * w + col].head<2>() - mean;
      cov_c += (static_cast<double>(col) - mc) * d;
      cov_r += (static_cast<double>(row) - mr) * d;
    }
  }
  // sum over the grid of (col - mc)^2 = h * w * (w^2 - 1) / 12.
  const double wd = static_cast<double>(w), hd = static_cast<double>(h);
  const double var_c = hd * wd * (wd * wd - 1.0) / 12.0;
  const double var_r = wd * hd * (hd * hd - 1.0) / 12.0;
  RegularGrid grid;
  grid.width = w;
  grid.height = h;
  grid.col_step = cov_c / var_c;
  grid.row_step = cov_r / var_r;
  grid.origin = mean - mc * grid.col_step - mr * grid.row_step;

  const double la = grid.col_step.norm(), lb = grid.row_step.norm();
  if (!(la > 0.0) || !(lb > 0.0)) {
    return Reject(why_not, "the fitted grid step is zero");
  }
  const double cross =
      grid.col_step.x() * grid.row_step.y() - grid.col_step.y() * grid.row_step.x();
  if (!(std::abs(cross) >= 0.01 * la * lb)) {
    return Reject(why_not, "the fitted column and row steps are (nearly) parallel");
  }
  const double step = std::min(la, lb);
  const double tol = relative_tolerance * step;
  double max_dev = 0.0;
  for (std::size_t row = 0; row < h; ++row) {
    for (std::size_t col = 0; col < w; ++col) {
      const std::size_t i = row * w + col;
      const Eigen::Vector2d nominal = grid.origin + static_cast<double>(col) * grid.col_step +
                                      static_cast<double>(row) * grid.row_step;
      const double dev = (points[i].head<2>() - nominal).norm();
      if (!(dev <= tol)) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "point %zu (col %zu, row %zu) is %.3g steps off the "
                      "fitted grid (tolerance %.3g)",
                      i, col, row, dev / step, relative_tolerance);
        return Reject(why_not, buf);
      }
      max_dev = std::max(max_dev, dev);
    }
  }
  grid.max_deviation_m = max_dev;
  return grid;
}

}  // namespace clawplan
