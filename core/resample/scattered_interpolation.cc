#include "clawplan/resample/scattered_interpolation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "clawplan/number_text.h"

namespace clawplan {
namespace {

constexpr std::size_t kMinNeighbours = 6;
constexpr std::size_t kMaxNeighbours = 64;

double Wendland(double t) {
  if (t >= 1.0) return 0.0;
  const double a = 1.0 - t;
  const double a2 = a * a;
  return a2 * a2 * (4.0 * t + 1.0);
}

// Number of basis functions: 1, u, v, u^2, u v, v^2.
constexpr int kBasis = 6;
// LDL^T pivot d_j below this fraction of the diagonal entry A_jj means
// basis function j is (numerically) a combination of the earlier ones.
constexpr double kMinPivotFraction = 1e-9;

// In-place LDL^T of the leading n x n block of the symmetric a (lower
// triangle read, strict lower triangle overwritten by L, diagonal by D),
// without pivoting, in the basis order. Stops at the first column that is numerically dependent on the
// earlier ones and returns how many leading columns were factored: the
// factorization of the leading n x n block does not depend on the rest, so
// any prefix can then be solved on its own.
int FactorLdlt(double a[kBasis][kBasis], int n) {
  for (int j = 0; j < n; ++j) {
    double d = a[j][j];
    for (int k = 0; k < j; ++k) d -= a[j][k] * a[j][k] * a[k][k];
    if (!(d > kMinPivotFraction * a[j][j])) return j;
    for (int i = j + 1; i < n; ++i) {
      double v = a[i][j];
      for (int k = 0; k < j; ++k) v -= a[i][k] * a[j][k] * a[k][k];
      a[i][j] = v / d;
    }
    a[j][j] = d;
  }
  return n;
}

// Solves the leading n x n block factored by FactorLdlt; returns c[0].
double SolveLdltFirst(const double a[kBasis][kBasis], const double rhs[kBasis], int n) {
  double c[kBasis];
  for (int i = 0; i < n; ++i) {  // L y = b
    double v = rhs[i];
    for (int k = 0; k < i; ++k) v -= a[i][k] * c[k];
    c[i] = v;
  }
  for (int i = 0; i < n; ++i) c[i] /= a[i][i];  // D
  for (int i = n - 1; i >= 0; --i) {            // L^T x = y
    double v = c[i];
    for (int k = i + 1; k < n; ++k) v -= a[k][i] * c[k];
    c[i] = v;
  }
  return c[0];
}

}  // namespace

ScatteredInterpolator::ScatteredInterpolator(const PointPatch& patch,
                                             const ScatteredOptions& options)
    : grid_(patch.points, std::max(2.0, static_cast<double>(options.neighbours + 1) / 8.0)),
      k_(options.neighbours) {}

Result<ScatteredInterpolator> ScatteredInterpolator::Create(const PointPatch& patch,
                                                            const ScatteredOptions& options) {
  const std::string in = patch.source.empty() ? "" : " in " + patch.source;
  if (patch.empty()) return InvalidArgument("scattered interpolation: the patch is empty" + in);
  if (options.neighbours < kMinNeighbours || options.neighbours > kMaxNeighbours) {
    return InvalidArgument("scattered interpolation: neighbours must be in 6..64 (got " +
                           std::to_string(options.neighbours) + ")");
  }
  if (!(options.max_gap_m >= 0.0)) {
    return InvalidArgument("scattered interpolation: max_gap_m must be >= 0 (got " +
                           NumberText(options.max_gap_m) + ")");
  }
  if (patch.points.size() >= (std::size_t{1} << 32)) {
    return InvalidArgument("scattered interpolation: too many points (" +
                           std::to_string(patch.points.size()) + ", limit 2^32 - 1)");
  }
  for (std::size_t i = 0; i < patch.points.size(); ++i) {
    if (!patch.points[i].allFinite()) {
      return InvalidArgument("scattered interpolation: point " + std::to_string(i) +
                             " has a non-finite coordinate" + in);
    }
  }
  ScatteredInterpolator interp(patch, options);

  // Typical spacing: median distance to the nearest other point with a
  // different x, y, over an even sample of the input.
  const std::size_t n = patch.points.size();
  const std::size_t samples = std::min<std::size_t>(n, 4096);
  std::vector<double> nn;
  nn.reserve(samples);
  NeighbourGrid::Neighbour nb[kMaxNeighbours + 1];
  for (std::size_t s = 0; s < samples; ++s) {
    const std::size_t i = s * n / samples;
    const Eigen::Vector3d& p = patch.points[i];
    // A few extra neighbours step over exact duplicates of p.
    const std::size_t found =
        interp.grid_.Nearest(p.x(), p.y(), 8, std::numeric_limits<double>::infinity(), nb);
    for (std::size_t j = 0; j < found; ++j) {
      if (nb[j].d2 > 0.0) {
        nn.push_back(std::sqrt(nb[j].d2));
        break;
      }
    }
  }
  if (!nn.empty()) {
    std::nth_element(nn.begin(), nn.begin() + nn.size() / 2, nn.end());
    interp.spacing_m_ = nn[nn.size() / 2];
  }
  if (options.max_gap_m > 0.0) {
    interp.max_gap_m_ = options.max_gap_m;
  } else {
    interp.max_gap_m_ =
        interp.spacing_m_ > 0.0 ? 2.0 * interp.spacing_m_ : std::numeric_limits<double>::infinity();
  }
  return interp;
}

bool ScatteredInterpolator::Evaluate(double x, double y, double* z) const {
  NeighbourGrid::Neighbour nb[kMaxNeighbours + 1];
  const std::size_t found = grid_.Nearest(x, y, k_ + 1, max_gap_m_, nb);
  if (found == 0) return false;
  std::size_t m;
  double radius;
  if (found == k_ + 1) {
    m = k_;
    radius = std::sqrt(nb[k_].d2);
  } else {  // fewer points than k + 1 in the whole input: use them all
    m = found;
    radius = 2.0 * std::sqrt(nb[found - 1].d2);
  }
  const double z_ref = nb[0].z;  // fit z - z_ref: heights far from 0 keep precision
  if (!(radius > 0.0)) {         // every neighbour sits exactly at (x, y)
    double sum = 0.0;
    for (std::size_t i = 0; i < m; ++i) sum += nb[i].z - z_ref;
    *z = z_ref + sum / static_cast<double>(m);
    return true;
  }
  const double inv_r = 1.0 / radius;
  double ata[kBasis][kBasis] = {};
  double atb[kBasis] = {};
  for (std::size_t i = 0; i < m; ++i) {
    const double w = Wendland(std::sqrt(nb[i].d2) * inv_r);
    if (w == 0.0) continue;
    const double u = (nb[i].x - x) * inv_r, v = (nb[i].y - y) * inv_r;
    const double b[kBasis] = {1.0, u, v, u * u, u * v, v * v};
    const double wz = w * (nb[i].z - z_ref);
    for (int r = 0; r < kBasis; ++r) {
      const double wb = w * b[r];
      for (int c = 0; c <= r; ++c) ata[r][c] += wb * b[c];
      atb[r] += wz * b[r];
    }
  }
  const double weight_sum = ata[0][0], weighted_z = atb[0];
  const int rank = FactorLdlt(ata, kBasis);
  if (rank >= 3) {  // the quadratic if well posed, else the plane
    const double c0 = SolveLdltFirst(ata, atb, rank == kBasis ? kBasis : 3);
    if (std::isfinite(c0)) {
      *z = z_ref + c0;
      return true;
    }
  }
  if (weight_sum > 0.0) {
    // The neighbours are collinear in x, y (one profile line, scan lines
    // far apart): fit z = c0 + c1 t + c2 t^2 along their weighted principal
    // direction, t the offset along it. Exact on the line; off the line it
    // is the value at the query's projection (the data say nothing about
    // the slope across the line).
    double mu = 0.0, mv = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      const double w = Wendland(std::sqrt(nb[i].d2) * inv_r);
      mu += w * (nb[i].x - x) * inv_r;
      mv += w * (nb[i].y - y) * inv_r;
    }
    mu /= weight_sum;
    mv /= weight_sum;
    double suu = 0.0, suv = 0.0, svv = 0.0;
    double line[kBasis][kBasis] = {};
    double rhs[kBasis] = {};
    for (std::size_t i = 0; i < m; ++i) {
      const double w = Wendland(std::sqrt(nb[i].d2) * inv_r);
      const double u = (nb[i].x - x) * inv_r - mu, v = (nb[i].y - y) * inv_r - mv;
      suu += w * u * u;
      suv += w * u * v;
      svv += w * v * v;
    }
    const double angle = 0.5 * std::atan2(2.0 * suv, suu - svv);
    const double ex = std::cos(angle), ey = std::sin(angle);
    for (std::size_t i = 0; i < m; ++i) {
      const double w = Wendland(std::sqrt(nb[i].d2) * inv_r);
      const double t = ((nb[i].x - x) * ex + (nb[i].y - y) * ey) * inv_r;
      const double b[3] = {1.0, t, t * t};
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c <= r; ++c) line[r][c] += w * b[r] * b[c];
        rhs[r] += w * (nb[i].z - z_ref) * b[r];
      }
    }
    const int line_rank = FactorLdlt(line, 3);
    if (line_rank >= 2) {
      const double c0 = SolveLdltFirst(line, rhs, line_rank);
      if (std::isfinite(c0)) {
        *z = z_ref + c0;
        return true;
      }
    }
    *z = z_ref + weighted_z / weight_sum;  // weighted mean
  } else {  // all weights zero (every neighbour at distance R): plain mean
    double sum = 0.0;
    for (std::size_t i = 0; i < m; ++i) sum += nb[i].z - z_ref;
    *z = z_ref + sum / static_cast<double>(m);
  }
  return true;
}

}  // namespace clawplan
