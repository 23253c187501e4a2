// Least-squares references: the line, height plane and orthogonal plane that
// roughness, wall-frame and resampling code subtract or align to.
//
// Two kinds of fit live here on purpose:
//  - FitHeightLine / FitHeightPlane minimise the squared *height* residuals
//    z - (a u + c) or z - (a x + b y + c). This is the ISO 4287 / 25178
//    reference for roughness: heights are measured along z, in the frame the
//    caller already chose.
//  - FitPlane minimises squared *orthogonal* distances (total least squares,
//    principal component of the covariance). Use it to find a frame, e.g. the
//    wall plane of a scan taken at an angle.
//
// All inputs are metres in one consistent (local) frame; the fits centre the
// data on its centroid internally, so coordinates ~0.1 m with 1e-5 m detail
// keep their precision. Every function reports bad input (too few points,
// non-finite coordinates, degenerate geometry) as INVALID_ARGUMENT and never
// throws or aborts.
//
// Degeneracy threshold: a spread is "zero" when the smaller principal
// variance is below kDegenerateVarianceRatio times the larger one (a spread
// ratio of 1e-6 in length): a 1 m strip narrower than 1 µm counts as a line.
#pragma once

#include <cstddef>
#include <span>

#include <Eigen/Core>

#include "clawplan/points_view.h"
#include "clawplan/status.h"

namespace clawplan {

// Smaller/larger principal variance below which points count as collinear
// (FitPlane, FitHeightPlane) or coincident.
inline constexpr double kDegenerateVarianceRatio = 1e-12;

// z = centre_z + slope * (u - centre_u): the least-squares line of heights z
// over positions u (a profile's mean line). Centred form, so evaluating it
// near the data loses no precision.
struct HeightLine {
  double slope = 0;     // dz/du, dimensionless
  double centre_u = 0;  // metres: mean position of the samples
  double centre_z = 0;  // metres: mean height of the samples
  // Height of the line at position u (metres).
  double HeightAt(double u) const { return centre_z + slope * (u - centre_u); }
  // Offset c of the uncentred form z = slope * u + c (metres).
  double offset() const { return centre_z - slope * centre_u; }
};

// Fits z = a u + c to (u_i, z_i) by least squares on z.
// Requires positions.size() == heights.size() >= 2, finite values and
// positions that are not all equal (their spread must exceed 1e-12 of their
// magnitude); otherwise INVALID_ARGUMENT naming the problem.
Result<HeightLine> FitHeightLine(std::span<const double> positions_m,
                                 std::span<const double> heights_m);

// z = centre.z + slope_x (x - centre.x) + slope_y (y - centre.y): the
// least-squares plane of heights z over the points' x, y (an areal surface's
// mean plane). Centred form.
struct HeightPlane {
  double slope_x = 0;                                // dz/dx, dimensionless
  double slope_y = 0;                                // dz/dy, dimensionless
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // centroid, metres
  // Height of the plane at (x, y) (metres).
  double HeightAt(double x, double y) const {
    return centre.z() + slope_x * (x - centre.x()) + slope_y * (y - centre.y());
  }
  // Offset c of the uncentred form z = slope_x x + slope_y y + c (metres).
  double offset() const { return centre.z() - slope_x * centre.x() - slope_y * centre.y(); }
};

// Fits z = a x + b y + c to the points by least squares on z, with one step
// of iterative refinement (a plane input is recovered to rounding level).
// Requires >= 3 finite points whose x, y are not collinear (the xy
// covariance must have a smaller eigenvalue above kDegenerateVarianceRatio
// times the larger one); otherwise INVALID_ARGUMENT. Points whose xy are
// collinear (a vertical strip) have no height plane: use FitPlane.
// Uses plain loops in a fixed order: the result is bitwise reproducible.
Result<HeightPlane> FitHeightPlane(PointsView points);

// Total-least-squares plane: the plane through `centroid` minimising the sum
// of squared orthogonal distances, found as the eigenvector of the smallest
// eigenvalue of the points' covariance (Eigen::SelfAdjointEigenSolver).
struct PlaneFit {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // metres
  // Unit normal. Sign convention: normal.z() > 0; if normal.z() == 0 then
  // normal.y() > 0; if both are 0 then normal.x() > 0. Flip it if your frame
  // needs another orientation (e.g. towards the scanner).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  // Covariance eigenvalues (population covariance, divided by n), ascending,
  // m^2, as the solver returns them: absolute accuracy ~1e-16 times the
  // largest, so eigenvalues[0] (the mean squared distance to the plane) is
  // only meaningful when well above that.
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
  // RMS orthogonal distance of the points to the plane, metres, computed
  // from the distances themselves (accurate also for a near-perfect plane).
  double rms_distance_m = 0;
};

// Fits the orthogonal least-squares plane. Requires >= 3 finite points that
// are neither coincident nor collinear (middle eigenvalue above
// kDegenerateVarianceRatio times the largest); otherwise INVALID_ARGUMENT.
Result<PlaneFit> FitPlane(PointsView points);

}  // namespace clawplan
