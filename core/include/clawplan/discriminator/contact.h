// Contacts: where a hook-tip ball of radius r can rest on three scan points
// (spec steps 1-6). They do not depend on the drag direction or theta_min,
// so they are computed once and then tested against every direction.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace clawplan {

// One empty ball resting on a triangle of scan points.
struct Contact {
  // Point indices, a < b < c, into the discriminator's input.
  std::array<std::uint32_t, 3> triangle;
  // Ball centre o (metres, same coordinates as the input points).
  Eigen::Vector3d centre;
  // Unit contact normal n, pointing from the triangle towards o.
  Eigen::Vector3d normal;
};

// Counters of the contact stage, for summaries and benchmarks.
struct ContactStats {
  std::size_t points = 0;
  std::size_t neighbour_pairs = 0;      // unordered pairs within 2r
  std::size_t surviving_edges = 0;      // pairs not covered by a third ball
  std::size_t candidate_triangles = 0;  // triples tested in full
  std::size_t boundary_contacts = 0;    // empty balls failing the footprint
  double neighbours_s = 0;              // neighbour search + edge filter
  double triangles_s = 0;               // triangle tests
  int threads = 0;
};

// All non-boundary contacts (all contacts, when boundary ones are
// included), sorted by triangle; a triangle with two contacts (a vertical
// triangle open on both sides, or a ball of radius exactly R) lists the
// contact with normal +m first, where m = (b-a) x (c-a) normalised.
struct ContactSet {
  std::vector<Contact> contacts;
  std::size_t contactable_triangle_count = 0;
  ContactStats stats;
};

}  // namespace clawplan
