// Exact tiling: DiscriminateTiled must equal the untiled Discriminate
// bit for bit (contacts with triangle, centre and normal; contactable and
// boundary counts; graspable triangles and points per direction), and a
// halo of 0 must be caught as different (proof the comparison bites).
#include "clawplan/tiling/tiled_discriminator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/synth/synthetic_wall.h"
#include "clawplan/units.h"
#include "core/discriminator/oracle_cases.h"

namespace clawplan {
namespace {

using test_support::CaseKind;
using test_support::MakeOracleCase;

// Empty string when equal, else the first difference.
std::string Diff(const DiscriminatorResult& a, const DiscriminatorResult& b) {
  const auto& ca = a.contacts.contacts;
  const auto& cb = b.contacts.contacts;
  if (ca.size() != cb.size()) {
    return "contact count " + std::to_string(ca.size()) + " vs " + std::to_string(cb.size());
  }
  for (std::size_t i = 0; i < ca.size(); ++i) {
    if (ca[i].triangle != cb[i].triangle) return "contact triangle " + std::to_string(i);
    if (ca[i].normal != cb[i].normal) return "contact normal " + std::to_string(i);
    if (ca[i].centre != cb[i].centre) return "contact centre " + std::to_string(i);
  }
  if (a.contacts.contactable_triangle_count != b.contacts.contactable_triangle_count) {
    return "contactable count";
  }
  if (a.summary.contactable_triangles != b.summary.contactable_triangles) return "summary";
  if (a.contacts.stats.boundary_contacts != b.contacts.stats.boundary_contacts) {
    return "boundary contacts " + std::to_string(a.contacts.stats.boundary_contacts) + " vs " +
           std::to_string(b.contacts.stats.boundary_contacts);
  }
  if (a.directions.size() != b.directions.size()) return "direction count";
  for (std::size_t k = 0; k < a.directions.size(); ++k) {
    const auto& ta = a.directions[k].graspable_triangles;
    const auto& tb = b.directions[k].graspable_triangles;
    if (ta.size() != tb.size()) return "graspable triangle count, direction " + std::to_string(k);
    for (std::size_t i = 0; i < ta.size(); ++i) {
      if (ta[i].triangle != tb[i].triangle || ta[i].normal != tb[i].normal ||
          ta[i].centre != tb[i].centre || ta[i].theta_rad != tb[i].theta_rad) {
        return "graspable triangle " + std::to_string(i) + ", direction " + std::to_string(k);
      }
    }
    if (a.directions[k].graspable_points != b.directions[k].graspable_points) {
      return "graspable points, direction " + std::to_string(k);
    }
  }
  return "";
}

DiscriminatorOptions Options(double r, double theta_deg, bool include_boundary) {
  DiscriminatorOptions o;
  o.hook_radius_m = r;
  o.theta_min_rad = DegToRad(theta_deg);
  o.drag_directions = ClawDragDirections();
  o.include_boundary = include_boundary;
  o.num_threads = 2;
  return o;
}

TilingOptions Counts(int n) {
  TilingOptions t;
  t.tile_count_x = t.tile_count_y = n;
  return t;
}

TilingOptions Size(double s) {
  TilingOptions t;
  t.tile_size_m = s;
  return t;
}

// Tiles of about `points` points, `concurrent` at once (the server's mode).
TilingOptions Target(std::size_t points, int concurrent) {
  TilingOptions t;
  t.target_tile_points = points;
  t.concurrent_tiles = concurrent;
  return t;
}

TilingOptions Concurrent(TilingOptions t, int concurrent) {
  t.concurrent_tiles = concurrent;
  return t;
}

const CaseKind kKinds[] = {CaseKind::kGriddedRough, CaseKind::kJitteredRough, CaseKind::kFlatPlane,
                           CaseKind::kTiltedPlane,  CaseKind::kDuplicates,    CaseKind::kCluster,
                           CaseKind::kLedge,        CaseKind::kOverhang,      CaseKind::kCrest};

TEST(TiledDiscriminator, EqualsUntiledOnSeededOracleCases) {
  struct P {
    double r, theta;
    bool include_boundary;
  };
  const P params[] = {{10e-6, 40, false}, {14e-6, 50, false}, {7e-6, 23, true}, {20e-6, 62, true}};
  std::size_t compared = 0, nonvacuous = 0;
  for (CaseKind kind : kKinds) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const test_support::OracleCase c = MakeOracleCase(kind, seed);
      for (const P& p : params) {
        const DiscriminatorOptions o = Options(p.r, p.theta, p.include_boundary);
        auto want = Discriminate(c.points, o);
        ASSERT_TRUE(want.ok());
        nonvacuous += !want->contacts.contacts.empty();
        // Tile sides 3r (at most 15 µm) and 1.5r: both below 4r.
        const TilingOptions tilings[] = {Counts(2),
                                         Counts(3),
                                         Size(std::min(3 * p.r, 15e-6)),
                                         Size(1.5 * p.r),
                                         Concurrent(Counts(3), 2),
                                         Target(c.points.size() / 5 + 1, 3)};
        for (const TilingOptions& t : tilings) {
          TiledStats ts;
          auto got = DiscriminateTiled(c.points, o, t, &ts);
          ASSERT_TRUE(got.ok()) << got.status().ToString();
          EXPECT_GE(ts.tiles_run, 2) << c.name;
          EXPECT_EQ(Diff(*want, *got), "")
              << c.name << " r=" << p.r << " boundary=" << p.include_boundary
              << " tiles=" << ts.tiles;
          ++compared;
        }
      }
    }
  }
  EXPECT_GE(compared, 9u * 5 * 4 * 6);
  EXPECT_GE(nonvacuous, 9u * 5 * 4 * 9 / 10);
}

