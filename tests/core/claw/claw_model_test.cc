#include "clawplan/claw/claw_model.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "clawplan/claw/holding_force.h"

namespace clawplan {
namespace {

TEST(ClawModel, PaperDefaults) {
  const ClawModel m = PaperClawModel();
  EXPECT_TRUE(ValidateClawModel(m).ok());
  EXPECT_DOUBLE_EQ(m.stroke_m, 17.5e-3);
  EXPECT_DOUBLE_EQ(m.driving_force_n, 12.7);
  EXPECT_DOUBLE_EQ(m.mass_kg, 0.431);
  EXPECT_NEAR(m.theta_min_rad, 40 * std::numbers::pi / 180, 1e-15);
  // Drag towards the centre: upper -v, lower +v, left +u, right -u.
  EXPECT_EQ(UnitDragDirection(m.claws[0]), Eigen::Vector2d(0, -1));
  EXPECT_EQ(UnitDragDirection(m.claws[1]), Eigen::Vector2d(0, 1));
  EXPECT_EQ(UnitDragDirection(m.claws[2]), Eigen::Vector2d(1, 0));
  EXPECT_EQ(UnitDragDirection(m.claws[3]), Eigen::Vector2d(-1, 0));
  EXPECT_GT(m.claws[0].arm_offset_m.y(), 0);
  EXPECT_LT(m.claws[1].arm_offset_m.y(), 0);
  EXPECT_LT(m.claws[2].arm_offset_m.x(), 0);
  EXPECT_GT(m.claws[3].arm_offset_m.x(), 0);
  // mu is consistent with theta_min: a contact exactly at theta_min locks.
  EXPECT_NEAR(std::atan(m.friction_coefficient), std::numbers::pi / 2 - m.theta_min_rad, 1e-12);
  EXPECT_STREQ(SecondaryClawName(SecondaryClawId::kLeft), "left");
}

TEST(ClawModel, HookRowIsPerpendicularToDragAndCentred) {
  SecondaryClawModel c;
  c.arm_offset_m = {0, 5};
  c.drag_direction = {0, -2};  // normalised
  c.hook_count = 3;
  c.hook_spacing_m = 1;
  EXPECT_TRUE(HookRestInClawFrame(c, 1).isApprox(Eigen::Vector2d(0, 5)));
  EXPECT_TRUE(HookRestInClawFrame(c, 0).isApprox(Eigen::Vector2d(-1, 5)));  // p = (1, 0)
  EXPECT_TRUE(HookRestInClawFrame(c, 2).isApprox(Eigen::Vector2d(1, 5)));
  c.hook_count = 2;
  EXPECT_TRUE(HookRestInClawFrame(c, 0).isApprox(Eigen::Vector2d(-0.5, 5)));
}

TEST(ClawModel, ValidationNamesTheField) {
  auto expect = [](ClawModel m, const std::string& field) {
    const Status s = ValidateClawModel(m);
    ASSERT_FALSE(s.ok()) << field;
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
    EXPECT_NE(s.message().find(field), std::string::npos) << s.message();
  };
  ClawModel m;
  m.claws[1].hook_spacing_m = 0;
  expect(m, "claws[lower].hook_spacing_m");
  m = {};
  m.claws[2].hook_count = 0;
  expect(m, "claws[left].hook_count");
  m = {};
  m.claws[3].drag_direction = {0, 0};
  expect(m, "claws[right].drag_direction");
  m = {};
  m.claws[0].arm_offset_m = {NAN, 0};
  expect(m, "claws[upper].arm_offset_m");
  m = {};
  m.hook_tip_radius_m = 0;
  expect(m, "hook_tip_radius_m");
  m = {};
  m.stroke_m = -1;
  expect(m, "stroke_m");
  m = {};
  m.driving_force_n = INFINITY;
  expect(m, "driving_force_n");
  m = {};
  m.mass_kg = 0;
  expect(m, "mass_kg");
  m = {};
  m.friction_coefficient = -0.1;
  expect(m, "friction_coefficient");
  m = {};
  m.theta_min_rad = std::numbers::pi / 2;
  expect(m, "theta_min_rad");
  m = {};
  m.grasp_force_angle_rad = 2;
  expect(m, "grasp_force_angle_rad");
  m = {};
  m.claws[0].hook_count = 1;
  m.claws[0].hook_spacing_m = 0;  // fine for a single hook
  EXPECT_TRUE(ValidateClawModel(m).ok());
}

TEST(HoldingForce, SelfLockingFollowsEquationOne) {
  const double deg = std::numbers::pi / 180;
  // alpha = 90°, mu = tan 30°: locks when phi = 90° - theta > 60°.
  const double mu = std::tan(30 * deg);
  EXPECT_TRUE(IsSelfLocking(29 * deg, mu, 90 * deg));
  EXPECT_FALSE(IsSelfLocking(31 * deg, mu, 90 * deg));
  EXPECT_FALSE(IsSelfLocking(0, 0, 90 * deg));  // mu = 0 pulling along the wall never locks
  EXPECT_TRUE(IsSelfLocking(80 * deg, 0, 0));   // pulling straight into the wall
}

TEST(HoldingForce, PaperClawQuasiStatic) {
  const ClawModel m = PaperClawModel();
  std::array<ClawCatchCount, kSecondaryClawCount> c;
  c[0] = {8, 8, {0, -1}};
  c[1] = {4, 2, {0, 1}};
  c[2] = {0, 0, {1, 0}};
  c[3] = {3, 3, {-1, 0}};
  const HoldingEstimate h = EstimateHolding(m, c);
  EXPECT_DOUBLE_EQ(h.claw_force_n[0], 12.7);
  EXPECT_DOUBLE_EQ(h.claw_force_n[1], 6.35);  // half its hooks slip
  EXPECT_DOUBLE_EQ(h.claw_force_n[2], 0);
  EXPECT_DOUBLE_EQ(h.claw_force_n[3], 12.7);
  EXPECT_DOUBLE_EQ(h.up_n, 12.7);
  EXPECT_NEAR(h.down_n, 6.35, 1e-12);
  EXPECT_DOUBLE_EQ(h.holding_force_n, 12.7);
  EXPECT_NEAR(h.weight_n, 0.431 * 9.80665, 1e-12);
  EXPECT_NEAR(h.max_wall_acceleration_mps2, 12.7 / 0.431 - 9.80665, 1e-9);  // ~19.7 m/s^2
  // The paper's measured limits, for comparison: 13.9 and 4.26 m/s^2.
  EXPECT_NEAR(kPaperVibrationAccelerationDrivenMps2, 13.88, 0.01);
  EXPECT_NEAR(kPaperVibrationAccelerationUndrivenMps2, 4.26, 0.01);
  // Nothing caught below: bounded by g (the wall pulling away faster than
  // gravity has nothing to hold the claw down with).
  c[1] = {0, 0, {0, 1}};
  EXPECT_NEAR(EstimateHolding(m, c).max_wall_acceleration_mps2, 9.80665, 1e-12);
}

}  // namespace
}  // namespace clawplan
