#include "clawplan/claw/hook_sweep.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace clawplan {
namespace {

GraspableTriangle Tri(std::uint32_t a, double x, double y, double theta) {
  GraspableTriangle t;
  t.triangle = {a, a + 1, a + 2};
  t.centre = {x, y, 1};
  t.normal = {0, 1, 0};
  t.theta_rad = theta;
  return t;
}

TEST(HookSweep, CatchesFirstWithinToleranceAndStroke) {
  DirectionResult g;
  g.direction = {0, -1, 0};
  g.graspable_triangles = {Tri(0, 0.0, 11.0, 0.1),   // behind the rest position
                           Tri(3, 3.0, 8.0, 0.2),    // laterally out of tolerance
                           Tri(6, 0.5, 7.0, 0.3),    // the catch: travel 3
                           Tri(9, -0.2, 6.0, 0.4),   // farther (travel 4)
                           Tri(12, 0.0, -10.0, 0)};  // beyond the stroke
  const Eigen::Vector2d rest(0, 10), d(0, -1);
  for (const HookCatch& c :
       {SweepHook(g, d, rest, 8, 1), HookSweepIndex(g, d, 1).Sweep(rest, 8, 1)}) {
    ASSERT_TRUE(c.caught);
    EXPECT_DOUBLE_EQ(c.travel_m, 3);
    EXPECT_DOUBLE_EQ(std::abs(c.lateral_offset_m), 0.5);
    EXPECT_EQ(c.triangle[0], 6u);
    EXPECT_DOUBLE_EQ(c.theta_rad, 0.3);
  }
  EXPECT_FALSE(SweepHook(g, d, rest, 2.5, 1).caught);  // stroke too short
  EXPECT_FALSE(SweepHook(g, d, rest, 8, 0.1).caught);  // tolerance too tight
  EXPECT_NEAR(AngleMargin(0.3, 0.7), std::acos(-1) / 2 - 1.0, 1e-15);
}

TEST(HookSweep, TiesGoToSmallerLateralOffsetThenTriangle) {
  DirectionResult g;
  g.graspable_triangles = {Tri(20, 0.5, 7.0, 0), Tri(10, -0.5, 7.0, 0), Tri(5, 0.2, 7.0, 0)};
  HookCatch c = HookSweepIndex(g, {0, -1}, 0.3).Sweep({0, 10}, 8, 1);
  EXPECT_EQ(c.triangle[0], 5u);
  g.graspable_triangles.pop_back();
  c = HookSweepIndex(g, {0, -1}, 0.3).Sweep({0, 10}, 8, 1);
  EXPECT_EQ(c.triangle[0], 10u);
}

TEST(HookSweep, IndexMatchesLinearScanOnRandomData) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-100e-6, 100e-6);
  DirectionResult g;
  for (std::uint32_t i = 0; i < 3000; ++i) {
    g.graspable_triangles.push_back(Tri(3 * i, u(rng), u(rng), 0.01 * (i % 50)));
  }
  for (const Eigen::Vector2d& d :
       {Eigen::Vector2d(0, -1), Eigen::Vector2d(0.6, 0.8), Eigen::Vector2d(-1, 0.3)}) {
    const HookSweepIndex index(g, d, 7e-6);
    for (int k = 0; k < 500; ++k) {
      const Eigen::Vector2d rest(u(rng), u(rng));
      const HookCatch a = index.Sweep(rest, 40e-6, 5e-6);
      const HookCatch b = SweepHook(g, d, rest, 40e-6, 5e-6);
      ASSERT_EQ(a.caught, b.caught) << k;
      if (!a.caught) continue;
      EXPECT_EQ(a.triangle, b.triangle);
      EXPECT_EQ(a.travel_m, b.travel_m);
    }
  }
}

// Regression input in tests/fuzz/regressions/plan_grasp_request_fuzzer/.
// A rest position far from every target would make the bin number
// overflow long long (undefined behaviour), and targets spread far wider
// than the bin width would need an unbounded bin count. Both must give
// the linear scan's answer.
TEST(HookSweep, FarRestPositionsAndWidelySpreadTargetsMatchTheLinearScan) {
  DirectionResult g;
  g.direction = {0, -1, 0};
  g.graspable_triangles = {Tri(0, 0.0, 1.0, 0.1), Tri(3, 1e40, 5.0, 0.2), Tri(6, -1e35, 2.0, 0.3),
                           Tri(9, 2e-5, 0.5, 0.4)};
  const Eigen::Vector2d d(0, -1);
  const HookSweepIndex index(g, d, 1e-5);
  const Eigen::Vector2d rests[] = {{-2.6e33, 3}, {2.6e33, 3},  {0, 3},     {1e40, 8},
                                   {-1e35, 2.5}, {2e-5, 0.75}, {1e300, 0}, {-1e300, 0}};
  for (const Eigen::Vector2d& rest : rests) {
    const HookCatch want = SweepHook(g, d, rest, 4, 1e-5);
    const HookCatch got = index.Sweep(rest, 4, 1e-5);
    ASSERT_EQ(got.caught, want.caught) << rest.transpose();
    if (want.caught) {
      EXPECT_EQ(got.triangle, want.triangle) << rest.transpose();
      EXPECT_EQ(got.travel_m, want.travel_m);
    }
  }
  EXPECT_TRUE(index.Sweep({1e40, 8}, 4, 1e-5).caught);
  EXPECT_TRUE(index.Sweep({0, 3}, 4, 1e-5).caught);
  EXPECT_FALSE(index.Sweep({-2.6e33, 3}, 4, 1e-5).caught);
}

}  // namespace
}  // namespace clawplan
