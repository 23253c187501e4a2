// 2D graspability discriminator (docs/geometry.md, "The 2D discriminator",
// paper Section 3.1, with the tolerances of "Tolerances and ties").
//
// Given a profile (see profile.h) and a hook-tip circle of radius r, the
// discriminator decides for every segment (p_i, p_{i+1}) whether the hook
// tip can rest on it (contactable) and whether, dragged along d, it holds
// (graspable):
//
//  1. Interpolation: gaps are split to the datum length l (see
//     datum_interpolation.h). Interpolation happens in the caller's order;
//     because it is symmetric, doing it after step 2 would give the same
//     points bit for bit.
//  2. Ordering: the profile is reversed iff its last point is strictly lower
//     (smaller v) than its first. A profile whose ends are at the same v is
//     walked in the caller's order (the spec does not cover this case).
//  3. For each segment of non-zero length with unit tangent t = (t_u, t_v):
//     outer normal m = (t_v, -t_u) (the wall material is on the left when
//     walking up), circle centres o_i = p_i + r*m, o_{i+1} = p_{i+1} + r*m.
//     A profile point q is inside a circle iff |q - o| < r*(1 - tau). The
//     segment is "empty" iff no point of the interpolated profile is inside
//     either circle. The segment's own end points are at distance exactly r
//     from their centres in exact arithmetic; they are skipped rather than
//     left to rounding (this matters only for tau == 0).
//  4. Boundary (footprint along v): a segment with a centre whose v is
//     below v_min + r*(1 - tau) or above v_max - r*(1 - tau) (v_min, v_max
//     over the interpolated profile) is a boundary segment. A segment is
//     contactable iff it is empty and (not boundary, or include_boundary).
//  5. Grasp test: theta = acos(clamp(m . (-d/|d|), -1, 1)) in [0, pi]; a
//     contactable segment is graspable iff pi/2 - theta >= theta_min
//     (exact comparison); both its end points are then graspable.
//
// Zero-length segments (duplicate consecutive samples) have no tangent:
// they are never contactable, and their normal is (0, 0) and theta NaN.
//
// Complexity: O(N log N) to sort, plus for each of the 2(N-1) circles a
// scan of the points whose v lies within r of the centre (a sliding window
// over v): O(N * k), k the number of points in a window of height 2r. A
// profile with many points at nearly the same v (a long, densely sampled
// horizontal run) makes k approach N.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "clawplan/profile/profile.h"
#include "clawplan/status.h"
#include "clawplan/units.h"

namespace clawplan {

// Options in the style of Ceres' Solver::Options: every field has a usable
// default (the paper's 10 µm hook and 40° minimum angle), and Validate()
// says what is wrong.
struct Discriminator2DOptions {
  // Hook-tip radius r in metres; finite and > 0.
  double hook_radius = 10e-6;
  // Minimum graspable angle in radians; 0 <= theta_min < pi/2.
  double theta_min = DegToRad(40.0);
  // Drag direction of the hook tip in profile coordinates (u, v); need not
  // be unit length, must be finite and non-zero. (0, -1) drags down the
  // wall.
  Eigen::Vector2d drag_direction = Eigen::Vector2d(0.0, -1.0);
  // Datum length l in metres for step 1; 0 = no interpolation. Finite,
  // >= 0.
  double datum_length = 0;
  // Relative tolerance of every threshold; finite, in [0, 1).
  double tau = 1e-9;
  // Count boundary segments as contactable (and so possibly graspable).
  bool include_boundary = false;
  // Upper bound on the size of the interpolated profile; more is
  // RESOURCE_EXHAUSTED.
  std::size_t max_points = std::size_t{1} << 22;

  // OK, or INVALID_ARGUMENT whose message names the offending field.
  Status Validate() const;
};

// One segment (p_index, p_index+1) of the result's profile.
struct Segment2D {
  std::size_t index = 0;
  bool zero_length = false;
  // Outer normal m (unit, (u, v) components); (0, 0) if zero_length.
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();
  // Circle centres o_index and o_index+1 (metres, profile coordinates).
  Eigen::Vector2d centre_first = Eigen::Vector2d::Zero();
  Eigen::Vector2d centre_second = Eigen::Vector2d::Zero();
  // Contact angle in radians, [0, pi]; NaN if zero_length. Computed for
  // every segment with a normal, contactable or not.
  double theta = 0;
  bool empty = false;        // no profile point inside either circle
  bool boundary = false;     // a centre outside the footprint along v
  bool contactable = false;  // empty && (!boundary || include_boundary)
  bool graspable = false;    // contactable && pi/2 - theta >= theta_min
};

struct Discriminator2DSummary {
  std::size_t num_input_points = 0;
  std::size_t num_points = 0;    // of the interpolated profile
  std::size_t num_segments = 0;  // num_points - 1
  std::size_t num_zero_length_segments = 0;
  // Empty segments that are boundary segments: the "boundary contacts",
  // counted whether or not include_boundary admits them.
  std::size_t num_boundary_contacts = 0;
  std::size_t num_contactable_segments = 0;
  std::size_t num_graspable_segments = 0;
  std::size_t num_graspable_points = 0;
};

struct Discriminator2DResult {
  // The interpolated profile in bottom-to-top order; every index below
  // refers to it.
  Profile profile;
  // True iff the input was reversed (see step 2).
  bool reversed = false;
  // For every input sample i (in the caller's order), its index in
  // `profile`.
  std::vector<std::size_t> input_to_profile;
  // segments[i] joins profile.points[i] and profile.points[i + 1].
  std::vector<Segment2D> segments;
  // End points of graspable segments: sorted, without repeats.
  std::vector<std::size_t> graspable_points;
  Discriminator2DSummary summary;
};

// Runs steps 1-5 above on `profile`.
// Errors: INVALID_ARGUMENT for an invalid option (message names the field:
// hook_radius, theta_min, drag_direction, datum_length, tau, max_points) or
// an invalid profile (fewer than 2 samples, a non-finite sample; the
// message names the sample index); RESOURCE_EXHAUSTED when interpolation
// would exceed max_points. Never throws on bad input.
Result<Discriminator2DResult> Discriminate2D(const Profile& profile,
                                             const Discriminator2DOptions& options);

// The spec's contact angle: acos(clamp(normal . (-drag/|drag|), -1, 1)),
// radians in [0, pi]. `drag` must be non-zero and finite.
double ContactAngle2D(const Eigen::Vector2d& normal, const Eigen::Vector2d& drag);

// The spec's grasp test, exact: pi/2 - theta >= theta_min.
inline bool PassesGraspTest(double theta, double theta_min) { return kPi / 2 - theta >= theta_min; }

}  // namespace clawplan
