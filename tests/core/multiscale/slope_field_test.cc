#include "clawplan/multiscale/slope_field.h"

#include <cmath>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/synth/synthetic_wall.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;

TEST(SlopeField, PlaneGivesItsGradientEverywhereInside) {
  PlaneWallOptions o;
  o.nx = 60;
  o.ny = 40;
  o.spacing_m = 0.5e-3;
  o.slope_x = 0.3;
  o.slope_y = -0.2;
  const PointPatch wall = MakePlaneWall(o);
  Result<SlopeField> f = SlopeField::Build(wall.points);
  ASSERT_TRUE(f.ok()) << f.status().ToString();
  EXPECT_NEAR(f->cell_m(), 0.5e-3, 1e-4);  // the mean spacing
  for (double x : {-12e-3, 0.0, 3.3e-3, 14.7e-3}) {
    for (double y : {-9e-3, 0.0, 4.1e-3}) {
      std::optional<Eigen::Vector2d> g = f->Gradient(x, y);
      ASSERT_TRUE(g.has_value()) << x << " " << y;
      EXPECT_NEAR(g->x(), 0.3, 1e-9);
      EXPECT_NEAR(g->y(), -0.2, 1e-9);
    }
  }
  std::optional<double> along = f->SlopeAlong(0, 0, Eigen::Vector2d(0, -1));
  ASSERT_TRUE(along.has_value());
  EXPECT_NEAR(*along, std::atan(0.2), 1e-9);  // rising along -y
  EXPECT_FALSE(f->Gradient(1.0, 0).has_value());  // far outside
}

TEST(SlopeField, HoleHasNoGradientAndEdgesOfItStillDo) {
  PlaneWallOptions o;
  o.nx = 80;
  o.ny = 80;
  o.spacing_m = 0.5e-3;
  o.slope_x = 0.1;
  PointPatch wall = MakePlaneWall(o);
  std::vector<Eigen::Vector3d> kept;
  for (const Eigen::Vector3d& p : wall.points) {
    if (std::hypot(p.x(), p.y()) > 8e-3) kept.push_back(p);
  }
  Result<SlopeField> f = SlopeField::Build(kept, 1e-3);
  ASSERT_TRUE(f.ok());
  EXPECT_FALSE(f->Gradient(0, 0).has_value());
  std::optional<Eigen::Vector2d> g = f->Gradient(12e-3, 0);
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(g->x(), 0.1, 1e-9);
}

TEST(SlopeField, RejectsBadInput) {
  std::vector<Eigen::Vector3d> few = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THAT(SlopeField::Build(few).status().message(), HasSubstr("at least 6 points"));
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(i * 1e-3, 0, 0);
  EXPECT_THAT(SlopeField::Build(line).status().message(), HasSubstr("no x-y area"));
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 10; ++i) pts.emplace_back(i * 1e-3, (i % 3) * 1e-3, 0);
  pts[4].z() = NAN;
  EXPECT_THAT(SlopeField::Build(pts).status().message(), HasSubstr("point 4 is not finite"));
  pts[4].z() = 0;
  EXPECT_THAT(SlopeField::Build(pts, -1).status().message(), HasSubstr("cell_m"));
  EXPECT_EQ(SlopeField::Build(pts, 1e-12).status().code(), StatusCode::kResourceExhausted);
}

}  // namespace
}  // namespace clawplan