PointPatch Wall200() {
  RoughWallOptions w;
  w.nx = w.ny = 200;
  w.spacing_m = 4e-6;
  w.rms_height_m = 30e-6;
  w.correlation_length_m = 30e-6;
  w.xy_jitter_m = 0.5e-6;
  w.seed = 7;
  return MakeGaussianRoughWall(w);
}

TEST(TiledDiscriminator, EqualsUntiledOn200x200RoughWall) {
  const PointPatch wall = Wall200();
  ASSERT_EQ(wall.size(), 40000u);
  for (bool include_boundary : {false, true}) {
    const DiscriminatorOptions o = Options(10e-6, 40, include_boundary);
    auto want = Discriminate(wall.points, o);
    ASSERT_TRUE(want.ok());
    ASSERT_GT(want->directions[0].graspable_points.size(), 100u);
    ASSERT_GT(want->contacts.stats.boundary_contacts, 0u);
    // 2x2, 3x3, tiles of 3.5r < 4r (about 23 x 23 tiles), and the server's
    // mode: tiles of about 5,000 points, two at a time.
    for (const TilingOptions& t : {Counts(2), Counts(3), Size(35e-6), Target(5000, 2)}) {
      TiledStats ts;
      auto got = DiscriminateTiled(wall.points, o, t, &ts);
      ASSERT_TRUE(got.ok());
      EXPECT_EQ(Diff(*want, *got), "") << "boundary=" << include_boundary << " tiles=" << ts.tiles;
      std::printf(
          "200x200 boundary=%d tiles=%d points/tile-sum=%zu contacts=%zu "
          "boundary_contacts=%zu graspable_points[d0]=%zu untiled %.3fs tiled %.3fs\n",
          include_boundary, ts.tiles, ts.tile_points, got->contacts.contacts.size(),
          got->contacts.stats.boundary_contacts, got->directions[0].graspable_points.size(),
          want->summary.total_s, got->summary.total_s);
    }
  }
}

TEST(TiledDiscriminator, FootprintRectangleEqualsUntiled) {
  const PointPatch wall = Wall200();
  DiscriminatorOptions o = Options(10e-6, 40, false);
  o.footprint = FootprintRect{100e-6, 600e-6, 50e-6, 700e-6};
  auto want = Discriminate(wall.points, o);
  ASSERT_TRUE(want.ok());
  for (const TilingOptions& t : {Counts(3), Size(35e-6)}) {
    auto got = DiscriminateTiled(wall.points, o, t);
    ASSERT_TRUE(got.ok());
    EXPECT_EQ(Diff(*want, *got), "");
  }
  for (CaseKind kind : kKinds) {
    const test_support::OracleCase c = MakeOracleCase(kind, 4);
    DiscriminatorOptions oc = Options(10e-6, 40, false);
    oc.footprint = FootprintRect{4e-6, 30e-6, 2e-6, 28e-6};
    auto w = Discriminate(c.points, oc);
    auto g = DiscriminateTiled(c.points, oc, Counts(3));
    ASSERT_TRUE(w.ok() && g.ok());
    EXPECT_EQ(Diff(*w, *g), "") << c.name;
  }
}

// Proof that the comparison discriminates: without a halo, triangles and
// blockers across tile edges are missed, and Diff must notice.
TEST(TiledDiscriminator, ZeroHaloIsDetectedAsDifferent) {
  const PointPatch wall = Wall200();
  const DiscriminatorOptions o = Options(10e-6, 40, false);
  auto want = Discriminate(wall.points, o);
  ASSERT_TRUE(want.ok());
  for (TilingOptions t : {Counts(3), Size(35e-6)}) {
    t.halo_override_m = 0;
    auto got = DiscriminateTiled(wall.points, o, t);
    ASSERT_TRUE(got.ok());
    EXPECT_NE(Diff(*want, *got), "");
    // And a halo well below 2r is still caught.
    t.halo_override_m = 8e-6;
    got = DiscriminateTiled(wall.points, o, t);
    ASSERT_TRUE(got.ok());
    EXPECT_NE(Diff(*want, *got), "");
  }
  int detected = 0;
  for (CaseKind kind : kKinds) {
    const test_support::OracleCase c = MakeOracleCase(kind, 2);
    const DiscriminatorOptions oc = Options(10e-6, 40, false);
    auto w = Discriminate(c.points, oc);
    TilingOptions t = Counts(3);
    t.halo_override_m = 0;
    auto g = DiscriminateTiled(c.points, oc, t);
    ASSERT_TRUE(w.ok() && g.ok());
    detected += Diff(*w, *g) != "";
  }
  EXPECT_GE(detected, 5);
}

