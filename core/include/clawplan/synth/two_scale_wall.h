// Two-scale synthetic walls: a claw-scale surface plus a µm texture.
//
// A hook tip of radius ~10 µm catches on asperities of a few µm, while the
// claw spans ~10 cm and its scan is sampled every 0.1-1 mm, too coarse to
// resolve them. The planner therefore joins a claw-scale scan with small
// fine patches. These generators make such walls with an exact ground
// truth: height = macro(x, y) + texture(x, y), where
// - macro is a claw-scale surface given as an organized regular grid
//   (DetectRegularGrid, clawplan/resample/regular_grid.h), evaluated between
//   its nodes by BicubicInterpolator (clawplan/resample/bicubic.h), and
// - texture is a zero-mean Gaussian rough field (MakeGaussianRoughWall,
//   clawplan/synth/synthetic_wall.h) on the fine grid itself.
// See docs/two_scale_walls.md.
//
// Frame: the wall frame of synthetic_wall.h (x, y in the wall plane, y up,
// z out of the wall; metres). Every result is in the macro patch's frame:
// its points are relative to the same origin as the macro's points (the
// result's origin is the macro's origin), so points of the macro, of a fine
// patch and of the claw-scale scan can be compared directly.
//
// Fine grids: nodes (x0 + i s, y0 + j s), i < W, j < H, written row by row
// (point (i, j) at points[j * W + i]); all nodes of a column share a
// bit-identical x, all nodes of a row a bit-identical y.
//
// Determinism: only MakeGaussianRoughWall's portable RNG and maths, the
// bicubic interpolator and +, -, *, /, sqrt, all compiled without
// floating-point contraction: the same options (and the same macro patch)
// give bitwise identical points on every run, compiler and machine with
// IEEE-754 doubles.
//
// Errors are values: INVALID_ARGUMENT with a message naming the field
// ("FinePatchOptions.spacing_m must be finite and > 0 (got 0)"); never
// throws or aborts for bad options.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "clawplan/point_patch.h"
#include "clawplan/status.h"

namespace clawplan {

// The µm texture: a Gaussian rough field with a Gaussian autocorrelation
// (MakeGaussianRoughWall's RoughWallOptions without the grid, which is the
// fine grid it is added to).
struct MicroTextureOptions {
  double rms_height_m = 7e-6;           // exact RMS after plane removal; 0 = no texture
  double correlation_length_m = 30e-6;  // ACF falls to 1/e at this lag
  std::uint64_t seed = 2;
};

struct FinePatchOptions {
  // The rectangle to cover, wall frame, in the macro's coordinates (as
  // stored in macro.points, i.e. relative to macro.origin). The nodes are
  // x_min_m + i spacing_m for i = 0 .. floor((x_max_m - x_min_m) / spacing_m
  // + 1e-9), likewise in y: the grid starts at the lower-left corner and
  // its last node lies within the rectangle to 1e-9 of a spacing (on its
  // edge when the sides are multiples of the spacing). Default: a 0.8 mm
  // square on (0, 0).
  double x_min_m = -0.4e-3, x_max_m = 0.4e-3;
  double y_min_m = -0.4e-3, y_max_m = 0.4e-3;
  double spacing_m = 4e-6;  // the paper's 4 µm grid
  MicroTextureOptions texture;
};

// OK, or INVALID_ARGUMENT naming the field: spacing_m finite > 0; the
// rectangle's bounds finite with max > min by at least one spacing (>= 2
// nodes per axis); the W x H nodes and the texture's padded noise grid within
// kMaxSyntheticGridValues; the texture's rms_height_m and
// correlation_length_m finite >= 0. Does not look at a macro.
Status ValidateFinePatchOptions(const FinePatchOptions& options);

// A fine patch of `macro`: the organized W x H grid described above, with
//   z(i, j) = B(x_i, y_j) + T(i, j),
// B the bicubic interpolant of macro's heights (BicubicInterpolator over
// DetectRegularGrid(macro, kDefaultGridTolerance)), evaluated at the node's
// stored x, y and added once, and T the texture: MakeGaussianRoughWall with
// nx = W, ny = H, spacing_m = options.spacing_m and the texture options,
// its node (i, j) added to fine node (i, j). T has zero mean, zero
// least-squares tilt and RMS exactly texture.rms_height_m over the patch.
// origin = macro.origin; `source` describes the patch.
// The texture depends on the grid's shape and seed only, not on where the
// rectangle lies: two fine patches of the same macro do not share a texture
// where they overlap (crop them from one MakeTwoScaleWall for that).
// Errors: ValidateFinePatchOptions; INVALID_ARGUMENT "macro ..." when the
// macro is not a regular grid (with DetectRegularGrid's reason) or when a
// corner of the rectangle lies outside the macro grid (the interpolator
// never extrapolates), naming the corner's fields.
// Cost: O(W H texture.correlation_length_m / spacing_m); 1000 x 1000 with
// the defaults in ~0.4 s.
Result<PointPatch> MakeFinePatch(const PointPatch& macro, const FinePatchOptions& options);

// A calibration wall: a small region with both scales and exact ground
// truth. Defaults: a 4 mm x 4 mm region, macro every 50 µm with RMS 0.1 mm
// and correlation 0.5 mm (nominal slope RMS sqrt(2) 0.1 / 0.5 = 0.28: slopes
// along a direction mostly within -30..+30 degrees), texture at 4 µm
// (RMS 7 µm, correlation 30 µm): ~1e6 fine points.
struct TwoScaleWallOptions {
  double size_x_m = 4e-3;  // region, centred on (0, 0)
  double size_y_m = 4e-3;

