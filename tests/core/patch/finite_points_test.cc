// DropNonFinitePoints and RunAnalysis with drop_non_finite: the kept points
// and their map back to the numbering as given, an organized cloud with NaN
// holes analysed like its finite points sent alone (and like the
// brute-force oracle), with every index mapped back.
#include "clawplan/finite_points.h"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "clawplan/pipeline/analysis.h"
#include "clawplan/synth/synthetic_wall.h"
#include "oracle/brute_force_discriminator.h"

namespace clawplan {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A 4 µm rough wall of nx x ny points (organized), with the points whose
// index is in `holes` made non-finite the ways a depth camera or a file
// does it.
PointPatch WallWithHoles(std::size_t nx, std::size_t ny, const std::vector<std::size_t>& holes) {
  RoughWallOptions o;
  o.nx = nx;
  o.ny = ny;
  o.seed = 11;
  PointPatch patch = MakeGaussianRoughWall(o);
  for (std::size_t k = 0; k < holes.size(); ++k) {
    Eigen::Vector3d& p = patch.points[holes[k]];
    switch (k % 3) {
      case 0:
        p = Eigen::Vector3d::Constant(kNaN);
        break;  // PCL's missing point
      case 1:
        p.z() = kInf;
        break;
      default:
        p.x() = -kInf;
        break;
    }
  }
  return patch;
}

std::vector<std::uint32_t> Mapped(const std::vector<std::uint32_t>& kept,
                                  const std::vector<std::uint32_t>& indices) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i : indices) out.push_back(kept[i]);
  return out;
}

TEST(DropNonFinitePoints, KeepsTheFinitePointsInOrderWithTheirIndices) {
  PointPatch patch = WallWithHoles(5, 4, {0, 7, 8, 19});
  ASSERT_TRUE(patch.organized());
  const PointPatch given = patch;
  EXPECT_EQ(CountFinitePoints(given.points), 16u);
  Result<FiniteSubset> kept = DropNonFinitePoints(patch);
  ASSERT_TRUE(kept.ok()) << kept.status().ToString();
  EXPECT_EQ(kept->received, 20u);
  EXPECT_EQ(kept->dropped(), 4u);
  ASSERT_EQ(kept->kept.size(), 16u);
  ASSERT_EQ(patch.size(), 16u);
  EXPECT_EQ(kept->kept.front(), 1u);
  EXPECT_EQ(kept->kept.back(), 18u);
  for (std::size_t i = 0; i < patch.size(); ++i) {
    EXPECT_EQ(patch.points[i], given.points[kept->kept[i]]) << i;
    if (i > 0) EXPECT_LT(kept->kept[i - 1], kept->kept[i]);
  }
  EXPECT_FALSE(patch.organized());  // the grid no longer matches
  EXPECT_EQ(patch.width, 0u);
  EXPECT_EQ(patch.origin, given.origin);
  EXPECT_EQ(ToReceivedIndex(kept->kept, 0), 1u);
  EXPECT_EQ(ToReceivedIndex({}, 5), 5u);
}

TEST(DropNonFinitePoints, NothingToDropLeavesThePatchAsItIs) {
  PointPatch patch = WallWithHoles(4, 4, {});
  const PointPatch given = patch;
  Result<FiniteSubset> kept = DropNonFinitePoints(patch);
  ASSERT_TRUE(kept.ok());
  EXPECT_EQ(kept->dropped(), 0u);
  EXPECT_EQ(patch.points, given.points);
  EXPECT_TRUE(patch.organized());
}

// The finite points of `with_holes`, as a patch of their own (unorganized,
// as a client that dropped them itself would send them).
PointPatch FiniteOnly(const PointPatch& with_holes) {
  PointPatch out;
  out.origin = with_holes.origin;
  for (const Eigen::Vector3d& p : with_holes.points) {
    if (p.allFinite()) out.points.push_back(p);
  }
  return out;
}

