// Height of a scattered cloud at arbitrary x, y: local quadratic fits.
//
// Method (moving least squares with k nearest neighbours): at a query
// (x, y), take the k + 1 input points nearest in x, y; R = the distance of
// the (k + 1)-th. Fit z = c0 + c1 u + c2 v + c3 u^2 + c4 u v + c5 v^2, with
// (u, v) = (p_xy - (x, y)) / R, to the k nearest by weighted least squares,
// Wendland C2 weights w = (1 - d/R)^4 (4 d/R + 1); the height is c0.
// - Planes and quadratics z(x, y) are reproduced exactly (up to rounding:
//   ~1e-12 of the surface's height range on well-spread neighbours).
// - Because the weight of the k-th neighbour vanishes when it swaps places
//   with the (k + 1)-th (both are then at distance R), the surface is
//   continuous in (x, y) wherever the fit is well posed.
// - It is an approximation, not an interpolant: at an input point the
//   result is a local quadratic fit, which smooths measurement noise over
//   about k points (a radius of ~2.3 spacings at k = 16).
// - Where the neighbours do not determine a quadratic (collinear in x, y,
//   on only two scan lines, fewer than 6 points, all weight on a few of
//   them), it falls back to a weighted plane; where the neighbours are
//   collinear in x, y (one profile line), to a quadratic (else linear) fit
//   along that line, which off the line gives the value at the query's
//   projection; last, to the weighted mean. A basis function counts as
//   undetermined when its LDL^T pivot (no pivoting, order 1, u, v, u^2,
//   u v, v^2) is below 1e-9 of its diagonal entry.
// - A query farther than max_gap from every input point is a hole.
// Near the edge of the data the fit is one-sided and extrapolates, as any
// local polynomial does; max_gap bounds how far.
#pragma once

#include <cstddef>

#include "clawplan/point_patch.h"
#include "clawplan/resample/neighbour_grid.h"
#include "clawplan/status.h"

namespace clawplan {

struct ScatteredOptions {
  // Number of neighbours in each fit, 6..64. More smooths more.
  std::size_t neighbours = 16;
  // A query farther than this (metres, x, y distance) from every input
  // point is a hole. 0 chooses 2 x the median nearest-neighbour spacing of
  // the input (estimated on up to 4096 points); +infinity means never.
  double max_gap_m = 0.0;
};

class ScatteredInterpolator {
 public:
  // Builds the neighbour search over `patch` (the grid shape, if any, is
  // ignored). Errors (INVALID_ARGUMENT): empty patch; a non-finite
  // coordinate (the message gives the point index); neighbours outside
  // 6..64; max_gap_m negative or NaN; 2^32 points or more.
  static Result<ScatteredInterpolator> Create(const PointPatch& patch,
                                              const ScatteredOptions& options);

  // Sets *z to the fitted height at (x, y), patch coordinates, metres, and
  // returns true; returns false (z untouched) when (x, y) is a hole.
  // Thread-safe; no allocation.
  bool Evaluate(double x, double y, double* z) const;

  // The hole distance in use (after resolving the automatic choice), m.
  double max_gap_m() const { return max_gap_m_; }
  // The median nearest-neighbour x, y spacing of the input, m (0 when all
  // points share one x, y).
  double typical_spacing_m() const { return spacing_m_; }

 private:
  ScatteredInterpolator(const PointPatch& patch, const ScatteredOptions& options);

  NeighbourGrid grid_;
  std::size_t k_ = 16;
  double max_gap_m_ = 0.0;
  double spacing_m_ = 0.0;
};

}  // namespace clawplan
