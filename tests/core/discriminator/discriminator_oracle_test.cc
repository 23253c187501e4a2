// The fast discriminator must return exactly the oracle's sets on every
// generated case: contactable triangles (with their contact normals),
// boundary-contact counts, graspable triangles and graspable points.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include <gtest/gtest.h>

#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/units.h"
#include "core/discriminator/oracle_cases.h"
#include "oracle/brute_force_discriminator.h"

namespace clawplan {
namespace {

using test_support::CaseKind;
using test_support::MakeOracleCase;
using Triangle = std::array<std::uint32_t, 3>;

// (triangle, sign of normal.z or of normal.y for vertical ones): identifies
// a contact without comparing rounded coordinates.
using ContactKey = std::pair<Triangle, std::array<int, 3>>;

std::array<int, 3> Signs(const Eigen::Vector3d& n) {
  auto sgn = [](double v) { return std::abs(v) < 1e-12 ? 0 : (v > 0 ? 1 : -1); };
  return {sgn(n.x()), sgn(n.y()), sgn(n.z())};
}

struct Params {
  double r;
  double theta_min_deg;
  bool include_boundary;
  double occupancy_cell_m = 0;  // 0: bounding-box footprint only
};

// Compares fast and oracle on one cloud; returns the number of contactable
// triangles so callers can check the case was not vacuous.
std::size_t ExpectSameAsOracle(const std::vector<Eigen::Vector3d>& points, const Params& p,
                               const std::string& label, int threads = 2) {
  DiscriminatorOptions options;
  options.hook_radius_m = p.r;
  options.theta_min_rad = DegToRad(p.theta_min_deg);
  options.drag_directions = ClawDragDirections();
  options.drag_directions.push_back(Eigen::Vector3d(0.3, -1, 0.2));
  options.include_boundary = p.include_boundary;
  options.occupancy_cell_m = p.occupancy_cell_m;
  options.num_threads = threads;

  const oracle::OracleResult expected = oracle::BruteForceDiscriminate(points, options);
  Result<DiscriminatorResult> got = Discriminate(points, options);
  EXPECT_TRUE(got.ok()) << label << ": " << got.status().ToString();
  if (!got.ok()) return 0;

  std::set<ContactKey> want_contacts, got_contacts;
  for (const auto& c : expected.contacts) {
    if (c.boundary && !p.include_boundary) continue;
    want_contacts.insert({c.triangle, Signs(c.normal)});
  }
  for (const auto& c : got->contacts.contacts) got_contacts.insert({c.triangle, Signs(c.normal)});
  EXPECT_EQ(want_contacts, got_contacts) << label;

  std::vector<Triangle> got_contactable;
  for (const auto& c : got->contacts.contacts) {
    if (got_contactable.empty() || got_contactable.back() != c.triangle) {
      got_contactable.push_back(c.triangle);
    }
  }
  EXPECT_EQ(expected.contactable_triangles, got_contactable) << label;
  EXPECT_EQ(expected.contactable_triangles.size(), got->summary.contactable_triangles) << label;
  EXPECT_EQ(expected.boundary_contacts, got->summary.contact.boundary_contacts) << label;

  for (std::size_t k = 0; k < options.drag_directions.size(); ++k) {
    std::vector<Triangle> tris;
    for (const auto& t : got->directions[k].graspable_triangles) tris.push_back(t.triangle);
    EXPECT_EQ(expected.directions[k].graspable_triangles, tris) << label << " direction " << k;
    EXPECT_EQ(expected.directions[k].graspable_points, got->directions[k].graspable_points)
        << label << " direction " << k;
  }
  return expected.contactable_triangles.size();
}

const CaseKind kKinds[] = {CaseKind::kGriddedRough, CaseKind::kJitteredRough, CaseKind::kFlatPlane,
                           CaseKind::kTiltedPlane,  CaseKind::kDuplicates,    CaseKind::kCluster,
                           CaseKind::kLedge,        CaseKind::kOverhang,      CaseKind::kCrest};

// 9 kinds x 8 seeds x 4 parameter sets = 288 seeded cases.
TEST(DiscriminatorOracle, FastEqualsBruteForceOnSeededCases) {
  const Params params[] = {
      {10e-6, 40, false}, {14e-6, 50, false}, {7e-6, 23, true}, {20e-6, 62, true}};
  std::size_t cases = 0, nonvacuous = 0;
  for (CaseKind kind : kKinds) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const test_support::OracleCase c = MakeOracleCase(kind, seed);
      for (const Params& p : params) {
        const std::string label =
            c.name + " r=" + std::to_string(p.r) + " theta_min=" + std::to_string(p.theta_min_deg);
        const std::size_t n = ExpectSameAsOracle(c.points, p, label);
        if (n == 0) std::printf("vacuous: %s\n", label.c_str());
        nonvacuous += n > 0;
        ++cases;
      }
    }
  }
  EXPECT_GE(cases, 200u);
  EXPECT_GE(nonvacuous, cases * 9 / 10);
}

TEST(DiscriminatorOracle, SingleThreadEqualsOracle) {
  for (CaseKind kind : kKinds) {
    const test_support::OracleCase c = MakeOracleCase(kind, 99);
    ExpectSameAsOracle(c.points, {10e-6, 40, false}, c.name, /*threads=*/1);
  }
}

