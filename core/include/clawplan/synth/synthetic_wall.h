// Synthetic walls for tests, benchmarks and the demo.
//
// Frame and layout shared by every generator here (the spec's wall frame):
// x, y in the wall plane, y up the wall, z out of the wall; metres. Grids are
// organized PointPatch clouds, row-major, width = nx columns along x and
// height = rows along y, point (col i, row j) at points[j * width + i], with
// x = (i - (nx-1)/2) * spacing and y = (j - (ny-1)/2) * spacing: the grid is
// centred on (0, 0) and origin is (0, 0, 0), so coordinates stay small.
//
// Invalid options never throw or abort: a generator then returns an *empty*
// patch whose `source` holds the error message (the Validate... functions
// return the same message as a Status). Valid options give a patch whose
// `source` describes it ("synthetic: ...").
//
// Determinism: MakeGaussianRoughWall and the jitter helpers draw from
// std::mt19937_64 (fully specified by the C++ standard) and turn its output
// into numbers with +, -, *, /, sqrt and exact scaling only (own Box-Muller
// with polynomial log/sin/cos, not std::normal_distribution nor libm), with
// floating-point contraction disabled for this file: the same options give
// bitwise identical points on every run, compiler and machine with IEEE-754
// doubles. MakeSineWall uses the same portable sine.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>

#include "clawplan/point_patch.h"
#include "clawplan/status.h"

