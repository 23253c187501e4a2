// Profile: an ordered 2D cut through the wall, the input of the paper's
// Section 3.1 (2D discriminator, curve types).
//
// A profile is a polyline of samples p_1..p_N, each p_i = (u_i, v_i):
//   u  height out of the wall (metres; the paper's x, the wall frame's z),
//   v  position along the wall, increasing upwards (metres; the paper's y).
// The order of the samples is the order of the polyline. v need not be
// monotonic: grooves that turn back (the paper's B-type curves) revisit the
// same v at several heights u.
//
// Coordinates should be local (close to zero, e.g. relative to the patch
// origin): hook radii are ~1e-5 m, and every function of this folder works
// in the coordinates it is given.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "clawplan/status.h"

namespace clawplan {

struct ProfilePoint {
  double u = 0;  // metres out of the wall
  double v = 0;  // metres along the wall, upwards
};

inline bool operator==(const ProfilePoint& a, const ProfilePoint& b) {
  return a.u == b.u && a.v == b.v;
}

struct Profile {
  std::vector<ProfilePoint> points;
  // Where the profile came from (file name, cut description); used in
  // messages only.
  std::string source;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
};

// OK iff `profile` has at least 2 samples and every u and v is finite.
// Otherwise INVALID_ARGUMENT whose message starts with `what` (e.g.
// "profile") and names the first offending sample index and field.
Status ValidateProfile(const Profile& profile, std::string_view what);

// True iff the last sample is strictly lower (smaller v) than the first:
// the spec's rule for walking a profile from the bottom of the wall to the
// top. A profile whose ends are at the same v is never reversed, so its
// walking direction (and therefore which side is "outside", see
// discriminator_2d.h) is the caller's. Requires a non-empty profile
// (returns false for an empty one).
bool RunsTopToBottom(const Profile& profile);

// Returns `profile` in bottom-to-top order: reversed iff
// RunsTopToBottom(profile). Sets *reversed (if non-null) accordingly.
Profile OrderBottomToTop(const Profile& profile, bool* reversed = nullptr);

}  // namespace clawplan
