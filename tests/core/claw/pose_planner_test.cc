// Pose planner on constructed walls with a known answer.
#include "clawplan/claw/pose_planner.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "claw_test_walls.h"
#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/synth/synthetic_wall.h"

namespace clawplan {
namespace {

using claw_test_walls::FrameWall;
using claw_test_walls::RotateWall;
using claw_test_walls::SmallClaw;
using claw_test_walls::TwoBandWall;

constexpr double kUp = 58e-6, kDown = -58e-6;  // the two ledge faces
constexpr double kR = 10e-6;                   // tip radius of SmallClaw
constexpr double kDeg = std::numbers::pi / 180;

PosePlannerOptions SmallOptions() {
  PosePlannerOptions o;
  o.position_step_m = 4e-6;
  o.nms_min_distance_m = 20e-6;
  o.top_k = 3;
  o.num_threads = 2;
  return o;
}

// Every caught upper hook rests on the upward-facing face at `up`, every
// caught lower hook on the downward-facing face at `down` (ball centres
// within a tip radius of the face, on the open side), within stroke.
void ExpectCatchesOnBands(const ClawPose& p, const ClawModel& claw, double up, double down,
                          double yaw = 0) {
  const double c = std::cos(-yaw), s = std::sin(-yaw);
  auto v = [&](const Eigen::Vector3d& q) { return s * q.x() + c * q.y(); };  // unrotated y
  for (int k = 0; k < 2; ++k) {
    const SecondaryClawResult& sc = p.claws[k];
    EXPECT_EQ(sc.caught_hooks, claw.claws[k].hook_count) << SecondaryClawName(sc.id);
    for (const HookResult& h : sc.hooks) {
      if (!h.contact.caught) continue;
      EXPECT_GE(h.contact.travel_m, 0);
      EXPECT_LE(h.contact.travel_m, claw.stroke_m);
      EXPECT_NEAR(h.stroke_reserve_m, claw.stroke_m - h.contact.travel_m, 1e-15);
      EXPECT_GE(h.angle_margin_rad, 0);
      const double y = v(h.contact.contact_centre);
      if (k == 0) {
        EXPECT_GT(y, up) << "upper hook " << h.hook;
        EXPECT_LT(y, up + kR + 1e-6) << "upper hook " << h.hook;
      } else {
        EXPECT_LT(y, down) << "lower hook " << h.hook;
        EXPECT_GT(y, down - kR - 1e-6) << "lower hook " << h.hook;
      }
    }
  }
}

TEST(PosePlanner, TwoBandWallBestPoseCatchesOnBothBands) {
  const ClawModel claw = SmallClaw();
  const PointPatch wall = TwoBandWall(72, kUp, kDown);
  Result<PosePlan> plan = PlanClawPoses(wall.points, claw, SmallOptions());
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  ASSERT_FALSE(plan->poses.empty()) << plan->summary.reason;
  EXPECT_TRUE(plan->summary.reason.empty());
  EXPECT_EQ(plan->poses.size(), 3u);
  for (const ClawPose& p : plan->poses) {
    EXPECT_TRUE(p.feasible);
    EXPECT_FALSE(p.partial_coverage);
    EXPECT_EQ(p.claws_catching, 2);  // left/right find nothing on horizontal bands
    EXPECT_EQ(p.caught_hooks, 6);
    ExpectCatchesOnBands(p, claw, kUp, kDown);
    // Balanced between the bands (stroke reserve is a maximin): the centre
    // is within one step of the midpoint y = 0.
    EXPECT_LE(std::abs(p.y_m), 4e-6 + 1e-12);
    EXPECT_DOUBLE_EQ(p.holding.holding_force_n, claw.driving_force_n);
    EXPECT_NEAR(p.holding.max_wall_acceleration_mps2,
                claw.driving_force_n / claw.mass_kg - kStandardGravityMps2, 1e-9);
    EXPECT_TRUE(p.infeasible_reason.empty());
  }
  // NMS: kept poses are at least 20 µm apart.
  for (std::size_t a = 0; a < plan->poses.size(); ++a) {
    for (std::size_t b = a + 1; b < plan->poses.size(); ++b) {
      EXPECT_GE(std::hypot(plan->poses[a].x_m - plan->poses[b].x_m,
                           plan->poses[a].y_m - plan->poses[b].y_m),
                20e-6);
    }
  }
}

TEST(PosePlanner, MovingTheBandsMovesThePoseByTheSameAmount) {
  const ClawModel claw = SmallClaw();
  const PosePlannerOptions o = SmallOptions();
  Result<PosePlan> a = PlanClawPoses(TwoBandWall(72, kUp, kDown).points, claw, o);
  for (double shift : {12e-6, -8e-6}) {
    Result<PosePlan> b = PlanClawPoses(TwoBandWall(72, kUp + shift, kDown + shift).points, claw, o);
    ASSERT_TRUE(a.ok() && b.ok());
    ASSERT_FALSE(a->poses.empty());
    ASSERT_EQ(a->poses.size(), b->poses.size());
    for (std::size_t i = 0; i < a->poses.size(); ++i) {
      EXPECT_NEAR(b->poses[i].y_m - a->poses[i].y_m, shift, 1e-12) << i;
      EXPECT_NEAR(b->poses[i].x_m, a->poses[i].x_m, 1e-12) << i;
      EXPECT_NEAR(b->poses[i].min_stroke_reserve_m, a->poses[i].min_stroke_reserve_m, 1e-12);
      ExpectCatchesOnBands(b->poses[i], claw, kUp + shift, kDown + shift);
    }
  }
}

TEST(PosePlanner, FlatWallHasNoFeasiblePoseAndSaysWhy) {
  PlaneWallOptions po;
  po.nx = po.ny = 72;
  const PointPatch flat = MakePlaneWall(po);
  Result<PosePlan> plan = PlanClawPoses(flat.points, SmallClaw(), SmallOptions());
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();  // an answer, not an error
  EXPECT_TRUE(plan->poses.empty());
  EXPECT_EQ(plan->summary.feasible_poses, 0u);
  EXPECT_GT(plan->summary.poses_evaluated, 0u);
  EXPECT_NE(plan->summary.reason.find("no graspable ground for the upper and lower claws"),
            std::string::npos)
      << plan->summary.reason;
}

TEST(PosePlanner, OnlyAnUpwardLedgeNamesTheLowerClaw) {
  // The lower ridge moved far below anything the lower claw can reach.
  const PointPatch wall = TwoBandWall(72, kUp, -500e-6);
  Result<PosePlan> plan = PlanClawPoses(wall.points, SmallClaw(), SmallOptions());
  ASSERT_TRUE(plan.ok());
  EXPECT_TRUE(plan->poses.empty());
  EXPECT_EQ(plan->summary.reason, "no graspable ground for the lower claw within stroke");
}

TEST(PosePlanner, ReturnInfeasibleGivesDiagnosticPoses) {
  const PointPatch wall = TwoBandWall(72, kUp, -500e-6);
  PosePlannerOptions o = SmallOptions();
  o.return_infeasible = true;
  Result<PosePlan> plan = PlanClawPoses(wall.points, SmallClaw(), o);
  ASSERT_TRUE(plan.ok());
  ASSERT_FALSE(plan->poses.empty());
  EXPECT_FALSE(plan->poses[0].feasible);
  EXPECT_EQ(plan->poses[0].claws[0].caught_hooks, 3);
  EXPECT_EQ(plan->poses[0].infeasible_reason, "the lower claw catches too few hooks");
}

TEST(PosePlanner, WeakDrivingForceIsInfeasibleWithHoldingReason) {
  ClawModel claw = SmallClaw();
  claw.driving_force_n = 5;  // < 0.431 kg * g * 2 = 8.45 N
  Result<PosePlan> plan = PlanClawPoses(TwoBandWall(72, kUp, kDown).points, claw, SmallOptions());
  ASSERT_TRUE(plan.ok());
  EXPECT_TRUE(plan->poses.empty());
  EXPECT_EQ(plan->summary.reason.rfind("holding force too low", 0), 0u) << plan->summary.reason;
}

TEST(PosePlanner, RotatingTheWallRotatesTheBestPose) {
  const ClawModel claw = SmallClaw();
  PosePlannerOptions o = SmallOptions();
  o.yaw_min_rad = -30 * kDeg;
  o.yaw_max_rad = 30 * kDeg;
  o.yaw_step_rad = 5 * kDeg;
  o.position_range = PositionRange{-40e-6, 40e-6, -40e-6, 40e-6};
  o.top_k = 1;
  // A frame of four ridges: at the aligned yaw all four claws catch, so
  // the alignment wins on stroke reserve (on two horizontal bands alone a
  // pose turned ~45° would win by letting the left/right claws catch too).
  const PointPatch base = FrameWall(100, kUp);
  Result<PosePlan> ref = PlanClawPoses(base.points, claw, o);
  ASSERT_TRUE(ref.ok());
  ASSERT_EQ(ref->poses.size(), 1u) << ref->summary.reason;
  EXPECT_NEAR(ref->poses[0].yaw_rad, 0, 1e-12);
  EXPECT_EQ(ref->poses[0].claws_catching, 4);
  for (double yaw_deg : {15.0, -20.0, 7.0}) {
    const double yaw = yaw_deg * kDeg;
    PointPatch wall = base;
    RotateWall(wall, yaw);
    Result<PosePlan> plan = PlanClawPoses(wall.points, claw, o);
    ASSERT_TRUE(plan.ok());
    ASSERT_EQ(plan->poses.size(), 1u) << plan->summary.reason;
    const ClawPose& p = plan->poses[0];
    EXPECT_LE(std::abs(p.yaw_rad - yaw), 5 * kDeg + 1e-9) << yaw_deg;
    // The centre's distance along the rotated "up" axis matches the
    // unrotated best pose's y within a position step (+ the yaw error's
    // effect on where the hooks land, bounded by another step).
    const double v = -std::sin(yaw) * p.x_m + std::cos(yaw) * p.y_m;
    EXPECT_NEAR(v, ref->poses[0].y_m, 2 * 4e-6 + 1e-12) << yaw_deg;
    const double u = std::cos(yaw) * p.x_m + std::sin(yaw) * p.y_m;
    EXPECT_NEAR(u, ref->poses[0].x_m, 2 * 4e-6 + 1e-12) << yaw_deg;
    EXPECT_EQ(p.claws_catching, 4);
    ExpectCatchesOnBands(p, claw, kUp, kDown, yaw);
    std::printf("wall yaw %.1f deg -> best yaw %.1f deg at (%.1f, %.1f) um\n", yaw_deg,
                p.yaw_rad / kDeg, p.x_m * 1e6, p.y_m * 1e6);
  }
}

bool SamePoses(const PosePlan& a, const PosePlan& b) {
  if (a.poses.size() != b.poses.size() || a.summary.reason != b.summary.reason) return false;
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    const ClawPose &p = a.poses[i], &q = b.poses[i];
    if (p.x_m != q.x_m || p.y_m != q.y_m || p.yaw_rad != q.yaw_rad ||
        p.min_stroke_reserve_m != q.min_stroke_reserve_m ||
        p.min_angle_margin_rad != q.min_angle_margin_rad || p.caught_hooks != q.caught_hooks)
      return false;
    for (int k = 0; k < kSecondaryClawCount; ++k) {
      for (std::size_t h = 0; h < p.claws[k].hooks.size(); ++h) {
        const HookCatch &x = p.claws[k].hooks[h].contact, &y = q.claws[k].hooks[h].contact;
        if (x.caught != y.caught || x.triangle != y.triangle || x.travel_m != y.travel_m)
          return false;
      }
    }
  }
  return true;
}

TEST(PosePlanner, DeterministicAcrossRunsAndThreadCounts) {
  RoughWallOptions ro;
  ro.nx = ro.ny = 72;
  ro.rms_height_m = 15e-6;
  ro.correlation_length_m = 12e-6;
  const PointPatch rough = MakeGaussianRoughWall(ro);
  PosePlannerOptions o = SmallOptions();
  o.return_infeasible = true;
  o.top_k = 5;
  o.yaw_min_rad = -10 * kDeg;
  o.yaw_max_rad = 10 * kDeg;
  Result<PosePlan> a = PlanClawPoses(rough.points, SmallClaw(), o);
  o.num_threads = 1;
  Result<PosePlan> b = PlanClawPoses(rough.points, SmallClaw(), o);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_FALSE(a->poses.empty());
  EXPECT_TRUE(SamePoses(*a, *b));
  Result<PosePlan> c = PlanClawPoses(rough.points, SmallClaw(), o);
  ASSERT_TRUE(c.ok());
  EXPECT_TRUE(SamePoses(*a, *c));
  // Ranking order is non-increasing in the documented keys.
  for (std::size_t i = 1; i < a->poses.size(); ++i) {
    EXPECT_GE(a->poses[i - 1].feasible, a->poses[i].feasible);
  }
}

TEST(PosePlanner, ReusesGivenContacts) {
  const ClawModel claw = SmallClaw();
  const PointPatch wall = TwoBandWall(72, kUp, kDown);
  DiscriminatorOptions d;
  d.hook_radius_m = claw.hook_tip_radius_m;
  Result<ContactSet> contacts = FindContacts(wall.points, d);
  ASSERT_TRUE(contacts.ok());
  Result<PosePlan> a = PlanClawPosesWithContacts(wall.points, *contacts, claw, SmallOptions());
  Result<PosePlan> b = PlanClawPoses(wall.points, claw, SmallOptions());
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_TRUE(SamePoses(*a, *b));
  EXPECT_EQ(a->summary.contacts_s, 0);
}

TEST(PosePlanner, CoverageDropsOrFlagsPosesLeavingTheScan) {
  const ClawModel claw = SmallClaw();
  const PointPatch wall = TwoBandWall(72, kUp, kDown);
  PosePlannerOptions o = SmallOptions();
  Result<PosePlan> full = PlanClawPoses(wall.points, claw, o);
  o.allow_partial_coverage = true;
  Result<PosePlan> partial = PlanClawPoses(wall.points, claw, o);
  ASSERT_TRUE(full.ok() && partial.ok());
  EXPECT_LT(full->summary.poses_covered, full->summary.poses_searched);
  EXPECT_EQ(full->summary.poses_evaluated, full->summary.poses_covered);
  EXPECT_EQ(partial->summary.poses_evaluated, partial->summary.poses_searched);
  // Fully covered poses still rank first.
  ASSERT_FALSE(partial->poses.empty());
  EXPECT_FALSE(partial->poses[0].partial_coverage);
  // A range outside the scan: nothing covered, an answer with a reason.
  o.allow_partial_coverage = false;
  o.position_range = PositionRange{1e-3, 1.1e-3, 1e-3, 1.1e-3};
  Result<PosePlan> outside = PlanClawPoses(wall.points, claw, o);
  ASSERT_TRUE(outside.ok());
  EXPECT_TRUE(outside->poses.empty());
  EXPECT_NE(outside->summary.reason.find("inside the scanned area"), std::string::npos);
}

TEST(PosePlanner, RejectsBadOptionsNamingTheField) {
  const PointPatch wall = TwoBandWall(20, 10e-6, -10e-6);
  auto expect_field = [&](PosePlannerOptions o, const char* field) {
    Result<PosePlan> r = PlanClawPoses(wall.points, SmallClaw(), o);
    ASSERT_FALSE(r.ok()) << field;
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(r.status().message().find(field), std::string::npos) << r.status().message();
  };
  PosePlannerOptions o;
  o.position_step_m = -1;
  expect_field(o, "position_step_m");
  o = {};
  o.yaw_min_rad = 1;
  expect_field(o, "yaw_max_rad");
  o = {};
  o.yaw_max_rad = 0.5;
  o.yaw_step_rad = 0;
  expect_field(o, "yaw_step_rad");
  o = {};
  o.yaw_min_rad = -4;
  expect_field(o, "yaw_min_rad");
  o = {};
  o.lateral_tolerance_m = NAN;
  expect_field(o, "lateral_tolerance_m");
  o = {};
  o.min_longitudinal_hooks = 0;
  expect_field(o, "min_longitudinal_hooks");
  o = {};
  o.safety_factor = 0.5;
  expect_field(o, "safety_factor");
  o = {};
  o.coverage_cell_m = -1;
  expect_field(o, "coverage_cell_m");
  o = {};
  o.top_k = 0;
  expect_field(o, "top_k");
  o = {};
  o.nms_min_distance_m = -1;
  expect_field(o, "nms_min_distance_m");
  o = {};
  o.max_poses = 0;
  expect_field(o, "max_poses");
  o = {};
  o.num_threads = -1;
  expect_field(o, "num_threads");
  o = {};
  o.discriminator_tolerance = 1;
  expect_field(o, "discriminator_tolerance");
  o = {};
  o.position_range = PositionRange{1, 0, 0, 1};
  expect_field(o, "position_range.x_min");
  o = {};
  o.position_range = PositionRange{0, 1, 0, INFINITY};
  expect_field(o, "position_range");
  // A bad claw is rejected before any work.
  ClawModel claw = SmallClaw();
  claw.stroke_m = 0;
  Result<PosePlan> r = PlanClawPoses(wall.points, claw, PosePlannerOptions{});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("stroke_m"), std::string::npos);
}

