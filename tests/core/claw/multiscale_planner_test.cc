// The multi-scale planner (pose_planner.h, PlanClawPoses(PlanningScene)):
// a claw-scale scan plus fine patches.
#include <cmath>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "claw_test_walls.h"
#include "clawplan/claw/pose_planner.h"
#include "clawplan/synth/synthetic_wall.h"

namespace clawplan {
namespace {

using claw_test_walls::FineTexture;  // 97 x 97 at 4 µm, RMS 7 µm, correlation 30 µm
using claw_test_walls::SmallClaw;
using ::testing::HasSubstr;

constexpr double kDeg = 3.141592653589793 / 180;

// A flat claw-scale scan over the same square at 24 µm (no pair within
// 2 r = 20 µm, so it resolves no contact).
PointPatch FlatClawScale(std::size_t n = 17, double spacing = 24e-6) {
  PlaneWallOptions o;
  o.nx = o.ny = n;
  o.spacing_m = spacing;
  return MakePlaneWall(o);
}

PosePlannerOptions Options() {
  PosePlannerOptions o;
  o.num_threads = 2;
  o.return_infeasible = true;
  o.nms_min_distance_m = kNoMinimumSeparation;
  return o;
}

bool SameCatch(const HookCatch& a, const HookCatch& b) {
  return a.caught == b.caught && a.travel_m == b.travel_m && a.theta_rad == b.theta_rad &&
         a.triangle == b.triangle && a.lateral_offset_m == b.lateral_offset_m;
}

TEST(MultiScalePlanner, WithoutFinePatchesItIsTheSingleCloudPlanner) {
  const PointPatch wall = claw_test_walls::FrameWall(100, 62e-6);
  PosePlannerOptions o = Options();
  o.yaw_min_rad = -10 * kDeg;
  o.yaw_max_rad = 10 * kDeg;
  o.top_k = 8;
  Result<PosePlan> single = PlanClawPoses(wall.points, SmallClaw(), o);
  PlanningScene scene;
  scene.claw_scale = wall.points;
  Result<PosePlan> multi = PlanClawPoses(scene, SmallClaw(), o);
  ASSERT_TRUE(single.ok() && multi.ok());
  ASSERT_EQ(single->poses.size(), multi->poses.size());
  for (std::size_t i = 0; i < single->poses.size(); ++i) {
    const ClawPose& a = single->poses[i];
    const ClawPose& b = multi->poses[i];
    EXPECT_EQ(a.x_m, b.x_m);
    EXPECT_EQ(a.y_m, b.y_m);
    EXPECT_EQ(a.yaw_rad, b.yaw_rad);
    EXPECT_EQ(a.feasible, b.feasible);
    EXPECT_EQ(a.feasible_probability, a.feasible ? 1 : 0);
    for (int k = 0; k < kSecondaryClawCount; ++k) {
      for (std::size_t h = 0; h < a.claws[k].hooks.size(); ++h) {
        EXPECT_TRUE(SameCatch(a.claws[k].hooks[h].contact, b.claws[k].hooks[h].contact));
        EXPECT_EQ(b.claws[k].hooks[h].source, CatchSource::kScan);
      }
    }
  }
  EXPECT_EQ(multi->summary.fine_patches, 0u);
}

// A hook path inside a fine patch is swept exactly: the same catch as the
// single-cloud planner on the patch's points.
TEST(MultiScalePlanner, HookPathsInsideAFinePatchAreTheSingleCloudAnswer) {
  const PointPatch fine = FineTexture(21);
  const PointPatch coarse = FlatClawScale();
  const ClawModel claw = SmallClaw();
  PlanningScene scene;
  scene.claw_scale = coarse.points;
  scene.fine_patches.push_back({"texture", fine.points});
  int exact = 0, compared = 0;
  for (double cx : {-40e-6, 0.0, 36e-6}) {
    for (double cy : {-32e-6, 0.0, 28e-6}) {
      PosePlannerOptions o = Options();
      o.position_range = PositionRange{cx, cx, cy, cy};
      o.top_k = 1;
      Result<PosePlan> single = PlanClawPoses(fine.points, claw, o);
      Result<PosePlan> multi = PlanClawPoses(scene, claw, o);
      ASSERT_TRUE(single.ok()) << single.status().ToString();
      ASSERT_TRUE(multi.ok()) << multi.status().ToString();
      ASSERT_EQ(single->poses.size(), 1u);
      ASSERT_EQ(multi->poses.size(), 1u);
      for (int k = 0; k < kSecondaryClawCount; ++k) {
        for (std::size_t h = 0; h < single->poses[0].claws[k].hooks.size(); ++h) {
          const HookResult& a = single->poses[0].claws[k].hooks[h];
          const HookResult& b = multi->poses[0].claws[k].hooks[h];
          ++compared;
          if (b.source != CatchSource::kFinePatch) continue;
          ++exact;
          EXPECT_EQ(b.fine_patch, 0);
          EXPECT_TRUE(SameCatch(a.contact, b.contact))
              << SecondaryClawName(k) << " hook " << h << " at " << cx << ", " << cy;
          EXPECT_EQ(b.catch_probability, a.contact.caught ? 1 : 0);
        }
      }
    }
  }
  EXPECT_GT(exact, compared / 3) << exact << " of " << compared;
}

// Hooks outside the patch are estimated: probabilities strictly between 0
// and 1 with an interval around them, and poses rank by P(feasible).
TEST(MultiScalePlanner, HooksOutsideThePatchesAreEstimatedAndPosesRankByProbability) {
  // A 1 mm claw-scale square; the texture patch (0.384 mm) in its middle.
  const PointPatch coarse = FlatClawScale(43, 24e-6);
  const PointPatch fine = FineTexture(22);
  ClawModel claw = SmallClaw();
  claw.stroke_m = 60e-6;
  PlanningScene scene;
  scene.claw_scale = coarse.points;
  scene.fine_patches.push_back({"texture", fine.points});
  PosePlannerOptions o = Options();
  o.top_k = 20;
  Result<PosePlan> plan = PlanClawPoses(scene, claw, o);
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  ASSERT_FALSE(plan->poses.empty());
  EXPECT_EQ(plan->summary.fine_patches, 1u);
  EXPECT_GT(plan->summary.fine_patch_contacts, 0u);
  EXPECT_GT(plan->summary.catch_model.min_effective_sample_size, 0);
  int estimated = 0;
  for (std::size_t i = 0; i < plan->poses.size(); ++i) {
    const ClawPose& p = plan->poses[i];
    EXPECT_GE(p.feasible_probability, 0);
    EXPECT_LE(p.feasible_probability, 1);
    if (i > 0 && p.feasible == plan->poses[i - 1].feasible) {
      EXPECT_LE(p.feasible_probability, plan->poses[i - 1].feasible_probability + 1e-9);
    }
    for (const SecondaryClawResult& c : p.claws) {
      for (const HookResult& h : c.hooks) {
        if (h.source != CatchSource::kModel || h.contact.caught) continue;
        ++estimated;
        EXPECT_GT(h.catch_probability, 0);
        EXPECT_LT(h.catch_probability, 1);
        EXPECT_LE(h.catch_probability_low, h.catch_probability);
        EXPECT_GE(h.catch_probability_high, h.catch_probability);
        EXPECT_GT(h.model_travel_m, 0);
      }
    }
  }
  EXPECT_GT(estimated, 0);
}

TEST(MultiScalePlanner, BadFinePatchesAreNamed) {
  const PointPatch coarse = FlatClawScale();
  const ClawModel claw = SmallClaw();
  auto plan_with = [&](std::vector<FinePatch> patches) {
    PlanningScene scene;
    scene.claw_scale = coarse.points;
    scene.fine_patches = std::move(patches);
    return PlanClawPoses(scene, claw, Options()).status();
  };
  // Outside the claw-scale scan.
  PointPatch shifted = FineTexture(23, 40);
  for (Eigen::Vector3d& p : shifted.points) p.x() += 0.3e-3;
  Status s = plan_with({{"far", shifted.points}});
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("fine_patches[0] ('far'): points: x-y box"));
  EXPECT_THAT(s.message(), HasSubstr("not inside the claw-scale scan"));
  // Overlapping.
  const PointPatch a = FineTexture(24, 40), b = FineTexture(25, 40);
  s = plan_with({{"a", a.points}, {"b", b.points}});
  EXPECT_THAT(s.message(), HasSubstr("fine_patches[1] ('b'): points overlap fine_patches[0] ('a')"));
  // Too coarse for the tip radius: 24 µm spacing, no pair within 20 µm.
  const PointPatch coarse_patch = FlatClawScale(9, 24e-6);
  s = plan_with({{"coarse", coarse_patch.points}});
  EXPECT_THAT(s.message(), HasSubstr("fine_patches[0] ('coarse'): points: no two points lie within 2 r"));
  // NaN and too few points.
  PointPatch nan = FineTexture(26, 40);
  nan.points[17].z() = NAN;
  s = plan_with({{"nan", nan.points}});
  EXPECT_THAT(s.message(), HasSubstr("fine_patches[0] ('nan'): points[17] is not finite"));
  std::vector<Eigen::Vector3d> two = {{0, 0, 0}, {1e-6, 0, 0}};
  s = plan_with({{"", two}});
  EXPECT_THAT(s.message(), HasSubstr("fine_patches[0]: points: needs at least 3 points"));
  // Bad multi-scale options.
  PlanningScene scene;
  scene.claw_scale = coarse.points;
  scene.fine_patches.push_back({"t", a.points});
  PosePlannerOptions o = Options();
  o.min_feasible_probability = 0;
  EXPECT_THAT(PlanClawPoses(scene, claw, o).status().message(),
              HasSubstr("min_feasible_probability"));
}

}  // namespace
}  // namespace clawplan
