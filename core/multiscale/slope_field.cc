#include "clawplan/multiscale/slope_field.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "clawplan/number_text.h"

namespace clawplan {
namespace {

constexpr std::size_t kMinFitPoints = 6;
constexpr double kMinSpreadRatio = 1e-4;

// Least-squares gradient of the points `idx` around (xc, yc), or nullopt when
// they are too few or lie along a line.
std::optional<Eigen::Vector2d> FitGradient(PointsView points,
                                           const std::vector<std::uint32_t>& idx) {
  if (idx.size() < kMinFitPoints) return std::nullopt;
  // Centred on the points' own means, so the normal equations stay well
  // conditioned for coordinates far from zero.
  double mx = 0, my = 0, mz = 0;
  for (std::uint32_t i : idx) {
    mx += points.x(i);
    my += points.y(i);
    mz += points.z(i);
  }
  const double n = static_cast<double>(idx.size());
  mx /= n;
  my /= n;
  mz /= n;
  double sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0;
  for (std::uint32_t i : idx) {
    const double dx = points.x(i) - mx, dy = points.y(i) - my, dz = points.z(i) - mz;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
    sxz += dx * dz;
    syz += dy * dz;
  }
  const double tr = sxx + syy, det = sxx * syy - sxy * sxy;
  const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  const double big = 0.5 * tr + disc, small = 0.5 * tr - disc;
  if (!(big > 0) || !(small >= kMinSpreadRatio * big)) return std::nullopt;
  return Eigen::Vector2d((syy * sxz - sxy * syz) / det, (sxx * syz - sxy * sxz) / det);
}

}  // namespace

Result<SlopeField> SlopeField::Build(PointsView points, double cell_m) {
  if (points.size() < kMinFitPoints) {
    return InvalidArgument("slope field needs at least 6 points (got " +
                           std::to_string(points.size()) + ")");
  }
  if (!std::isfinite(cell_m) || cell_m < 0) {
    return FieldOutOfRange("slope field cell_m", "finite and >= 0", cell_m);
  }
  double x0 = points.x(0), x1 = x0, y0 = points.y(0), y1 = y0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = points.x(i), y = points.y(i), z = points.z(i);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      return InvalidArgument("slope field: point " + std::to_string(i) + " is not finite");
    }
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  const double area = (x1 - x0) * (y1 - y0);
  if (!(area > 0)) return InvalidArgument("slope field: the points span no x-y area");
  SlopeField f;
  f.cell_ = cell_m > 0 ? cell_m : std::sqrt(area / static_cast<double>(points.size()));
  const double nx = std::floor((x1 - x0) / f.cell_) + 1, ny = std::floor((y1 - y0) / f.cell_) + 1;
  if (!(nx * ny <= static_cast<double>(kMaxSlopeFieldCells))) {
    return ResourceExhausted("slope field of " + NumberTextDigits(nx * ny, 6) + " cells of " +
                             MicrometreText(f.cell_) + " exceeds " +
                             std::to_string(kMaxSlopeFieldCells) + " cells");
  }
  f.x0_ = x0;
  f.y0_ = y0;
  f.nx_ = static_cast<std::size_t>(nx);
  f.ny_ = static_cast<std::size_t>(ny);
  const std::size_t cells = f.nx_ * f.ny_;
  // Points bucketed by cell (counting sort).
  std::vector<std::uint32_t> start(cells + 1, 0), order(points.size());
  auto cell_of = [&](std::size_t i) {
    const std::size_t ci = std::min(f.nx_ - 1, static_cast<std::size_t>((points.x(i) - x0) / f.cell_));
    const std::size_t cj = std::min(f.ny_ - 1, static_cast<std::size_t>((points.y(i) - y0) / f.cell_));
    return cj * f.nx_ + ci;
  };
  for (std::size_t i = 0; i < points.size(); ++i) ++start[cell_of(i) + 1];
  for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i) {
      order[fill[cell_of(i)]++] = static_cast<std::uint32_t>(i);
    }
  }
  f.gradient_.assign(cells, Eigen::Vector2d::Zero());
  f.valid_.assign(cells, false);
  std::vector<std::uint32_t> window;
  for (std::size_t j = 0; j < f.ny_; ++j) {
    for (std::size_t i = 0; i < f.nx_; ++i) {
      window.clear();
      for (std::size_t b = (j > 0 ? j - 1 : 0); b <= std::min(f.ny_ - 1, j + 1); ++b) {
        for (std::size_t a = (i > 0 ? i - 1 : 0); a <= std::min(f.nx_ - 1, i + 1); ++a) {
          const std::size_t c = b * f.nx_ + a;
          window.insert(window.end(), order.begin() + start[c], order.begin() + start[c + 1]);
        }
      }
      if (std::optional<Eigen::Vector2d> g = FitGradient(points, window)) {
        f.gradient_[j * f.nx_ + i] = *g;
        f.valid_[j * f.nx_ + i] = true;
        ++f.fitted_;
      }
    }
  }
  return f;
}

std::optional<Eigen::Vector2d> SlopeField::Gradient(double x, double y) const {
  if (nx_ == 0 || !std::isfinite(x) || !std::isfinite(y)) return std::nullopt;
  // Cell-centre coordinates: centre of cell i is at u = i.
  const double u = (x - x0_) / cell_ - 0.5, v = (y - y0_) / cell_ - 0.5;
  const double fu = std::floor(u), fv = std::floor(v);
  // Beyond one cell outside the grid there is no data.
  if (fu < -1.0 || fv < -1.0 || fu > static_cast<double>(nx_) - 1 ||
      fv > static_cast<double>(ny_) - 1) {
    return std::nullopt;
  }
  const double tu = u - fu, tv = v - fv;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0;
  for (int b = 0; b < 2; ++b) {
    for (int a = 0; a < 2; ++a) {
      const double ci = fu + a, cj = fv + b;
      if (ci < 0 || cj < 0 || ci >= static_cast<double>(nx_) || cj >= static_cast<double>(ny_)) {
        continue;
      }
      const std::size_t c =
          static_cast<std::size_t>(cj) * nx_ + static_cast<std::size_t>(ci);
      if (!valid_[c]) continue;
      // A floor on the weight keeps a fitted centre whose bilinear weight is
      // exactly 0 (x on the far centre line) when it is the only one left.
      const double w = std::max(1e-9, (a ? tu : 1 - tu) * (b ? tv : 1 - tv));
      sum += w * gradient_[c];
      weight += w;
    }
  }
  if (!(weight > 0)) return std::nullopt;  // no fitted centre around
  return sum / weight;
}

std::optional<double> SlopeField::SlopeAlong(double x, double y, const Eigen::Vector2d& d) const {
  std::optional<Eigen::Vector2d> g = Gradient(x, y);
  if (!g) return std::nullopt;
  return std::atan(g->dot(d));
}

}  // namespace clawplan