TEST(PosePlanner, TooManyPosesIsResourceExhausted) {
  PosePlannerOptions o = SmallOptions();
  o.max_poses = 10;
  Result<PosePlan> r = PlanClawPoses(TwoBandWall(20, 10e-6, -10e-6).points, SmallClaw(), o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kResourceExhausted);
  EXPECT_NE(r.status().message().find("max_poses"), std::string::npos);
}

TEST(PosePlanner, CancelStops) {
  PosePlannerOptions o = SmallOptions();
  o.should_stop = [] { return true; };
  Result<PosePlan> r = PlanClawPoses(TwoBandWall(20, 10e-6, -10e-6).points, SmallClaw(), o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kCancelled);
}

// Timing on a 300 x 300 rough wall, yaw 0 and +-30° in 5° steps (13 yaws),
// relative to the discrimination (FindContacts) time. Prints, asserts only
// that it ran.
TEST(PosePlanner, TimingOn300x300RoughWall) {
  RoughWallOptions ro;
  ro.nx = ro.ny = 300;
  ro.rms_height_m = 15e-6;
  ro.correlation_length_m = 12e-6;
  const PointPatch rough = MakeGaussianRoughWall(ro);
  PosePlannerOptions o;
  o.position_step_m = 4e-6;
  o.nms_min_distance_m = 20e-6;
  o.yaw_min_rad = -30 * kDeg;
  o.yaw_max_rad = 30 * kDeg;
  o.yaw_step_rad = 5 * kDeg;
  o.num_threads = 2;
  Result<PosePlan> plan = PlanClawPoses(rough.points, SmallClaw(), o);
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  const PosePlannerSummary& s = plan->summary;
  std::printf(
      "300x300 rough, %d yaws: contacts %zu, poses searched %zu covered %zu feasible %zu, "
      "returned %zu\n  FindContacts %.3f s, EvaluateGrasp x%d %.3f s, sweeps+ranking %.3f s, "
      "total %.3f s (planning/discrimination = %.2f)\n",
      s.yaws, s.contacts, s.poses_searched, s.poses_covered, s.feasible_poses, plan->poses.size(),
      s.contacts_s, 4 * s.yaws, s.grasp_s, s.sweep_s, s.total_s,
      (s.grasp_s + s.sweep_s) / s.contacts_s);
}

