// Extraction of a 2D profile from a 3D patch in the wall frame.
//
// The cut is a line in the wall plane through `line_point` (x0, y0) with
// direction `line_direction` (both in the patch's local coordinates, the
// frame of PointPatch::points, metres). A point p of the patch is in the
// band iff its perpendicular distance to the line,
// |(p_xy - (x0, y0)) x dir|, is <= half_width*(1 + tau) (the spec's
// tolerance, "keep the boundary case"; for an axis-parallel line the
// distance is computed exactly). A band point becomes the profile sample
//   v = (p_xy - (x0, y0)) . dir   (metres along the line, from (x0, y0)),
//   u = p_z                       (metres out of the wall, patch-local),
// with dir normalised. Samples are ordered by v, ties by u, remaining ties
// by patch index, so the result is a deterministic function of the patch.
//
// v increases along `line_direction`. The 2D discriminator's drag
// direction is expressed in (u, v), so its default d = (0, -1) means
// "dragged towards -line_direction": with the default direction +y that is
// down the wall, as in the paper.
//
// Optional binning (bin_length b > 0): the line is cut into bins
// [k*b, (k+1)*b) of v, k an integer, anchored at (x0, y0) so that the bins
// do not depend on which points happen to be in the band. Each non-empty
// bin becomes one sample, the arithmetic mean of its points' (u, v); empty
// bins are skipped (no interpolation across holes). Binning averages the
// heights of a band that is wider than the sample spacing into one height
// per step along the line.
//
// Limits: the samples are sorted by v, so the result is always monotonic in
// v: a cloud whose surface turns back (an overhang, a B-type groove) is not
// recovered as a turning-back profile; a height field z(x, y) cannot hold
// one anyway. Non-finite points (missing returns of organized clouds) are
// skipped and counted.
#pragma once

#include <cstddef>

#include <Eigen/Core>

#include "clawplan/point_patch.h"
#include "clawplan/profile/profile.h"
#include "clawplan/status.h"

namespace clawplan {

struct ProfileExtractionOptions {
  // A point of the line, (x, y) in the patch's local coordinates, metres.
  Eigen::Vector2d line_point = Eigen::Vector2d::Zero();
  // Direction of the line in (x, y); need not be unit length; finite and
  // non-zero. Default: vertical, up the wall (+y).
  Eigen::Vector2d line_direction = Eigen::Vector2d(0.0, 1.0);
  // Band half-width w in metres; finite and >= 0. With 0 only points on
  // the line (to the tolerance) are taken, e.g. one column of a grid.
  double half_width = 0;
  // Bin length b in metres along the line; 0 = no binning. Finite, >= 0.
  double bin_length = 0;
  // Relative tolerance of the band test; finite, in [0, 1).
  double tau = 1e-9;

  // OK, or INVALID_ARGUMENT whose message names the offending field.
  Status Validate() const;
};

struct ProfileExtractionStats {
  std::size_t num_in_band = 0;            // finite patch points in the band
  std::size_t num_nonfinite_skipped = 0;  // patch points with a NaN/inf
  std::size_t num_samples = 0;            // samples of the returned profile
};

// Returns the profile of `patch` along the line of `options` (see above).
// The result has at least 2 samples, all finite, so Discriminate2D accepts
// it. Fills *stats if non-null (also on the "too few points" error).
// Errors: INVALID_ARGUMENT for invalid options (names the field:
// line_point, line_direction, half_width, bin_length, tau), or when the
// band holds fewer than 2 points (or binning leaves fewer than 2 samples),
// or when bin_length is so small that bin numbers exceed 2^52.
Result<Profile> ExtractProfile(const PointPatch& patch, const ProfileExtractionOptions& options,
                               ProfileExtractionStats* stats = nullptr);

}  // namespace clawplan
