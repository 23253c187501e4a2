// The oracle: a literal, deliberately naive reading of
// docs/geometry.md ("The 3D discriminator"), step by step, over
// every unordered triple and every point. O(n^3) triples, O(n) scans each.
//
// It shares nothing with the production discriminator but the exact
// orientation predicate (which the spec mandates) and the result structs,
// so a bug in the fast path's geometry cannot hide in both.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "clawplan/discriminator/discriminator_options.h"

namespace clawplan::oracle {

struct OracleContact {
  std::array<std::uint32_t, 3> triangle;  // a < b < c
  Eigen::Vector3d centre;
  Eigen::Vector3d normal;
  bool boundary = false;
};

struct OracleDirection {
  std::vector<std::array<std::uint32_t, 3>> graspable_triangles;  // sorted
  std::vector<std::uint32_t> graspable_points;                    // sorted
};

struct OracleResult {
  std::vector<OracleContact> contacts;  // boundary ones included, flagged
  std::vector<std::array<std::uint32_t, 3>> contactable_triangles;  // sorted
  std::size_t boundary_contacts = 0;
  std::vector<OracleDirection> directions;
};

// Uses hook_radius_m, theta_min_rad, drag_directions, tolerance, footprint
// and include_boundary of `options`; ignores threads and callbacks.
OracleResult BruteForceDiscriminate(const std::vector<Eigen::Vector3d>& points,
                                    const DiscriminatorOptions& options);

}  // namespace clawplan::oracle
