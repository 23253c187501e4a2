// Resample: a patch onto a regular x, y grid (paper Section 3.2, step 1).
//
// The paper interpolates the scan "with a cubic method" onto a 4 µm grid
// before discrimination. This stage is optional and separate from the
// discriminator. The input should already be in the wall frame
// (core/frame/wall_frame.h): the grid lies in x, y and z is the height.
//
// The output grid. Its domain D is the input's x, y bounding box, or, when
// a crop rectangle is given, the intersection of that rectangle with the
// bounding box (the stage never extrapolates outside the data's box). Nodes
// are (x0 + i * s, y0 + j * s) for i < W, j < H, where (x0, y0) is D's
// lower-left corner, s the spacing, W = floor(width(D) / s + 1e-9) + 1,
// H likewise; every node of a column has bit-identical x, every node of a
// row bit-identical y, so rows and columns are exactly collinear. Output
// points are row-major (row = y, increasing; column = x, increasing), in
// the input's coordinates with the input's origin and source.
//
// Methods.
// - Bicubic (core/resample/bicubic.h: Keys cubic convolution, a = -1/2):
//   for an organized input whose x, y form a regular grid (axis-aligned or
//   not; core/resample/regular_grid.h). Exact at input nodes, reproduces
//   planes and quadratics. Nodes outside the input grid's parallelogram
//   (possible when it is rotated) are holes.
// - Scattered (core/resample/scattered_interpolation.h: k-nearest moving
//   least squares quadratic): for everything else, including organized
//   clouds whose x, y are only roughly regular (structured-light and ToF
//   cameras). Reproduces planes and quadratics; smooths over ~k points;
//   nodes farther than max_gap from every input point are holes.
// - Auto picks bicubic when the input is a regular grid, else scattered.
//
// Holes. A hole node is dropped from the output. The output is organized
// (width = W, height = H) only when there is no hole; otherwise it is
// unorganized (width = height = 0) and the report gives the grid geometry
// and the hole count. A kept point's node is recovered exactly as
// i = round((x - x0) / s), j = round((y - y0) / s).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "clawplan/point_patch.h"
#include "clawplan/resample/crop.h"
#include "clawplan/resample/regular_grid.h"
#include "clawplan/resample/scattered_interpolation.h"
#include "clawplan/status.h"

namespace clawplan {

enum class ResampleMethod { kAuto, kBicubic, kScattered };

// "auto", "bicubic", "scattered".
const char* ResampleMethodName(ResampleMethod method);

struct ResampleOptions {
  // Grid spacing s, metres; finite and > 0. The paper uses 4 µm for hook
  // radii >= 10 µm.
  double spacing_m = 4e-6;
  // Limits the output domain (patch coordinates, see core/resample/crop.h).
  std::optional<Rect> crop;
  ResampleMethod method = ResampleMethod::kAuto;
  // Upper limit on W * H, checked before anything is allocated; must be > 0.
  // The default (25 million nodes, ~600 MB of points) covers a 20 x 20 mm
  // patch at the paper's 4 µm.
  std::size_t max_points = 25'000'000;
  // Tolerance of the regular-grid test, relative to the grid step (see
  // DetectRegularGrid); finite and >= 0.
  double grid_tolerance = kDefaultGridTolerance;
  // Parameters of the scattered method.
  ScatteredOptions scattered;
};

// What Resample did, for logs, the API and callers that need node indices.
struct ResampleReport {
  ResampleMethod method = ResampleMethod::kAuto;  // kBicubic or kScattered
  // Why auto did not use bicubic ("the patch is not organized", ...);
  // empty when it did or when the method was forced.
  std::string not_a_grid_reason;
  double spacing_m = 0.0;
  double x0 = 0.0, y0 = 0.0;                    // node (0, 0), patch coordinates, m
  std::size_t grid_width = 0, grid_height = 0;  // W, H
  std::size_t holes = 0;                        // nodes dropped; output size = W * H - holes
  // Scattered only: the hole distance used and the input's median
  // nearest-neighbour spacing, metres.
  double max_gap_m = 0.0;
  double input_spacing_m = 0.0;
};

// Resamples `input` onto the grid described at the top of this file.
// When `report` is not null it is filled on success.
//
// Errors:
// - INVALID_ARGUMENT: empty input; a non-finite input coordinate (message
//   gives the index); spacing_m not finite or <= 0; max_points == 0;
//   grid_tolerance negative or not finite; an invalid crop rectangle
//   (message names the field, e.g. "crop.x_min"); a crop that does not
//   overlap the input's x, y bounding box; method kBicubic on an input that
//   is not a regular grid (message gives the reason); bad scattered
//   options; every node a hole.
// - RESOURCE_EXHAUSTED: W * H > max_points; the message gives W, H and the
//   count. Checked before any allocation.
Result<PointPatch> Resample(const PointPatch& input, const ResampleOptions& options,
                            ResampleReport* report = nullptr);

}  // namespace clawplan
