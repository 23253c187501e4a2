#include "claw/steep_contacts.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "clawplan/synth/synthetic_wall.h"

namespace clawplan {
namespace {

ContactSet RoughWallContacts() {
  RoughWallOptions o;
  o.nx = o.ny = 70;
  o.spacing_m = 4e-6;
  o.rms_height_m = 8e-6;
  o.correlation_length_m = 30e-6;
  o.seed = 11;
  const PointPatch wall = MakeGaussianRoughWall(o);
  DiscriminatorOptions d;
  d.hook_radius_m = 10e-6;
  Result<ContactSet> set = FindContacts(wall.points, d);
  EXPECT_TRUE(set.ok()) << set.status().ToString();
  return set.ok() ? *set : ContactSet{};
}

void ExpectSameGrasp(const DirectionResult& a, const DirectionResult& b) {
  ASSERT_EQ(a.graspable_triangles.size(), b.graspable_triangles.size());
  for (std::size_t i = 0; i < a.graspable_triangles.size(); ++i) {
    EXPECT_EQ(a.graspable_triangles[i].triangle, b.graspable_triangles[i].triangle);
    EXPECT_EQ(a.graspable_triangles[i].theta_rad, b.graspable_triangles[i].theta_rad);
    EXPECT_EQ(a.graspable_triangles[i].centre, b.graspable_triangles[i].centre);
  }
  EXPECT_EQ(a.graspable_points, b.graspable_points);
}

TEST(SteepContacts, EveryDragInTheWallPlaneGraspsTheSameTriangles) {
  const ContactSet all = RoughWallContacts();
  ASSERT_GT(all.contacts.size(), 1000u);
  const std::size_t points = 70 * 70;
  for (const double theta_deg : {0.0, 20.0, 40.0, 60.0, 85.0}) {
    SCOPED_TRACE(theta_deg);
    const double theta = theta_deg * std::numbers::pi / 180;
    const ContactSet steep = SteepContacts(all, theta);
    // It filters most contacts at the paper's theta_min and above.
    if (theta_deg >= 40) {
      EXPECT_LT(steep.contacts.size(), all.contacts.size() / 2);
    }
    EXPECT_EQ(steep.contactable_triangle_count, all.contactable_triangle_count);
    std::size_t graspable = 0;
    for (int k = 0; k < 48; ++k) {
      const double a = 2 * std::numbers::pi * k / 48 + 0.01;
      const Eigen::Vector3d d(std::cos(a), std::sin(a), 0);
      const DirectionResult full = EvaluateGrasp(all, points, d, theta, 2);
      ExpectSameGrasp(EvaluateGrasp(steep, points, d, theta, 2), full);
      graspable += full.graspable_triangles.size();
    }
    EXPECT_GT(graspable, 0u);  // the comparison is not between empty answers
  }
}

TEST(SteepContacts, ThetaMinOutsideTheSpecRangeKeepsEveryContact) {
  const ContactSet all = RoughWallContacts();
  for (const double theta : {-0.1, std::numbers::pi / 2, 3.0, std::nan("")}) {
    EXPECT_EQ(SteepContacts(all, theta).contacts.size(), all.contacts.size()) << theta;
  }
}

}  // namespace
}  // namespace clawplan
