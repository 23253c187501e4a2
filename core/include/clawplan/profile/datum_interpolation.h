// Interpolation of a profile to a datum length (spec "2D discriminator",
// step 1; the paper's repeated midpoint insertion).
//
// A gap of length g = |p_{i+1} - p_i| (Euclidean in (u, v)) is split when
// g > l*(1 + tau) into 2^k equal pieces, with the smallest k such that
// g / 2^k <= l*(1 + tau). The inserted points are generated as a midpoint
// tree of depth k (midpoint of the ends, then of each half, ...), each
// midpoint computed as 0.5*(a + b). Because that formula is symmetric in a
// and b, interpolating a reversed profile gives exactly (bit for bit) the
// reversed interpolation. Gaps of length zero (duplicate samples) are kept
// as they are. The original samples are kept unchanged and in order.
#pragma once

#include <cstddef>
#include <vector>

#include "clawplan/profile/profile.h"
#include "clawplan/status.h"

namespace clawplan {

struct DatumInterpolationOptions {
  // Datum length l in metres; 0 disables interpolation. Must be finite and
  // >= 0.
  double datum_length = 0;
  // Relative tolerance tau of the split threshold l*(1 + tau). Must be
  // finite and in [0, 1).
  double tau = 1e-9;
  // Upper bound on the number of points of the interpolated profile; more
  // is RESOURCE_EXHAUSTED (checked before anything is allocated).
  std::size_t max_points = std::size_t{1} << 22;
};

// OK, or INVALID_ARGUMENT naming the offending field.
Status ValidateDatumInterpolationOptions(const DatumInterpolationOptions& o);

// The smallest k >= 0 with gap / 2^k <= datum_length*(1 + tau), i.e. the
// gap is cut into 2^k pieces. Returns 0 when datum_length == 0 (no
// interpolation) or gap == 0. Preconditions: gap finite and >= 0,
// datum_length and tau valid (see above). Values of k above 1100 cannot
// occur for finite doubles; callers bound 2^k by max_points.
int HalvingsForGap(double gap, double datum_length, double tau);

// Returns `profile` with points inserted per the rule above.
// If `original_index` is non-null it receives, for every input sample i,
// the index of that sample in the returned profile.
// Errors: INVALID_ARGUMENT for an invalid profile (see ValidateProfile) or
// invalid options; RESOURCE_EXHAUSTED when the result would exceed
// options.max_points (the message names the first gap that crosses it).
Result<Profile> InterpolateToDatumLength(const Profile& profile,
                                         const DatumInterpolationOptions& options,
                                         std::vector<std::size_t>* original_index = nullptr);

}  // namespace clawplan