namespace clawplan {

// Upper bound on the number of grid values a generator allocates (points,
// and for MakeGaussianRoughWall the padded noise grid).
inline constexpr std::size_t kMaxSyntheticGridValues = std::size_t{1} << 27;

struct RoughWallOptions {
  std::size_t nx = 100, ny = 100;  // grid columns (x) and rows (y)
  double spacing_m = 4e-6;         // grid spacing
  double rms_height_m = 30e-6;     // target RMS of z after plane removal (exact after rescaling)
  double correlation_length_m = 30e-6;  // Gaussian ACF correlation length, 0 = white noise
  double xy_jitter_m = 0;               // uniform jitter of x,y in [-j, j] (0 keeps an exact grid)
  std::uint64_t seed = 1;
};

// OK, or INVALID_ARGUMENT naming the bad field: nx, ny >= 2; spacing_m
// finite > 0; rms_height_m, correlation_length_m, xy_jitter_m finite >= 0;
// the padded noise grid within kMaxSyntheticGridValues.
Status ValidateRoughWallOptions(const RoughWallOptions& options);

// A Gaussian random rough surface with a Gaussian autocorrelation function
//   ACF(tau) = sigma^2 exp(-tau^2 / lambda^2),
// lambda = correlation_length_m (ACF falls to 1/e at tau = lambda; isotropic
// in x, y), sigma = rms_height_m.
// Method: standard normal white noise on a grid padded by ceil(3.5 lambda /
// spacing) cells per side, convolved separably with the kernel
// k(x) = exp(-2 x^2 / lambda^2) (whose autocorrelation is proportional to
// exp(-tau^2 / lambda^2)), cropped to nx x ny; then x, y jitter (heights
// stay the grid-node values: jitter models scanner xy noise), then the
// least-squares height plane over the final x, y (FitHeightPlane) is removed
// and z is rescaled so that its RMS is rms_height_m to rounding. So the
// patch has zero mean and zero least-squares tilt. correlation_length_m = 0
// gives white noise; a lambda below about two spacings is sampled poorly and
// the realised ACF is close to white. Jitter >= spacing / 2 may let
// neighbours cross (the organized shape is kept regardless).
// Cost: O(nx ny lambda / spacing); 1000 x 1000 with the defaults in ~0.1 s.
// Returns an empty patch (message in `source`) if the options are invalid.
PointPatch MakeGaussianRoughWall(const RoughWallOptions& options);

// z(x, y) sampled on the shared centred grid. Requires nx, ny >= 1,
// spacing_m finite > 0, nx * ny <= kMaxSyntheticGridValues and a callable
// `height`; else an empty patch with the message in `source`. Non-finite
// heights are kept as returned.
PointPatch MakeHeightFieldWall(std::size_t nx, std::size_t ny, double spacing_m,
                               const std::function<double(double x_m, double y_m)>& height);

// A plane z = offset_m + slope_x * x + slope_y * y (slopes are dz/dx, dz/dy,
// dimensionless) on the shared grid.
struct PlaneWallOptions {
  std::size_t nx = 50, ny = 50;
  double spacing_m = 4e-6;
  double slope_x = 0;
  double slope_y = 0;
  double offset_m = 0;
};
PointPatch MakePlaneWall(const PlaneWallOptions& options);

// A sine surface z = amplitude_m * sin(2 pi x / wavelength_m + phase_rad)
// (or of y when along_y) on the shared grid. Requires wavelength_m finite
// > 0 and finite amplitude/phase. Tip: phase_rad = pi/2 (a cosine) is even
// about x = 0, so a least-squares plane fit removes nothing from it.
struct SineWallOptions {
  std::size_t nx = 100, ny = 3;
  double spacing_m = 4e-6;
  double amplitude_m = 50e-6;
  double wavelength_m = 200e-6;
  double phase_rad = 0;
  bool along_y = false;
};
PointPatch MakeSineWall(const SineWallOptions& options);

// A wall with one sharp step along y and points on its vertical face:
// z = step_height_m for y < step_y_m, z = 0 for y > step_y_m, and at
// y = step_y_m a vertical face sampled every <= face_spacing_m in z
// (0 = spacing_m), corners included.
// step_height_m > 0 is an upward-facing ledge: the material below the step
// protrudes and its top face (normal +y) is what a hook dragged down the
// wall catches from above. step_height_m < 0 is a downward-facing step.
// The patch is organized: width = nx; rows are, in order, the grid rows
// with y < step_y_m, then the face rows (all at y = step_y_m, z going from
// step_height_m to 0, i.e. walking up the surface), then the grid rows with
// y > step_y_m; a grid row exactly at step_y_m is replaced by the face.
// Rows therefore are not equally spaced in y (the areal Gaussian filter
// rejects such a patch). Requires finite step values and face_spacing_m
// >= 0; step_y_m should lie strictly inside the grid's y range.
struct LedgeWallOptions {
  std::size_t nx = 20, ny = 20;
  double spacing_m = 4e-6;
  double step_height_m = 40e-6;
  double step_y_m = 0;        // default: between the two middle rows if ny is even
  double face_spacing_m = 0;  // 0 = spacing_m
};
PointPatch MakeLedgeWall(const LedgeWallOptions& options);

// Adds independent uniform noise in [-amplitude_m, amplitude_m) to every z,
// drawn from std::mt19937_64(seed) in point order. x, y and the grid shape
// are unchanged. amplitude_m <= 0 (or NaN) leaves the patch unchanged.
void AddHeightJitter(PointPatch& patch, double amplitude_m, std::uint64_t seed);

// Adds independent uniform noise in [-amplitude_m, amplitude_m) to every x
// and y (x then y per point, in point order). z and the grid shape are
// unchanged. amplitude_m <= 0 (or NaN) leaves the patch unchanged.
void AddXyJitter(PointPatch& patch, double amplitude_m, std::uint64_t seed);

// Appends exact copies of points[indices[k]] in the given order; the
// original indices stay valid. The result is unorganized (width = height
// = 0). INVALID_ARGUMENT (patch unchanged) if an index is out of range.
Status DuplicatePoints(PointPatch& patch, std::span<const std::size_t> indices);

// Appends copies of points 0, n, 2n, ... (n >= 1; n == 0 does nothing).
// Same layout rules as DuplicatePoints.
void DuplicateEveryNthPoint(PointPatch& patch, std::size_t n);

}  // namespace clawplan
