// Bicubic interpolation of a height field given on a regular grid.
//
// Method: Keys cubic convolution (R. G. Keys, "Cubic convolution
// interpolation for digital image processing", IEEE Trans. ASSP 29(6),
// 1981) with a = -1/2, applied separably in the grid's index space, with
// Keys' boundary rule: one extra node beyond each edge, extrapolated as
// f(-1) = 3 f(0) - 3 f(1) + f(2) (f(-1) = 2 f(0) - f(1) on a 2-node axis).
// Properties relied on by the tests:
// - exact at the nodes (the weights at a node are exactly 0, 1, 0, 0);
// - reproduces every polynomial of degree <= 2 in each index (so planes and
//   quadratics in x, y on an affine grid) up to rounding, everywhere on the
//   grid including the border cells (3+ nodes per axis; planes with 2);
// - C1 continuous, local (4 x 4 nodes), no global solve.
// A bicubic spline would be C2 but needs a global solve and does not
// reproduce the nodes of noisy data any better; Keys is what image and DEM
// tools call "cubic".
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "clawplan/point_patch.h"
#include "clawplan/resample/regular_grid.h"

namespace clawplan {

// Keys' kernel W(s), a = -1/2: support (-2, 2), W(0) = 1, W(+-1) = W(+-2) = 0.
double KeysKernel(double s);

// Weights of the samples at offsets -1, 0, 1, 2 from the node left of the
// evaluation point, for a fraction t in [0, 1]; they sum to 1.
void KeysWeights(double t, double weights[4]);

class BicubicInterpolator {
 public:
  // Interpolates z of `patch` over `grid`, which must describe it (as
  // returned by DetectRegularGrid for this patch). Copies the heights: the
  // patch need not outlive the interpolator.
  BicubicInterpolator(const PointPatch& patch, const RegularGrid& grid);

  // Sets *z to the interpolated height at (x, y), patch coordinates, metres,
  // and returns true when (x, y) lies on the grid: within its parallelogram,
  // or outside it by at most 1e-6 of a step (then clamped onto the edge).
  // Returns false (z untouched) elsewhere: the interpolator never
  // extrapolates beyond the data. Index coordinates within 1e-9 of a node
  // snap to it, so nodes are reproduced bit for bit. Thread-safe.
  bool Evaluate(double x, double y, double* z) const;

  const RegularGrid& grid() const { return grid_; }

 private:
  double Padded(std::ptrdiff_t col, std::ptrdiff_t row) const {
    return padded_[static_cast<std::size_t>(row + 1) * padded_width_ +
                   static_cast<std::size_t>(col + 1)];
  }

  RegularGrid grid_;
  Eigen::Matrix2d to_index_;  // (x, y) - origin -> (col, row)
  std::size_t padded_width_ = 0;
  // (width + 2) x (height + 2) heights, row-major, one extrapolated node
  // around the grid.
  std::vector<double> padded_;
};

}  // namespace clawplan