  // The macro field: MakeGaussianRoughWall on a grid of spacing
  // macro_spacing_m, ceil(size / macro_spacing_m - 1e-9) + 1 nodes per axis
  // centred on (0, 0) (so it covers the region). For a Gaussian ACF
  // sigma^2 exp(-tau^2 / lambda^2) the slope along any direction has RMS
  // sqrt(2) sigma / lambda; see TwoScaleWall::macro_slope_rms_*.
  double macro_spacing_m = 50e-6;
  double macro_rms_height_m = 0.1e-3;
  double macro_correlation_length_m = 0.5e-3;
  std::uint64_t macro_seed = 1;

  // The fine grid: W = floor(size_x_m / fine_spacing_m + 1e-9) + 1 columns
  // centred on (0, 0), likewise H rows; the texture is added on it.
  double fine_spacing_m = 4e-6;
  MicroTextureOptions texture;

  // The claw-scale scan: every claw_scale_stride-th fine node in x and y,
  // starting at node (0, 0); at least 2 per axis. Default 50: 200 µm.
  std::size_t claw_scale_stride = 50;

  // Fine patches to crop from `fine`: for each centre (x, y), every fine
  // node within the closed square of side patch_side_m centred there. Each
  // square must lie inside the fine grid and hold at least 2 x 2 nodes.
  std::vector<Eigen::Vector2d> patch_centres_m;
  double patch_side_m = 0.8e-3;
};

// OK, or INVALID_ARGUMENT naming the field ("TwoScaleWallOptions.
// fine_spacing_m must be ..."): sizes and spacings finite > 0, RMS heights
// and correlation lengths finite >= 0, the macro, fine and texture grids
// within kMaxSyntheticGridValues, claw_scale_stride in [1, min(W, H) - 1],
// patch_side_m finite > 0, every patch centre finite with its square inside
// the fine grid holding >= 2 x 2 nodes.
Status ValidateTwoScaleWallOptions(const TwoScaleWallOptions& options);

// A fine patch cropped from TwoScaleWall::fine: its node (i, j) is fine node
// (first_col + i, first_row + j), bit for bit.
struct FineCrop {
  PointPatch patch;  // organized
  std::size_t first_col = 0;
  std::size_t first_row = 0;
};

struct TwoScaleWall {
  PointPatch macro;  // the macro field's grid (MakeGaussianRoughWall), origin (0, 0, 0)
  // The ground truth: MakeFinePatch(macro, {the fine grid, texture}); W x H,
  // origin (0, 0, 0).
  PointPatch fine;
  // Fine nodes (k a, k b), k = claw_scale_stride, for a <= (W - 1) / k,
  // b <= (H - 1) / k: copies of fine's points, organized.
  PointPatch claw_scale;
  std::vector<FineCrop> patches;  // one per patch centre, in order

  // Realised slope statistics of the macro surface (B above, without the
  // texture) on the fine grid: the RMS of the forward differences
  // (B(x_{i+1}, y_j) - B(x_i, y_j)) / (x_{i+1} - x_i) over all horizontal
  // neighbour pairs (dz/dx), likewise vertical pairs (dz/dy), and the
  // nominal value sqrt(2) macro_rms_height_m / macro_correlation_length_m.
  // The realised values are a little above the nominal one on average:
  // MakeGaussianRoughWall removes the least-squares plane and rescales the
  // heights to the exact RMS, and on a region of a few correlation lengths
  // the plane takes long-wavelength height but little slope. Measured for
  // the defaults (4 mm = 8 correlation lengths) over 40 macro seeds: mean
  // 1.07 x nominal (0.30), relative spread 8 %, range 0.25 .. 0.37; 94-96 %
  // of the slopes then lie within +-30 degrees (Gaussian slopes).
  double macro_slope_rms_x = 0;
  double macro_slope_rms_y = 0;
  double macro_slope_rms_nominal = 0;
};

// Builds the wall: macro, fine (the texture over the whole region), the
// claw-scale scan and the cropped patches, as documented above.
// Errors: ValidateTwoScaleWallOptions.
// Cost: dominated by the fine grid; ~0.4 s for the defaults (1001 x 1001).
Result<TwoScaleWall> MakeTwoScaleWall(const TwoScaleWallOptions& options);

}  // namespace clawplan
