#include "clawplan/roughness/least_squares_plane.h"

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/synth/synthetic_wall.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;

TEST(FitHeightLineTest, RecoversLineExactly) {
  std::vector<double> u, z;
  for (int i = 0; i < 50; ++i) {
    u.push_back(0.1 + i * 1e-5);  // large offset, small steps
    z.push_back(2e-3 - 0.25 * u.back());
  }
  Result<HeightLine> line = FitHeightLine(u, z);
  ASSERT_TRUE(line.ok()) << line.status().ToString();
  EXPECT_NEAR(line->slope, -0.25, 1e-9);
  EXPECT_NEAR(line->offset(), 2e-3, 1e-12);
  for (std::size_t i = 0; i < u.size(); ++i) {
    EXPECT_NEAR(line->HeightAt(u[i]), z[i], 1e-16);
  }
}

TEST(FitHeightLineTest, RejectsBadInput) {
  const std::vector<double> one = {1.0};
  EXPECT_EQ(FitHeightLine(one, one).status().code(), StatusCode::kInvalidArgument);
  const std::vector<double> u = {1.0, 1.0, 1.0}, z = {0.0, 1.0, 2.0};
  Result<HeightLine> same = FitHeightLine(u, z);
  EXPECT_EQ(same.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(same.status().message(), HasSubstr("positions are equal"));
  const std::vector<double> two = {0.0, 1.0};
  EXPECT_EQ(FitHeightLine(u, two).status().code(), StatusCode::kInvalidArgument);
  const std::vector<double> nan = {0.0, std::numeric_limits<double>::quiet_NaN(), 1.0};
  EXPECT_EQ(FitHeightLine(nan, z).status().code(), StatusCode::kInvalidArgument);
}

TEST(FitHeightPlaneTest, RecoversTiltedPlane) {
  PlaneWallOptions o;
  o.nx = 30;
  o.ny = 20;
  o.slope_x = 0.3;
  o.slope_y = -1.7;
  o.offset_m = 5e-5;
  const PointPatch wall = MakePlaneWall(o);
  Result<HeightPlane> plane = FitHeightPlane(wall.points);
  ASSERT_TRUE(plane.ok()) << plane.status().ToString();
  EXPECT_NEAR(plane->slope_x, 0.3, 1e-12);
  EXPECT_NEAR(plane->slope_y, -1.7, 1e-12);
  EXPECT_NEAR(plane->offset(), 5e-5, 1e-17);
  for (const Eigen::Vector3d& p : wall.points) {
    EXPECT_NEAR(plane->HeightAt(p.x(), p.y()), p.z(), 1e-18);
  }
}

TEST(FitHeightPlaneTest, RejectsCollinearXyAndTooFewPoints) {
  // A vertical strip: every point has x = y, heights vary.
  std::vector<Eigen::Vector3d> strip;
  for (int i = 0; i < 10; ++i) strip.emplace_back(i * 1e-6, i * 1e-6, (i % 3) * 1e-6);
  Result<HeightPlane> plane = FitHeightPlane(strip);
  EXPECT_EQ(plane.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(plane.status().message(), HasSubstr("collinear"));

  std::vector<Eigen::Vector3d> two = {{0, 0, 0}, {1, 0, 0}};
  Result<HeightPlane> few = FitHeightPlane(two);
  EXPECT_EQ(few.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(few.status().message(), HasSubstr("at least 3"));

  std::vector<Eigen::Vector3d> bad = {{0, 0, 0}, {1, 0, 0}, {0, 1, NAN}};
  Result<HeightPlane> nan = FitHeightPlane(bad);
  EXPECT_EQ(nan.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(nan.status().message(), HasSubstr("point 2"));
}

TEST(FitPlaneTest, NormalAndCentroidOfTiltedPlane) {
  // Plane through c with normal n, sampled on a 2D grid of in-plane axes,
  // far from the origin.
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.5, 1.0).normalized();
  const Eigen::Vector3d c(0.12, -0.07, 0.3);
  const Eigen::Vector3d e1 = n.unitOrthogonal();
  const Eigen::Vector3d e2 = n.cross(e1);
  std::vector<Eigen::Vector3d> pts;
  for (int i = -5; i <= 5; ++i) {
    for (int j = -4; j <= 4; ++j) pts.push_back(c + i * 1e-5 * e1 + j * 2e-5 * e2);
  }
  Result<PlaneFit> fit = FitPlane(pts);
  ASSERT_TRUE(fit.ok()) << fit.status().ToString();
  EXPECT_LT((fit->normal - n).norm(), 1e-9);
  EXPECT_NEAR(fit->normal.norm(), 1.0, 1e-15);
  EXPECT_LT((fit->centroid - c).norm(), 1e-15);
  EXPECT_LT(fit->rms_distance_m, 1e-15);
  EXPECT_LE(fit->eigenvalues[0], fit->eigenvalues[1]);
  EXPECT_LE(fit->eigenvalues[1], fit->eigenvalues[2]);
}

TEST(FitPlaneTest, SignConventionAndVerticalPlane) {
  // Normal along -z input orientation is flipped to +z.
  std::vector<Eigen::Vector3d> flat = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  Result<PlaneFit> up = FitPlane(flat);
  ASSERT_TRUE(up.ok());
  EXPECT_NEAR(up->normal.z(), 1.0, 1e-15);
  EXPECT_NEAR(up->centroid.z(), 1.0, 1e-15);
  // A vertical plane y = 2 (the face of a ledge): normal is +y.
  std::vector<Eigen::Vector3d> face = {{0, 2, 0}, {1, 2, 0}, {0, 2, 1}, {1, 2, 1}};
  Result<PlaneFit> side = FitPlane(face);
  ASSERT_TRUE(side.ok());
  EXPECT_NEAR(side->normal.y(), 1.0, 1e-15);
  EXPECT_EQ(side->normal.z(), 0.0);
}

TEST(FitPlaneTest, OrthogonalDistanceOfNoisyPlane) {
  // Points alternately +-d off the plane z = 0: RMS orthogonal distance d.
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) pts.emplace_back(i, j, ((i + j) % 2 ? 1 : -1) * 0.01);
  }
  Result<PlaneFit> fit = FitPlane(pts);
  ASSERT_TRUE(fit.ok());
  EXPECT_NEAR(fit->rms_distance_m, 0.01, 1e-12);
  EXPECT_NEAR(std::fabs(fit->normal.z()), 1.0, 1e-12);
}

TEST(FitPlaneTest, RejectsDegenerateInput) {
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(i, 2.0 * i, -1.0 * i);
  Result<PlaneFit> a = FitPlane(line);
  EXPECT_EQ(a.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(a.status().message(), HasSubstr("collinear"));

  std::vector<Eigen::Vector3d> same(5, Eigen::Vector3d(0.1, 0.2, 0.3));
  Result<PlaneFit> b = FitPlane(same);
  EXPECT_EQ(b.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(b.status().message(), HasSubstr("coincide"));

  std::vector<Eigen::Vector3d> two = {{0, 0, 0}, {1, 1, 1}};
  EXPECT_EQ(FitPlane(two).status().code(), StatusCode::kInvalidArgument);

  std::vector<Eigen::Vector3d> inf = {
      {0, 0, 0}, {1, 0, 0}, {0, std::numeric_limits<double>::infinity(), 0}};
  EXPECT_EQ(FitPlane(inf).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace clawplan
