#include "clawplan/resample/bicubic.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace clawplan {
namespace {

// How far outside the grid (in steps) a point still counts as on it, and
// how close to a node (in steps) it snaps to the node.
constexpr double kEdgeSlack = 1e-6;
constexpr double kNodeSnap = 1e-9;

// Keys' boundary node beyond f0 given f0, f1, f2 moving inwards (f2 unused
// on a 2-node axis): exact for quadratics (linears on 2 nodes).
double Extrapolate(double f0, double f1, double f2, bool three) {
  return three ? 3.0 * f0 - 3.0 * f1 + f2 : 2.0 * f0 - f1;
}

// Index coordinate u on an axis of n nodes -> left node i0 in [0, n - 2]
// and fraction t in [0, 1]. False when u is off the axis.
bool Locate(double u, std::size_t n, std::ptrdiff_t* i0, double* t) {
  const double last = static_cast<double>(n - 1);
  if (!(u >= -kEdgeSlack && u <= last + kEdgeSlack)) return false;
  u = std::clamp(u, 0.0, last);
  const double r = std::round(u);
  if (std::abs(u - r) < kNodeSnap) u = r;
  const double f = std::min(std::floor(u), last - 1.0);
  *i0 = static_cast<std::ptrdiff_t>(f);
  *t = u - f;
  return true;
}

}  // namespace

double KeysKernel(double s) {
  s = std::abs(s);
  if (s <= 1.0) return (1.5 * s - 2.5) * s * s + 1.0;
  if (s < 2.0) return ((-0.5 * s + 2.5) * s - 4.0) * s + 2.0;
  return 0.0;
}

void KeysWeights(double t, double weights[4]) {
  // W(1 + t), W(t), W(1 - t), W(2 - t) expanded; exactly 0, 1, 0, 0 at t = 0.
  const double u = 1.0 - t;
  weights[0] = -0.5 * t * u * u;
  weights[1] = (1.5 * t - 2.5) * t * t + 1.0;
  weights[2] = 0.5 * t * ((-3.0 * t + 4.0) * t + 1.0);
  weights[3] = -0.5 * t * t * u;
}

BicubicInterpolator::BicubicInterpolator(const PointPatch& patch, const RegularGrid& grid)
    : grid_(grid) {
  Eigen::Matrix2d to_xy;
  to_xy.col(0) = grid.col_step;
  to_xy.col(1) = grid.row_step;
  to_index_ = to_xy.inverse();

  const std::size_t w = grid.width, h = grid.height;
  padded_width_ = w + 2;
  padded_.assign(padded_width_ * (h + 2), 0.0);
  auto at = [&](std::size_t pc, std::size_t pr) -> double& {
    return padded_[pr * padded_width_ + pc];
  };
  const bool three_cols = w >= 3, three_rows = h >= 3;
  for (std::size_t r = 0; r < h; ++r) {
    for (std::size_t c = 0; c < w; ++c) at(c + 1, r + 1) = patch.points[r * w + c].z();
    at(0, r + 1) =
        Extrapolate(at(1, r + 1), at(2, r + 1), three_cols ? at(3, r + 1) : 0.0, three_cols);
    at(w + 1, r + 1) = Extrapolate(at(w, r + 1), at(w - 1, r + 1),
                                   three_cols ? at(w - 2, r + 1) : 0.0, three_cols);
  }
  // Rows beyond the edges over the full padded width (corners included), so
  // the extrapolation is the tensor product of the 1-D rule.
  for (std::size_t c = 0; c < padded_width_; ++c) {
    at(c, 0) = Extrapolate(at(c, 1), at(c, 2), three_rows ? at(c, 3) : 0.0, three_rows);
    at(c, h + 1) = Extrapolate(at(c, h), at(c, h - 1), three_rows ? at(c, h - 2) : 0.0, three_rows);
  }
}

bool BicubicInterpolator::Evaluate(double x, double y, double* z) const {
  const Eigen::Vector2d uv = to_index_ * (Eigen::Vector2d(x, y) - grid_.origin);
  std::ptrdiff_t c0, r0;
  double tc, tr;
  if (!Locate(uv.x(), grid_.width, &c0, &tc) || !Locate(uv.y(), grid_.height, &r0, &tr)) {
    return false;
  }
  double wc[4], wr[4];
  KeysWeights(tc, wc);
  KeysWeights(tr, wr);
  double sum = 0.0;
  for (int j = 0; j < 4; ++j) {
    if (wr[j] == 0.0) continue;  // keeps nodes exact: no 0 * x rounding
    double row = 0.0;
    for (int i = 0; i < 4; ++i) {
      if (wc[i] != 0.0) row += wc[i] * Padded(c0 - 1 + i, r0 - 1 + j);
    }
    sum += wr[j] * row;
  }
  *z = sum;
  return true;
}

}  // namespace clawplan
