// The paper's 3D graspability discriminator (Section 3.2), exactly as
// docs/geometry.md states it, on an arbitrary point set.
//
// Typical use:
//   DiscriminatorOptions options;            // paper defaults
//   options.drag_directions = ClawDragDirections();
//   Result<DiscriminatorResult> r = Discriminate(patch.points, options);
//
// Exactness: every implementation detail (neighbour grid, edge filter,
// threads) only skips work whose outcome is already decided; the sets of
// contactable triangles, graspable triangles and graspable points equal
// those of the literal O(n^4) procedure in tests/oracle/.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "clawplan/discriminator/contact.h"
#include "clawplan/discriminator/discriminator_options.h"
#include "clawplan/points_view.h"
#include "clawplan/status.h"

namespace clawplan {

struct GraspableTriangle {
  std::array<std::uint32_t, 3> triangle;  // a < b < c
  // The triangle's graspable contact with the smallest theta (a triangle
  // can have two contacts; see ContactSet).
  Eigen::Vector3d centre;
  Eigen::Vector3d normal;
  double theta_rad = 0;  // contact angle, in [0, pi/2 - theta_min]
};

// Result of the grasp test for one drag direction (spec steps 7-8).
struct DirectionResult {
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // unit d
  std::vector<GraspableTriangle> graspable_triangles;   // sorted by triangle
  std::vector<std::uint32_t> graspable_points;          // sorted, unique
  double grasp_s = 0;                                   // time of this test
};

struct DiscriminatorSummary {
  ContactStats contact;
  std::size_t contacts = 0;
  std::size_t contactable_triangles = 0;
  double total_s = 0;
};

struct DiscriminatorResult {
  ContactSet contacts;
  std::vector<DirectionResult> directions;  // one per drag direction
  DiscriminatorSummary summary;
};

// Steps 1-6: every contact of `points`. Fails with INVALID_ARGUMENT on bad
// options (see ValidateDiscriminatorOptions), non-finite coordinates or
// coordinates beyond +-1e50 m (the message names the point index), a hook
// radius beyond 1e50 m, or more than 2^32 - 1 points; CANCELLED if
// options.should_stop returned true.
Result<ContactSet> FindContacts(PointsView points, const DiscriminatorOptions& options);

// Steps 7-8 for one drag direction `d` (normalised here; must be non-zero)
// over contacts found on a cloud of `point_count` points, on up to
// `num_threads` threads (0 = the usable cores), borrowed from `pool` when
// given.
DirectionResult EvaluateGrasp(const ContactSet& contacts, std::size_t point_count,
                              const Eigen::Vector3d& d, double theta_min_rad, int num_threads = 1,
                              ComputePool* pool = nullptr);

// EvaluateGrasp for every drag direction of `options` over `contacts`
// (found on a cloud of `point_count` points), with the summary filled in
// except total_s. CANCELLED if options.should_stop fires between directions.
Result<DiscriminatorResult> EvaluateAllDirections(ContactSet contacts, std::size_t point_count,
                                                  const DiscriminatorOptions& options);

// FindContacts followed by EvaluateGrasp for every drag direction.
Result<DiscriminatorResult> Discriminate(PointsView points, const DiscriminatorOptions& options);

// Anything that computes steps 1-6 with FindContacts' exact result: the
// tiled finder (FindContactsTiled), a fan-out over servers (client library).
using FindContactsFn = std::function<Result<ContactSet>(PointsView, const DiscriminatorOptions&)>;

// Discriminate with `find_contacts` for steps 1-6 (summary.total_s covers
// both stages). Errors: those of find_contacts, unchanged, and of
// EvaluateAllDirections.
Result<DiscriminatorResult> DiscriminateWith(const FindContactsFn& find_contacts, PointsView points,
                                             const DiscriminatorOptions& options);

// The drag directions of the paper's cross-shaped claw in the wall frame,
// each secondary claw dragging towards the claw centre: upper (0,-1,0),
// lower (0,1,0), left (1,0,0), right (-1,0,0), in that order.
std::vector<Eigen::Vector3d> ClawDragDirections();

}  // namespace clawplan