TEST(DiscriminatorOracle, FootprintRectangleMatchesOracle) {
  const test_support::OracleCase c = MakeOracleCase(CaseKind::kGriddedRough, 5);
  DiscriminatorOptions options;
  options.footprint = FootprintRect{4e-6, 30e-6, 2e-6, 28e-6};
  const auto expected = oracle::BruteForceDiscriminate(c.points, options);
  auto got = Discriminate(c.points, options);
  ASSERT_TRUE(got.ok());
  EXPECT_EQ(expected.boundary_contacts, got->summary.contact.boundary_contacts);
  EXPECT_EQ(expected.directions[0].graspable_points, got->directions[0].graspable_points);
  EXPECT_EQ(expected.contactable_triangles.size(), got->summary.contactable_triangles);
}

// `points` without those within `radius` of the centre of their x-y
// bounding box shifted by (fx, fy) times its size: a hole in the scan.
std::vector<Eigen::Vector3d> WithHole(const std::vector<Eigen::Vector3d>& points, double fx,
                                      double fy, double radius) {
  Eigen::Vector2d lo = points[0].head<2>(), hi = lo;
  for (const auto& p : points) {
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
  }
  const Eigen::Vector2d centre = lo + (hi - lo).cwiseProduct(Eigen::Vector2d(fx, fy));
  std::vector<Eigen::Vector3d> kept;
  for (const auto& p : points) {
    if ((p.head<2>() - centre).norm() >= radius) kept.push_back(p);
  }
  return kept;
}

// The occupancy footprint (spec step 5) on clouds with holes and ragged
// edges: every set equal to the oracle's, and the rule must have bitten
// (more boundary contacts than with the bounding box alone).
TEST(DiscriminatorOracle, OccupancyFootprintMatchesOracleOnHoles) {
  std::size_t cases = 0, bitten = 0;
  for (CaseKind kind : kKinds) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const test_support::OracleCase c = MakeOracleCase(kind, seed);
      const std::vector<Eigen::Vector3d> holed = WithHole(c.points, 0.4, 0.55, 9e-6);
      const std::vector<Eigen::Vector3d> ragged = WithHole(c.points, 1.0, 0.0, 20e-6);
      for (const auto* cloud : {&holed, &ragged}) {
        if (cloud->size() < 3) continue;
        for (const double cell : {3e-6, 5e-6, 8.5e-6}) {
          for (const bool include : {false, true}) {
            const Params p{10e-6, 40, include, cell};
            const std::string label =
                c.name + (cloud == &holed ? " hole" : " corner") + " cell=" + std::to_string(cell);
            ExpectSameAsOracle(*cloud, p, label);
            DiscriminatorOptions plain, occupied;
            occupied.occupancy_cell_m = cell;
            auto a = Discriminate(*cloud, plain);
            auto b = Discriminate(*cloud, occupied);
            ASSERT_TRUE(a.ok() && b.ok()) << label;
            EXPECT_GE(b->summary.contact.boundary_contacts, a->summary.contact.boundary_contacts);
            bitten += b->summary.contact.boundary_contacts > a->summary.contact.boundary_contacts;
            ++cases;
          }
        }
      }
    }
  }
  EXPECT_GE(cases, 200u);
  EXPECT_GE(bitten, cases / 2);
}

// Translating by multiples of 2^-30 m keeps every coordinate exact, so
// every decision (exact orient2d, tolerances relative to r) must repeat.
TEST(DiscriminatorOracle, TranslationLeavesEverySetUnchanged) {
  const double shifts[][3] = {
      {0.125, -0.25, 0.0625},
      {0.1 - std::fmod(0.1, 0x1.0p-30), 3e-3 - std::fmod(3e-3, 0x1.0p-30), 0},
      {-0.0371 - std::fmod(-0.0371, 0x1.0p-30), 0.5, -0.75}};
  for (CaseKind kind : kKinds) {
    const test_support::OracleCase c = MakeOracleCase(kind, 3);
    DiscriminatorOptions options;
    options.drag_directions = ClawDragDirections();
    auto base = Discriminate(c.points, options);
    ASSERT_TRUE(base.ok());
    for (const auto& s : shifts) {
      std::vector<Eigen::Vector3d> moved = c.points;
      for (auto& p : moved) {
        const Eigen::Vector3d q = p + Eigen::Vector3d(s[0], s[1], s[2]);
        ASSERT_EQ(q.x() - s[0], p.x());  // the shift is exact
        p = q;
      }
      auto got = Discriminate(moved, options);
      ASSERT_TRUE(got.ok());
      ASSERT_EQ(base->contacts.contacts.size(), got->contacts.contacts.size()) << c.name;
      for (std::size_t i = 0; i < base->contacts.contacts.size(); ++i) {
        EXPECT_EQ(base->contacts.contacts[i].triangle, got->contacts.contacts[i].triangle);
      }
      for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(base->directions[k].graspable_points, got->directions[k].graspable_points)
            << c.name << " direction " << k;
      }
      // And the oracle agrees on the moved cloud too.
      ExpectSameAsOracle(moved, {10e-6, 40, false}, c.name + " moved");
    }
  }
}

}  // namespace
}  // namespace clawplan