// Regression input:
// tests/fuzz/regressions/analyze_request_fuzzer/contact_finder_ring_overflow.pb.
// The pose count must be checked against max_poses before it becomes a
// size_t and before the yaws are listed: a tiny yaw step over a full turn
// means ~6e9 yaws (tens of GB in a vector), and converting a count beyond
// 2^64 to size_t would be undefined.
TEST(PosePlanner, TinyYawStepIsRefusedBeforeListingTheYaws) {
  PosePlannerOptions o = SmallOptions();
  o.yaw_min_rad = -std::numbers::pi;
  o.yaw_max_rad = std::numbers::pi;
  o.yaw_step_rad = 1e-9;  // 6.3e9 yaws
  const auto start = std::chrono::steady_clock::now();
  Result<PosePlan> plan = PlanClawPoses(TwoBandWall(24, kUp, kDown).points, SmallClaw(), o);
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.status().code(), StatusCode::kResourceExhausted);
  EXPECT_NE(plan.status().message().find("exceeds PosePlannerOptions.max_poses"), std::string::npos)
      << plan.status().message();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30);
}

TEST(PosePlanner, PoseCountBeyondTwoToThe64IsRefused) {
  PosePlannerOptions o = SmallOptions();
  o.position_step_m = 1e-300;  // ~1e295 centres per axis
  o.yaw_min_rad = 0;
  o.yaw_max_rad = 1;
  o.yaw_step_rad = 1e-300;
  Result<PosePlan> plan = PlanClawPoses(TwoBandWall(24, kUp, kDown).points, SmallClaw(), o);
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.status().code(), StatusCode::kResourceExhausted);
}