TEST(TiledDiscriminator, LayoutOwnsEveryPointOnce) {
  const PointPatch wall = Wall200();
  const TileLayout layout = TileLayout::FromSize(wall.points, 35e-6, 35e-6, ExactHalo(10e-6, 1e-9));
  EXPECT_GT(layout.tile_count(), 400);
  const auto tiles = AssignTilePoints(wall.points, layout);
  std::vector<int> owners(wall.size(), 0);
  for (const auto& t : tiles) {
    for (std::size_t i = 0; i < t.global.size(); ++i) {
      if (i > 0) {
        EXPECT_LT(t.global[i - 1], t.global[i]);
      }
      owners[t.global[i]] += t.core[i];
    }
  }
  for (int n : owners) ASSERT_EQ(n, 1);
}

TEST(TiledDiscriminator, TargetPointsShapesTheGrid) {
  const PointPatch wall = Wall200();  // square
  const TileLayout square = TileLayout::FromTargetPoints(wall.points, 10000, 0);
  EXPECT_EQ(square.nx, 2);
  EXPECT_EQ(square.ny, 2);
  std::vector<Eigen::Vector3d> strip;
  for (int i = 0; i < 1000; ++i) strip.emplace_back(i * 1e-6, (i % 10) * 1e-6, 0);
  const TileLayout wide = TileLayout::FromTargetPoints(strip, 100, 0);
  EXPECT_EQ(wide.tile_count() >= 10, true);
  EXPECT_GT(wide.nx, wide.ny);
  const TileLayout one = TileLayout::FromTargetPoints(strip, 5000, 0);
  EXPECT_EQ(one.tile_count(), 1);
}

// The work of one tile as a server does it (grasp.v1 TileSpec): only
// triangles whose first vertex is owned, and the errors name the problem.
TEST(TiledDiscriminator, FindOwnedContactsKeepsOwnedTrianglesOnly) {
  const PointPatch c = Wall200();
  DiscriminatorOptions o = Options(10e-6, 40, false);
  auto all = FindContacts(c.points, o);
  ASSERT_TRUE(all.ok());
  ASSERT_GT(all->contacts.size(), 1000u);
  std::vector<bool> owned(c.points.size(), false);
  for (std::size_t i = 0; i < owned.size(); i += 2) owned[i] = true;

  auto no_footprint = FindOwnedContacts(c.points, owned, o);
  ASSERT_FALSE(no_footprint.ok());
  EXPECT_NE(no_footprint.status().message().find("footprint"), std::string::npos);

  auto plan = PlanTiles(c.points, o, Counts(1));
  ASSERT_TRUE(plan.ok());
  o.footprint = plan->tile_options.footprint;
  auto short_mask = FindOwnedContacts(c.points, std::vector<bool>(3, true), o);
  ASSERT_FALSE(short_mask.ok());
  EXPECT_NE(short_mask.status().message().find("3 ownership flags"), std::string::npos);

  auto kept = FindOwnedContacts(c.points, owned, o);
  ASSERT_TRUE(kept.ok());
  std::size_t want = 0;
  for (const Contact& k : all->contacts) want += owned[k.triangle[0]];
  EXPECT_EQ(kept->contacts.size(), want);
  for (const Contact& k : kept->contacts) EXPECT_TRUE(owned[k.triangle[0]]);
  EXPECT_GT(want, 0u);
  EXPECT_LT(want, all->contacts.size());
}

TEST(TiledDiscriminator, RejectsBadInput) {
  std::vector<Eigen::Vector3d> pts(5, Eigen::Vector3d::Zero());
  pts[3].x() = NAN;
  auto r = DiscriminateTiled(pts, Options(10e-6, 40, false), Counts(2));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().ToString().find("point 3"), std::string::npos);
  pts[2].y() = -1e60;
  r = DiscriminateTiled(pts, Options(10e-6, 40, false), Counts(2));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("point 2 has a coordinate beyond"), std::string::npos)
      << r.status().message();
  pts[2].y() = 0;
  pts[3].x() = 0;
  TilingOptions bad = Counts(0);
  EXPECT_FALSE(DiscriminateTiled(pts, Options(10e-6, 40, false), bad).ok());
  auto zero_threads = DiscriminateTiled(pts, Options(10e-6, 40, false), Target(2, 0));
  ASSERT_FALSE(zero_threads.ok());
  EXPECT_NE(zero_threads.status().message().find("concurrent_tiles"), std::string::npos);
}

}  // namespace
}  // namespace clawplan
