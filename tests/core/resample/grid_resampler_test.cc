// Resample: grid geometry, crop, limits and every validation error.
#include "clawplan/resample/grid_resampler.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

namespace clawplan {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Organized regular grid over [0, (w-1) s] x [0, (h-1) s], z = x + 2 y.
PointPatch Grid(std::size_t w, std::size_t h, double s) {
  PointPatch p;
  p.width = w;
  p.height = h;
  p.origin = Eigen::Vector3d(0.1, 0.2, 0.3);
  p.source = "wall.pcd";
  for (std::size_t r = 0; r < h; ++r) {
    for (std::size_t c = 0; c < w; ++c) {
      const double x = static_cast<double>(c) * s, y = static_cast<double>(r) * s;
      p.points.emplace_back(x, y, x + 2.0 * y);
    }
  }
  return p;
}

void ExpectError(const Result<PointPatch>& r, StatusCode code, const std::string& needle) {
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), code) << r.status().ToString();
  EXPECT_NE(r.status().message().find(needle), std::string::npos)
      << "message \"" << r.status().message() << "\" lacks \"" << needle << "\"";
}

TEST(Resample, GridGeometryIsRowMajorWithExactRowsAndColumns) {
  const PointPatch in = Grid(11, 6, 1e-4);  // 1.0 x 0.5 mm
  ResampleOptions opt;
  opt.spacing_m = 0.3e-4;
  ResampleReport rep;
  Result<PointPatch> out = Resample(in, opt, &rep);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  // floor(1e-3 / 3e-5) + 1 = 34, floor(5e-4 / 3e-5) + 1 = 17.
  EXPECT_EQ(rep.grid_width, 34u);
  EXPECT_EQ(rep.grid_height, 17u);
  EXPECT_EQ(out->width, 34u);
  EXPECT_EQ(out->height, 17u);
  EXPECT_EQ(out->size(), 34u * 17u);
  EXPECT_EQ(rep.holes, 0u);
  EXPECT_EQ(rep.x0, 0.0);
  EXPECT_EQ(rep.y0, 0.0);
  EXPECT_EQ(out->origin, in.origin);
  EXPECT_EQ(out->source, in.source);
  for (std::size_t j = 0; j < out->height; ++j) {
    for (std::size_t i = 0; i < out->width; ++i) {
      const Eigen::Vector3d& p = out->points[j * out->width + i];
      ASSERT_EQ(p.x(), out->points[i].x());               // columns share x
      ASSERT_EQ(p.y(), out->points[j * out->width].y());  // rows share y
      ASSERT_NEAR(p.x(), i * 0.3e-4, 1e-18);
      ASSERT_NEAR(p.y(), j * 0.3e-4, 1e-18);
      ASSERT_NEAR(p.z(), p.x() + 2.0 * p.y(), 1e-16);
    }
  }
  // Spacing that divides the extent exactly keeps the far edge.
  opt.spacing_m = 0.5e-4;
  out = Resample(in, opt, &rep);
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(rep.grid_width, 21u);
  EXPECT_EQ(rep.grid_height, 11u);
  EXPECT_NEAR(out->points.back().x(), 1e-3, 1e-18);
}

TEST(Resample, CropLimitsTheDomain) {
  const PointPatch in = Grid(11, 11, 1e-4);
  ResampleOptions opt;
  opt.spacing_m = 0.25e-4;
  opt.crop = Rect{2e-4, 4e-4, -1.0, 3e-4};  // y_min below the data: clipped
  ResampleReport rep;
  Result<PointPatch> out = Resample(in, opt, &rep);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(rep.x0, 2e-4);
  EXPECT_EQ(rep.y0, 0.0);
  EXPECT_EQ(rep.grid_width, 9u);
  EXPECT_EQ(rep.grid_height, 13u);
  EXPECT_TRUE(out->organized());
  for (const auto& p : out->points) {
    EXPECT_GE(p.x(), 2e-4);
    EXPECT_LE(p.x(), 4e-4 + 1e-15);
    EXPECT_NEAR(p.z(), p.x() + 2.0 * p.y(), 1e-16);
  }
}

