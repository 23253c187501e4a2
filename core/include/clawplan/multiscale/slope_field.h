// SlopeField: the claw-scale surface's local gradient, for the catch model.
//
// Hooks catch on micrometre asperities that ride on the claw-scale surface;
// how often they catch depends on the slope of that surface along the drag
// direction (catch_model.h). The slope field is the gradient (dz/dx, dz/dy)
// of a claw-scale scan, in the scan's own coordinates (wall frame, metres).
//
// Method. The scan's x-y bounding box is cut into square cells of side c
// anchored at (x_min, y_min). For every cell, the least-squares height plane
// z = a + g_x (x - x_c) + g_y (y - y_c) is fitted to the points of the 3 x 3
// block of cells around it (a window of side 3c centred on the cell centre
// (x_c, y_c)); the cell's gradient is (g_x, g_y) when the window holds at
// least 6 points spread over both axes (the smaller principal variance of
// their x, y at least 1e-4 of the larger), and is missing otherwise (holes,
// outside the scan). Gradient(x, y) interpolates bilinearly between the four
// cell centres around (x, y); a missing centre drops out and the weights of
// the others are renormalised, and the answer is missing only when all four
// are. The fit window (3c) sets the scale of "the claw-scale surface": with
// the default c (the mean point spacing) it is three spacings wide, about 9
// points. A wider window smooths the macro slope, and since the catch rate
// grows faster than linearly with the slope, smoothing under-predicts
// catches (seen in the calibration, tests/calibration, with 2 spacings:
// mid-range deciles 0.1 low).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "clawplan/points_view.h"
#include "clawplan/status.h"

namespace clawplan {

// Most cells a slope field may have (bounds memory: 24 B a cell).
inline constexpr std::size_t kMaxSlopeFieldCells = std::size_t{1} << 24;

class SlopeField {
 public:
  SlopeField() = default;

  // The field of `points` with cells of side `cell_m` (metres; 0 = the mean
  // point spacing sqrt(bounding-box area / points)). INVALID_ARGUMENT
  // for fewer than 6 points, non-finite coordinates, a zero-area bounding
  // box, or cell_m negative or not finite; RESOURCE_EXHAUSTED beyond
  // kMaxSlopeFieldCells cells.
  static Result<SlopeField> Build(PointsView points, double cell_m = 0);

  // Gradient (dz/dx, dz/dy) at (x, y), dimensionless; nullopt where the
  // field has no fitted cell around (x, y) (see above).
  std::optional<Eigen::Vector2d> Gradient(double x, double y) const;

  // Slope angle along the unit wall-plane direction d at (x, y):
  // atan(gradient . d), radians in (-pi/2, pi/2); nullopt as Gradient().
  std::optional<double> SlopeAlong(double x, double y, const Eigen::Vector2d& d) const;

  double cell_m() const { return cell_; }
  std::size_t cells_x() const { return nx_; }
  std::size_t cells_y() const { return ny_; }
  std::size_t fitted_cells() const { return fitted_; }

 private:
  double x0_ = 0, y0_ = 0, cell_ = 0;
  std::size_t nx_ = 0, ny_ = 0, fitted_ = 0;
  std::vector<Eigen::Vector2d> gradient_;  // row-major, j * nx_ + i
  std::vector<bool> valid_;
};

}  // namespace clawplan
