// Curve typing of a profile (paper Section 3.1's curve types A, B, C).
//
// The profile is first put in bottom-to-top order (reversed iff its last
// sample is lower than its first, as in discriminator_2d.h); every index
// below refers to that order. Passing a Discriminator2DResult's `profile`
// (already bottom-to-top) keeps the indices aligned with its segments.
//
// Segmentation, precisely:
//  1. Folds (type B). A "retreat" is a maximal run of segments with
//     dv <= 0 that starts with a segment of dv < 0 (v_{j+1} < v_j) and is
//     trimmed after its last dv < 0 segment; it runs from point a (a local
//     maximum of v) down to point b (a local minimum of v), v_a > v_b.
//     Its fold extends backwards from a to the last point s <= a with
//     v_s <= v_b (or to point 0) and forwards from b to the first point
//     e >= b with v_e >= v_a (or to the last point). Over the fold's v
//     range the profile holds at least three heights u for each v: the
//     hook can enter the groove. Folds that share at least one segment are
//     merged; each merged fold is one B stretch [s, e].
//  2. Periods. Outside the folds every segment has dv >= 0. Each such
//     stretch is cut into periods at the local extrema of u: walking up,
//     a period ends at the start point of the first segment whose du has
//     the sign opposite to the period's (segments with du == 0, including
//     zero-length ones, continue the current period). Within a period u is
//     monotonic.
//  3. Labels of periods. Let m be the outer normal of the period's chord
//     (first to last point; m = (t_v, -t_u) as in the discriminator). The
//     chord is "graspable from above" iff it passes the discriminator's
//     grasp test for the drag d = (0, -1) (a hook dragged down the wall)
//     at theta_min, and "graspable from below" for d = (0, +1). A period is
//     C iff graspable from below and not from above (it faces downward:
//     u grows with v steeply enough that a hook dragged upward would catch
//     its underside); otherwise A (a plain rising stretch, which includes
//     upward-facing ledges: those have graspable_from_above set). A period
//     whose chord has zero length is A.
// The stretches cover the profile: the first starts at 0, the last ends at
// N-1, and each starts where the previous one ended (they share that
// point). The result is a deterministic function of the profile and
// theta_min. No hook radius is involved: typing describes shape only;
// contactability is the discriminator's business.
#pragma once

#include <cstddef>
#include <vector>

#include "clawplan/profile/profile.h"
#include "clawplan/status.h"
#include "clawplan/units.h"

namespace clawplan {

enum class CurveType { kA, kB, kC };

// "A", "B" or "C".
const char* CurveTypeName(CurveType type);

struct CurveTypingOptions {
  // Minimum graspable angle (radians) of the chord tests; 0 <= theta_min <
  // pi/2.
  double theta_min = DegToRad(40.0);

  // OK, or INVALID_ARGUMENT naming theta_min.
  Status Validate() const;
};

struct CurveStretch {
  std::size_t first_index = 0;  // first point (bottom-to-top order)
  std::size_t last_index = 0;   // last point, inclusive; > first_index
  CurveType type = CurveType::kA;
  double v_min = 0;  // metres, over points first_index..last_index
  double v_max = 0;
  // Chord tests of step 3 (also filled for B stretches, where the chord of
  // a fold says little).
  bool graspable_from_above = false;
  bool graspable_from_below = false;
};

struct CurveTyping {
  bool reversed = false;  // the profile was reversed to bottom-to-top
  std::vector<CurveStretch> stretches;
};

// Segments `profile` as described above.
// Errors: INVALID_ARGUMENT for an invalid profile (fewer than 2 samples, a
// non-finite sample) or an invalid theta_min.
Result<CurveTyping> TypeCurves(const Profile& profile, const CurveTypingOptions& options);

}  // namespace clawplan