TEST(Resample, ValidationErrors) {
  const PointPatch in = Grid(5, 5, 1e-4);
  ResampleOptions opt;
  for (double bad : {0.0, -1e-5, kNan, kInf, -kInf}) {
    opt.spacing_m = bad;
    ExpectError(Resample(in, opt), StatusCode::kInvalidArgument, "spacing_m");
  }
  opt.spacing_m = 1e-5;

  ExpectError(Resample(PointPatch{}, opt), StatusCode::kInvalidArgument, "empty");

  ResampleOptions zero = opt;
  zero.max_points = 0;
  ExpectError(Resample(in, zero), StatusCode::kInvalidArgument, "max_points");

  ResampleOptions tol = opt;
  tol.grid_tolerance = -1.0;
  ExpectError(Resample(in, tol), StatusCode::kInvalidArgument, "grid_tolerance");

  PointPatch nan_in = in;
  nan_in.points[13].z() = kNan;
  ExpectError(Resample(nan_in, opt), StatusCode::kInvalidArgument, "point 13");

  ResampleOptions crop = opt;
  crop.crop = Rect{3e-4, 2e-4, 0.0, 1e-4};  // empty rectangle
  ExpectError(Resample(in, crop), StatusCode::kInvalidArgument, "crop.x_min");
  crop.crop = Rect{0.0, 1e-4, 0.0, kInf};
  ExpectError(Resample(in, crop), StatusCode::kInvalidArgument, "crop.y_max");
  crop.crop = Rect{1.0, 2.0, 0.0, 1e-4};  // valid but off the data
  ExpectError(Resample(in, crop), StatusCode::kInvalidArgument, "does not overlap");

  ResampleOptions sc = opt;
  sc.method = ResampleMethod::kScattered;
  sc.scattered.neighbours = 3;
  ExpectError(Resample(in, sc), StatusCode::kInvalidArgument, "neighbours");

  PointPatch unorganized = in;
  unorganized.width = unorganized.height = 0;
  ResampleOptions bic = opt;
  bic.method = ResampleMethod::kBicubic;
  ExpectError(Resample(unorganized, bic), StatusCode::kInvalidArgument, "not organized");
}

TEST(Resample, MaxPointsIsExactAndCheckedBeforeAllocating) {
  const PointPatch in = Grid(11, 6, 1e-4);
  ResampleOptions opt;
  opt.spacing_m = 1e-5;  // 101 x 51 = 5151 nodes
  opt.max_points = 5151;
  ResampleReport rep;
  Result<PointPatch> out = Resample(in, opt, &rep);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(out->size(), 5151u);
  opt.max_points = 5150;
  ExpectError(Resample(in, opt), StatusCode::kResourceExhausted, "101 x 51 = 5151 points");
  ExpectError(Resample(in, opt), StatusCode::kResourceExhausted, "max_points 5150");

  // Absurd spacings fail (before allocating or overflowing) instead of
  // allocating terabytes.
  for (double s : {1e-12, 1e-200, 5e-324}) {
    opt.spacing_m = s;
    opt.max_points = ResampleOptions{}.max_points;
    ExpectError(Resample(in, opt), StatusCode::kResourceExhausted, "points, more than");
  }
}

TEST(Resample, SinglePointAndSingleLine) {
  PointPatch one;
  one.points = {{1e-3, 2e-3, 5e-6}};
  ResampleOptions opt;
  opt.spacing_m = 1e-5;
  Result<PointPatch> out = Resample(one, opt);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  ASSERT_EQ(out->size(), 1u);
  EXPECT_EQ(out->points[0], one.points[0]);
  EXPECT_TRUE(out->organized());

  // One row of a scan (zero height): a one-row grid.
  PointPatch row;
  for (int i = 0; i <= 10; ++i) row.points.emplace_back(i * 1e-5, 0.0, 2.0 * i * 1e-5);
  opt.spacing_m = 0.5e-5;
  ResampleReport rep;
  out = Resample(row, opt, &rep);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(rep.grid_width, 21u);
  EXPECT_EQ(rep.grid_height, 1u);
  for (const auto& p : out->points) ASSERT_NEAR(p.z(), 2.0 * p.x(), 1e-18);
}

TEST(Resample, EveryNodeAHoleIsAnError) {
  // Two far-apart clusters, crop between them.
  PointPatch in;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      in.points.emplace_back(i * 1e-5, j * 1e-5, 0.0);
      in.points.emplace_back(1e-2 + i * 1e-5, j * 1e-5, 0.0);
    }
  }
  ResampleOptions opt;
  opt.spacing_m = 1e-5;
  opt.crop = Rect{4e-3, 6e-3, 0.0, 1e-4};
  ExpectError(Resample(in, opt), StatusCode::kInvalidArgument, "hole");
}

TEST(ResampleMethodName, Names) {
  EXPECT_STREQ(ResampleMethodName(ResampleMethod::kAuto), "auto");
  EXPECT_STREQ(ResampleMethodName(ResampleMethod::kBicubic), "bicubic");
  EXPECT_STREQ(ResampleMethodName(ResampleMethod::kScattered), "scattered");
}

}  // namespace
}  // namespace clawplan
