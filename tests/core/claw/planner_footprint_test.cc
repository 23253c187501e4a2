// The planner's footprint (pose_planner.h, PosePlannerOptions.footprint):
// with the occupancy footprint no hook catches over a hole in the scan.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "claw_test_walls.h"
#include "clawplan/claw/pose_planner.h"
#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/discriminator/occupancy_grid.h"
#include "clawplan/synth/synthetic_wall.h"

namespace clawplan {
namespace {

using claw_test_walls::SmallClaw;

constexpr double kDeg = 3.141592653589793 / 180;

PointPatch RoughWall() {
  RoughWallOptions o;
  o.nx = o.ny = 90;
  o.rms_height_m = 15e-6;
  o.correlation_length_m = 12e-6;
  o.seed = 4;
  return MakeGaussianRoughWall(o);
}

PosePlannerOptions Options(PlannerFootprint footprint) {
  PosePlannerOptions o;
  o.num_threads = 2;
  o.return_infeasible = true;
  o.top_k = 400;
  o.nms_min_distance_m = kNoMinimumSeparation;
  o.yaw_min_rad = -10 * kDeg;
  o.yaw_max_rad = 10 * kDeg;
  o.footprint = footprint;
  return o;
}

// Caught hooks whose contact centre lies within r of an empty cell of `grid`.
int CatchesOverMissingData(const PosePlan& plan, const OccupancyGrid& grid, double r) {
  int n = 0;
  for (const ClawPose& p : plan.poses) {
    for (const SecondaryClawResult& c : p.claws) {
      for (const HookResult& h : c.hooks) {
        if (h.contact.caught &&
            grid.NearEmptyCell(h.contact.contact_centre.x(), h.contact.contact_centre.y(), r)) {
          ++n;
        }
      }
    }
  }
  return n;
}

TEST(PlannerFootprint, NoHookCatchesOverAHoleWithTheOccupancyFootprint) {
  PointPatch wall = RoughWall();
  std::vector<Eigen::Vector3d> holed;
  for (const Eigen::Vector3d& p : wall.points) {
    if (std::hypot(p.x() - 20e-6, p.y() - 30e-6) > 45e-6) holed.push_back(p);
  }
  const ClawModel claw = SmallClaw();
  Result<PosePlan> bbox = PlanClawPoses(holed, claw, Options(PlannerFootprint::kBoundingBox));
  Result<PosePlan> occ = PlanClawPoses(holed, claw, Options(PlannerFootprint::kOccupancy));
  ASSERT_TRUE(bbox.ok() && occ.ok());
  ASSERT_FALSE(occ->poses.empty());
  EXPECT_EQ(occ->summary.footprint, PlannerFootprint::kOccupancy);
  EXPECT_GT(occ->summary.occupancy_cell_m, 0);
  EXPECT_GT(occ->summary.footprint_dropped_contacts, 0u);
  EXPECT_EQ(bbox->summary.footprint_dropped_contacts, 0u);
  // The planner filters the bounding-box contacts; what it keeps is what
  // FindContacts with the occupancy footprint of the same cell finds.
  DiscriminatorOptions d;
  d.hook_radius_m = claw.hook_tip_radius_m;
  d.theta_min_rad = claw.theta_min_rad;
  d.occupancy_cell_m = occ->summary.occupancy_cell_m;
  Result<ContactSet> direct = FindContacts(holed, d);
  ASSERT_TRUE(direct.ok());
  EXPECT_EQ(occ->summary.contacts, direct->contacts.size());
  EXPECT_EQ(bbox->summary.contacts, occ->summary.contacts + occ->summary.footprint_dropped_contacts);
  Result<OccupancyGrid> grid = OccupancyGrid::Build(holed, occ->summary.occupancy_cell_m);
  ASSERT_TRUE(grid.ok());
  const double r = claw.hook_tip_radius_m * (1 - 1e-9);
  // The bounding box lets balls that span the hole count; the occupancy
  // footprint drops every one of them.
  EXPECT_GT(CatchesOverMissingData(*bbox, *grid, r), 0);
  EXPECT_EQ(CatchesOverMissingData(*occ, *grid, r), 0);
}

TEST(PlannerFootprint, WithoutHolesBothFootprintsGiveTheSamePlan) {
  const PointPatch wall = RoughWall();
  const ClawModel claw = SmallClaw();
  Result<PosePlan> bbox = PlanClawPoses(wall.points, claw, Options(PlannerFootprint::kBoundingBox));
  Result<PosePlan> occ = PlanClawPoses(wall.points, claw, Options(PlannerFootprint::kOccupancy));
  ASSERT_TRUE(bbox.ok() && occ.ok());
  EXPECT_EQ(occ->summary.footprint_dropped_contacts, 0u);
  ASSERT_EQ(bbox->poses.size(), occ->poses.size());
  for (std::size_t i = 0; i < bbox->poses.size(); ++i) {
    EXPECT_EQ(bbox->poses[i].x_m, occ->poses[i].x_m);
    EXPECT_EQ(bbox->poses[i].y_m, occ->poses[i].y_m);
    EXPECT_EQ(bbox->poses[i].yaw_rad, occ->poses[i].yaw_rad);
    EXPECT_EQ(bbox->poses[i].caught_hooks, occ->poses[i].caught_hooks);
    EXPECT_EQ(bbox->poses[i].min_stroke_reserve_m, occ->poses[i].min_stroke_reserve_m);
  }
}

}  // namespace
}  // namespace clawplan