// Regression input:
// tests/fuzz/regressions/analyze_request_fuzzer/coverage_segment_nan_length.pb.
// 10,000 hooks 1e308 m apart put rest positions at +-Inf; the coverage
// test must not convert a NaN segment length's sample count to int
// (undefined), nor sample ~2^31 points for a merely huge one.
TEST(PosePlanner, HooksAtOverflowingPositionsAreSimplyUncovered) {
  ClawModel claw = SmallClaw();
  claw.claws[0].hook_count = 10000;
  claw.claws[0].hook_spacing_m = 1e308;
  const auto start = std::chrono::steady_clock::now();
  Result<PosePlan> plan = PlanClawPoses(TwoBandWall(24, kUp, kDown).points, claw, SmallOptions());
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 60);
}

// Regression input:
// tests/fuzz/regressions/plan_grasp_request_fuzzer/ranking_huge_stroke_quantise.pb.
// A stroke of 1e300 m gives stroke reserves whose 1e-9 quantisation is out
// of int64's range; negating INT64_MIN would be undefined. Reserves
// saturate and the ranking does not negate.
TEST(PosePlanner, HugeStrokeRanksWithoutOverflow) {
  ClawModel claw = SmallClaw();
  claw.stroke_m = 1e300;
  Result<PosePlan> plan = PlanClawPoses(TwoBandWall(24, kUp, kDown).points, claw, SmallOptions());
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  Result<PosePlan> again = PlanClawPoses(TwoBandWall(24, kUp, kDown).points, claw, SmallOptions());
  ASSERT_TRUE(again.ok());
  ASSERT_EQ(plan->poses.size(), again->poses.size());
  for (std::size_t i = 0; i < plan->poses.size(); ++i) {
    EXPECT_EQ(plan->poses[i].x_m, again->poses[i].x_m);
    EXPECT_EQ(plan->poses[i].y_m, again->poses[i].y_m);
  }
}

}  // namespace
}  // namespace clawplan