TEST(RunAnalysisDropNonFinite, HolesGiveTheFiniteSubsetsAnswerInTheNumberingAsGiven) {
  const std::vector<std::size_t> holes = {0, 3, 14, 15, 16, 27, 40, 41, 52, 63, 79};
  const PointPatch wall = WallWithHoles(10, 8, holes);
  AnalysisOptions options;
  options.discriminator.drag_directions = ClawDragDirections();
  options.compute_roughness = false;
  options.drop_non_finite = true;

  Result<AnalysisReport> dropped = RunAnalysis(wall, options);
  ASSERT_TRUE(dropped.ok()) << dropped.status().ToString();
  EXPECT_EQ(dropped->input_points, 80u);
  EXPECT_EQ(dropped->dropped_non_finite, holes.size());
  EXPECT_EQ(dropped->analysed.size(), 80u - holes.size());
  const std::vector<std::uint32_t>& kept = dropped->received_index;
  ASSERT_EQ(kept.size(), dropped->analysed.size());

  AnalysisOptions plain = options;
  plain.drop_non_finite = false;
  const PointPatch finite = FiniteOnly(wall);
  Result<AnalysisReport> alone = RunAnalysis(finite, plain);
  ASSERT_TRUE(alone.ok()) << alone.status().ToString();
  const oracle::OracleResult oracle =
      oracle::BruteForceDiscriminate(finite.points, options.discriminator);

  std::size_t graspable = 0;
  ASSERT_EQ(dropped->discrimination.directions.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const DirectionResult& d = dropped->discrimination.directions[k];
    EXPECT_EQ(d.graspable_points, alone->discrimination.directions[k].graspable_points);
    EXPECT_EQ(d.graspable_points, oracle.directions[k].graspable_points) << k;
    for (std::uint32_t i : Mapped(kept, d.graspable_points)) {
      ASSERT_LT(i, wall.size());
      EXPECT_TRUE(wall.points[i].allFinite()) << i;
    }
    graspable += d.graspable_points.size();
  }
  for (std::size_t j = 0; j < kept.size(); ++j) {
    EXPECT_EQ(dropped->analysed.points[j], wall.points[kept[j]]) << j;
  }
  EXPECT_GT(graspable, 0u) << "the wall should have graspable points";
}

TEST(RunAnalysisDropNonFinite, WithoutTheOptionTheFirstBadPointIsNamed) {
  const PointPatch wall = WallWithHoles(6, 6, {4, 9});
  AnalysisOptions options;
  Result<AnalysisReport> r = RunAnalysis(wall, options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("point 4 has a non-finite coordinate"), std::string::npos)
      << r.status().message();
}

TEST(RunAnalysisDropNonFinite, TooFewFinitePointsIsAnError) {
  std::vector<std::size_t> holes;
  for (std::size_t i = 0; i < 16; ++i) {
    if (i != 5 && i != 9) holes.push_back(i);
  }
  AnalysisOptions options;
  options.drop_non_finite = true;
  Result<AnalysisReport> r = RunAnalysis(WallWithHoles(4, 4, holes), options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(r.status().message(),
            "the cloud after dropping non-finite points has 2 points; the discriminator needs "
            "at least 3");
}

TEST(RunAnalysisDropNonFinite, CropOrResampleRenumberAsAlways) {
  const PointPatch wall = WallWithHoles(10, 10, {1, 2, 50});
  AnalysisOptions options;
  options.drop_non_finite = true;
  options.compute_roughness = false;
  options.crop = Rect{-1, 1, -1, 1};  // keeps every point
  Result<AnalysisReport> r = RunAnalysis(wall, options);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->dropped_non_finite, 3u);
  EXPECT_TRUE(r->received_index.empty());  // indices refer to r->analysed
  EXPECT_EQ(r->analysed.size(), 97u);
}

}  // namespace
}  // namespace clawplan
