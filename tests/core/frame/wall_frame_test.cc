// Wall frame estimation and application.
#include "clawplan/frame/wall_frame.h"

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace clawplan {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A plane through `centre` (relative coordinates) spanned by unit e1, e2,
// sampled on a jittered n x n pattern of size `extent`, with Gaussian noise
// of standard deviation `sigma` along the normal e1 x e2.
PointPatch PlaneCloud(const Eigen::Vector3d& centre, const Eigen::Vector3d& e1,
                      const Eigen::Vector3d& e2, int n, double extent, double sigma,
                      std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::normal_distribution<double> g(0.0, sigma > 0.0 ? sigma : 1.0);
  const Eigen::Vector3d nrm = e1.cross(e2).normalized();
  PointPatch p;
  p.source = "plane";
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double a = extent * ((i + 0.5 + 0.8 * u(rng)) / n - 0.5);
      const double b = extent * ((j + 0.5 + 0.8 * u(rng)) / n - 0.5);
      p.points.push_back(centre + a * e1 + b * e2 + (sigma > 0.0 ? g(rng) : 0.0) * nrm);
    }
  }
  return p;
}

// The test plane: tilted 25 degrees back about x, rotated 30 degrees about
// the input's z, normal mostly +z.
struct Tilted {
  Eigen::Matrix3d rot = (Eigen::AngleAxisd(0.52, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(0.436, Eigen::Vector3d::UnitX()))
                            .toRotationMatrix();
  Eigen::Vector3d e1 = rot.col(0), e2 = rot.col(1), normal = rot.col(2);
};

void ExpectRotation(const Eigen::Matrix3d& r) {
  EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
}

TEST(WallFrame, TiltedRotatedPlaneGivesNormalAndProjectedUp) {
  const Tilted t;
  const PointPatch p = PlaneCloud({0.01, -0.02, 0.3}, t.e1, t.e2, 30, 0.02, 0.0, 1);
  const Eigen::Vector3d up(0.1, 1.0, 0.2);  // not unit, not in the plane
  Result<WallFrame> f = EstimateWallFrame(p, {.up = up});
  ASSERT_TRUE(f.ok()) << f.status().ToString();
  ExpectRotation(f->rotation);
  EXPECT_GT(t.normal.z(), 0.0);
  EXPECT_LT((f->z_axis() - t.normal).norm(), 1e-12);
  const Eigen::Vector3d u = up.normalized();
  const Eigen::Vector3d y_want = (u - u.dot(t.normal) * t.normal).normalized();
  EXPECT_LT((f->y_axis() - y_want).norm(), 1e-12);
  EXPECT_LT((f->x_axis() - y_want.cross(t.normal)).norm(), 1e-12);
  // Right-handed: x x y = z.
  EXPECT_LT((f->x_axis().cross(f->y_axis()) - f->z_axis()).norm(), 1e-14);
  EXPECT_LT(f->rms_residual_m, 1e-15);
  EXPECT_EQ(f->point_count, 900u);
  // The origin is the centroid: on the plane, near the sampling centre.
  EXPECT_LT(std::abs((f->origin - Eigen::Vector3d(0.01, -0.02, 0.3)).dot(t.normal)), 1e-15);
  EXPECT_LT((f->origin - Eigen::Vector3d(0.01, -0.02, 0.3)).norm(), 1e-3);
}

TEST(WallFrame, OutwardHintChoosesTheSide) {
  const Tilted t;
  const PointPatch p = PlaneCloud({0, 0, 0}, t.e1, t.e2, 10, 0.01, 0.0, 2);
  Result<WallFrame> f =
      EstimateWallFrame(p, {.up = Eigen::Vector3d::UnitY(), .outward = -Eigen::Vector3d::UnitZ()});
  ASSERT_TRUE(f.ok()) << f.status().ToString();
  EXPECT_LT((f->z_axis() + t.normal).norm(), 1e-12);
  ExpectRotation(f->rotation);
  // Up still points up: y has a positive component along the input's y.
  EXPECT_GT(f->y_axis().y(), 0.0);
}

TEST(WallFrame, InputAxesOnALevelScanAreKept) {
  // A scan already in wall coordinates (z = height, y up) gives the
  // identity rotation.
  const PointPatch p =
      PlaneCloud({0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 20, 0.01, 1e-6, 3);
  Result<WallFrame> f = EstimateWallFrame(p);
  ASSERT_TRUE(f.ok());
  EXPECT_LT((f->rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_GT(f->rotation(2, 2), 0.999999);
}

TEST(WallFrame, ApplyToNoisyPlaneLeavesTheNoiseAsHeight) {
  const Tilted t;
  const double sigma = 20e-6;
  PointPatch p = PlaneCloud({0.002, 0.001, -0.004}, t.e1, t.e2, 150, 0.03, sigma, 4);
  p.origin = Eigen::Vector3d(0.25, -0.5, 1.25);  // far from the scanner's zero
  p.width = p.height = 150;                      // organized by construction
  const PointPatch before = p;

  Result<WallFrame> f = EstimateWallFrame(p);
  ASSERT_TRUE(f.ok()) << f.status().ToString();
  EXPECT_LT(std::acos(std::min(1.0, f->z_axis().dot(t.normal))), 1e-3);
  ASSERT_TRUE(ApplyWallFrame(*f, p).ok());

  double sum = 0.0, sum2 = 0.0;
  for (const auto& q : p.points) {
    sum += q.z();
    sum2 += q.z() * q.z();
  }
  const double n = static_cast<double>(p.size());
  const double rms = std::sqrt(sum2 / n);
  // 22,500 samples: the sample RMS is within ~0.5% of sigma (1 sd).
  EXPECT_NEAR(rms, sigma, 0.03 * sigma);
  EXPECT_NEAR(rms, f->rms_residual_m, 1e-12 * sigma);
  EXPECT_NEAR(f->variances_m2.z(), rms * rms, 1e-9 * rms * rms);
  EXPECT_LT(std::abs(sum / n), 1e-15);  // relative to the centroid
  EXPECT_GT(f->max_abs_residual_m, 3.0 * sigma);

  // Shape kept; absolute positions rotated, not shifted.
  EXPECT_EQ(p.width, 150u);
  EXPECT_EQ(p.height, 150u);
  EXPECT_TRUE(p.organized());
  EXPECT_LT((p.origin - f->rotation * f->origin).norm(), 1e-15);
  for (std::size_t i = 0; i < p.size(); i += 97) {
    const Eigen::Vector3d want = f->rotation * (before.origin + before.points[i]);
    ASSERT_LT((p.origin + p.points[i] - want).norm(), 1e-15) << i;
    const Eigen::Vector3d back = f->rotation.transpose() * (p.origin + p.points[i]);
    ASSERT_LT((back - (before.origin + before.points[i])).norm(), 1e-15) << i;
  }
}

TEST(WallFrame, AppliedFrameIsLevel) {
  // Re-estimating on the transformed cloud gives the identity.
  const Tilted t;
  PointPatch p = PlaneCloud({0, 0, 0}, t.e1, t.e2, 40, 0.01, 5e-6, 5);
  Result<WallFrame> f = EstimateWallFrame(p);
  ASSERT_TRUE(f.ok());
  ASSERT_TRUE(ApplyWallFrame(*f, p).ok());
  Result<WallFrame> g = EstimateWallFrame(p);
  ASSERT_TRUE(g.ok());
  EXPECT_LT((g->rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((g->origin - p.origin).norm(), 1e-15);
  EXPECT_NEAR(g->rms_residual_m, f->rms_residual_m, 1e-15);
}

TEST(WallFrame, TooFewOrDegeneratePoints) {
  PointPatch p;
  for (int n = 0; n < 3; ++n) {
    Result<WallFrame> f = EstimateWallFrame(p);
    ASSERT_FALSE(f.ok());
    EXPECT_EQ(f.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(f.status().message().find("at least 3"), std::string::npos) << f.status().message();
    p.points.emplace_back(n * 1e-3, 0.0, 0.0);
  }
  // Three and more collinear points, exactly and nearly.
  PointPatch line;
  for (int i = 0; i < 50; ++i) line.points.emplace_back(0.1 + i * 1e-3, 0.2 + 2e-3 * i, -3e-3 * i);
  Result<WallFrame> f = EstimateWallFrame(line);
  EXPECT_EQ(f.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(f.status().message().find("collinear"), std::string::npos) << f.status().message();
  line.points[7].y() += 1e-15;  // rounding-level wobble
  EXPECT_EQ(EstimateWallFrame(line).status().code(), StatusCode::kInvalidArgument);

  PointPatch same;
  for (int i = 0; i < 5; ++i) same.points.emplace_back(1.0, 2.0, 3.0);
  f = EstimateWallFrame(same);
  EXPECT_EQ(f.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(f.status().message().find("coincident"), std::string::npos) << f.status().message();

  // Three non-collinear points are enough.
  PointPatch tri;
  tri.points = {{0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0}};
  EXPECT_TRUE(EstimateWallFrame(tri).ok());

  PointPatch bad = tri;
  bad.points[1].z() = kNan;
  f = EstimateWallFrame(bad);
  EXPECT_EQ(f.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(f.status().message().find("point 1"), std::string::npos) << f.status().message();
}

TEST(WallFrame, BadHints) {
  const PointPatch p =
      PlaneCloud({0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 10, 0.01, 0.0, 6);
  auto check = [&](const WallFrameOptions& o, const std::string& needle) {
    Result<WallFrame> f = EstimateWallFrame(p, o);
    ASSERT_FALSE(f.ok()) << needle;
    EXPECT_EQ(f.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(f.status().message().find(needle), std::string::npos) << f.status().message();
  };
  check({.up = Eigen::Vector3d::Zero()}, "up must be");
  check({.up = Eigen::Vector3d(kNan, 1, 0)}, "up must be");
  check({.up = Eigen::Vector3d(0, std::numeric_limits<double>::infinity(), 0)}, "up must be");
  check({.up = Eigen::Vector3d(0, 0, 2)}, "parallel");   // a floor
  check({.up = Eigen::Vector3d(0, 0, -1)}, "parallel");  // a ceiling
  check({.up = Eigen::Vector3d(1e-8, 0, 1)}, "parallel");
  check({.up = Eigen::Vector3d::UnitY(), .outward = Eigen::Vector3d::Zero()}, "outward must be");
  check({.up = Eigen::Vector3d::UnitY(), .outward = Eigen::Vector3d::UnitX()}, "outward");
  // Just beyond the threshold works.
  EXPECT_TRUE(EstimateWallFrame(p, {.up = Eigen::Vector3d(1e-4, 0, 1)}).ok());
}

TEST(WallFrame, ApplyRejectsBadFrames) {
  PointPatch p;
  p.points = {{1, 2, 3}, {4, 5, 6}};
  const PointPatch before = p;
  WallFrame f;
  f.rotation(0, 1) = 0.1;  // not orthonormal
  EXPECT_EQ(ApplyWallFrame(f, p).code(), StatusCode::kInvalidArgument);
  f.rotation = -Eigen::Matrix3d::Identity();  // a reflection
  EXPECT_EQ(ApplyWallFrame(f, p).code(), StatusCode::kInvalidArgument);
  f.rotation = Eigen::Matrix3d::Identity();
  f.rotation(1, 1) = kNan;
  EXPECT_EQ(ApplyWallFrame(f, p).code(), StatusCode::kInvalidArgument);
  f.rotation = Eigen::Matrix3d::Identity();
  f.origin.x() = kNan;
  EXPECT_EQ(ApplyWallFrame(f, p).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(p.points, before.points);
  EXPECT_EQ(p.origin, before.origin);

  // Identity frame at the origin: a no-op. An empty patch: only the origin.
  f.origin = Eigen::Vector3d::Zero();
  ASSERT_TRUE(ApplyWallFrame(f, p).ok());
  EXPECT_EQ(p.points, before.points);
  PointPatch empty;
  f.origin = Eigen::Vector3d(1, 2, 3);
  ASSERT_TRUE(ApplyWallFrame(f, empty).ok());
  EXPECT_EQ(empty.origin, Eigen::Vector3d(1, 2, 3));
}

// Regression input:
// tests/fuzz/regressions/analyze_request_fuzzer/wall_frame_covariance_overflow_internal.pb.
// Finite points near +-1e308 overflow the covariance; that is bad input
// (INVALID_ARGUMENT), not the INTERNAL error the failing
// eigen-decomposition would give.
TEST(WallFrame, CovarianceOverflowIsInvalidArgumentNotInternal) {
  PointPatch p;
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 6; ++i) p.points.emplace_back(i * 1e-3, j * 1e-3, 0.0);
  }
  p.points.emplace_back(1e308, -1e308, 1e308);
  p.points.emplace_back(-1e308, 1e308, -1e308);
  Result<WallFrame> frame = EstimateWallFrame(p, WallFrameOptions{});
  ASSERT_FALSE(frame.ok());
  EXPECT_EQ(frame.status().code(), StatusCode::kInvalidArgument) << frame.status().ToString();
  EXPECT_NE(frame.status().message().find("covariance overflows"), std::string::npos);
}

}  // namespace
}  // namespace clawplan
