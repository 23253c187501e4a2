// Keys cubic convolution, regular-grid detection and bicubic resampling.
#include "clawplan/resample/bicubic.h"

#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "clawplan/resample/grid_resampler.h"
#include "clawplan/resample/regular_grid.h"

namespace clawplan {
namespace {

using Surface = std::function<double(double, double)>;

// Organized w x h patch: node (c, r) at origin + c * a + r * b, z = f(x, y).
PointPatch MakeGrid(std::size_t w, std::size_t h, Eigen::Vector2d origin, Eigen::Vector2d a,
                    Eigen::Vector2d b, const Surface& f) {
  PointPatch p;
  p.width = w;
  p.height = h;
  p.source = "grid";
  for (std::size_t r = 0; r < h; ++r) {
    for (std::size_t c = 0; c < w; ++c) {
      const Eigen::Vector2d xy = origin + static_cast<double>(c) * a + static_cast<double>(r) * b;
      p.points.emplace_back(xy.x(), xy.y(), f(xy.x(), xy.y()));
    }
  }
  return p;
}

PointPatch AxisGrid(std::size_t w, std::size_t h, double step, const Surface& f) {
  return MakeGrid(w, h, {-0.0123, 0.0071}, {step, 0.0}, {0.0, step}, f);
}

// A quadratic with every term, heights ~1e-4 m over a ~3 mm patch.
double Quadratic(double x, double y) {
  return 2e-5 + 0.03 * x - 0.02 * y + 4.0 * x * x - 3.0 * x * y + 5.0 * y * y;
}
double Plane(double x, double y) { return -1e-5 + 0.2 * x + 0.1 * y; }

double MaxAbsZ(const PointPatch& p) {
  double m = 0.0;
  for (const auto& q : p.points) m = std::max(m, std::abs(q.z()));
  return m;
}

TEST(KeysKernel, KnownValues) {
  EXPECT_EQ(KeysKernel(0.0), 1.0);
  EXPECT_EQ(KeysKernel(1.0), 0.0);
  EXPECT_EQ(KeysKernel(-1.0), 0.0);
  EXPECT_EQ(KeysKernel(2.0), 0.0);
  EXPECT_EQ(KeysKernel(3.0), 0.0);
  EXPECT_DOUBLE_EQ(KeysKernel(0.5), 0.5625);
  EXPECT_DOUBLE_EQ(KeysKernel(-1.5), -0.0625);
}

TEST(KeysKernel, WeightsMatchKernelAndSumToOne) {
  for (double t = 0.0; t <= 1.0; t += 1.0 / 64.0) {
    double w[4];
    KeysWeights(t, w);
    EXPECT_NEAR(w[0], KeysKernel(1.0 + t), 1e-15) << t;
    EXPECT_NEAR(w[1], KeysKernel(t), 1e-15) << t;
    EXPECT_NEAR(w[2], KeysKernel(1.0 - t), 1e-15) << t;
    EXPECT_NEAR(w[3], KeysKernel(2.0 - t), 1e-15) << t;
    EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0, 1e-15) << t;
    // Reproduces linear and quadratic sequences: sum w_i (i - 1)^k = t^k.
    const double m1 = -w[0] + w[2] + 2.0 * w[3];
    const double m2 = w[0] + w[2] + 4.0 * w[3];
    EXPECT_NEAR(m1, t, 1e-15);
    EXPECT_NEAR(m2, t * t, 1e-15);
  }
  double w[4];
  KeysWeights(0.0, w);
  EXPECT_EQ(w[0], 0.0);
  EXPECT_EQ(w[1], 1.0);
  EXPECT_EQ(w[2], 0.0);
  EXPECT_EQ(w[3], 0.0);
}

TEST(DetectRegularGrid, AxisAlignedAndRotatedGrids) {
  const PointPatch axis = AxisGrid(7, 5, 1e-4, Plane);
  auto g = DetectRegularGrid(axis, kDefaultGridTolerance);
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(g->width, 7u);
  EXPECT_EQ(g->height, 5u);
  EXPECT_NEAR(g->col_step.x(), 1e-4, 1e-18);
  EXPECT_NEAR(g->col_step.y(), 0.0, 1e-18);
  EXPECT_NEAR(g->row_step.y(), 1e-4, 1e-18);
  EXPECT_NEAR(g->origin.x(), -0.0123, 1e-16);

  const double c = std::cos(0.5), s = std::sin(0.5);
  const PointPatch rot = MakeGrid(6, 9, {0.001, -0.002}, 2e-5 * Eigen::Vector2d(c, s),
                                  3e-5 * Eigen::Vector2d(-s, c), Plane);
  g = DetectRegularGrid(rot, kDefaultGridTolerance);
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(g->col_step.x(), 2e-5 * c, 1e-18);
  EXPECT_NEAR(g->row_step.x(), -3e-5 * s, 1e-18);
}

TEST(DetectRegularGrid, RejectsIrregularAndUnorganized) {
  PointPatch p = AxisGrid(8, 8, 1e-4, Plane);
  std::string why;
  p.points[27].x() += 1e-3 * 1e-4;  // 0.001 steps: beyond 1e-4
  EXPECT_FALSE(DetectRegularGrid(p, kDefaultGridTolerance, &why).has_value());
  EXPECT_NE(why.find("point 27"), std::string::npos) << why;
  EXPECT_TRUE(DetectRegularGrid(p, 1e-2).has_value());  // looser tolerance

  PointPatch unorganized = AxisGrid(8, 8, 1e-4, Plane);
  unorganized.width = unorganized.height = 0;
  EXPECT_FALSE(DetectRegularGrid(unorganized, kDefaultGridTolerance, &why).has_value());
  EXPECT_NE(why.find("not organized"), std::string::npos) << why;

  const PointPatch line = AxisGrid(8, 1, 1e-4, Plane);
  EXPECT_FALSE(DetectRegularGrid(line, kDefaultGridTolerance, &why).has_value());

  // All rows on top of each other: steps parallel (row step zero).
  const PointPatch flat = MakeGrid(4, 4, {0, 0}, {1e-4, 0}, {0, 0}, Plane);
  EXPECT_FALSE(DetectRegularGrid(flat, kDefaultGridTolerance, &why).has_value());
}

TEST(Bicubic, ReproducesNodesExactly) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e-4, 1e-4);
  const PointPatch in = AxisGrid(23, 17, 5e-5, [&](double, double) { return u(rng); });

  ResampleOptions opt;
  opt.spacing_m = 5e-5;
  ResampleReport rep;
  Result<PointPatch> out = Resample(in, opt, &rep);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(rep.method, ResampleMethod::kBicubic);
  ASSERT_EQ(out->width, 23u);
  ASSERT_EQ(out->height, 17u);
  for (std::size_t i = 0; i < in.size(); ++i) {
    ASSERT_EQ(out->points[i].z(), in.points[i].z()) << i;
    ASSERT_EQ(out->points[i].x(), in.points[i].x()) << i;
    ASSERT_EQ(out->points[i].y(), in.points[i].y()) << i;
  }

  // A grid of half the spacing: every other node is an input node.
  opt.spacing_m = 2.5e-5;
  out = Resample(in, opt, &rep);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  ASSERT_EQ(out->width, 45u);
  ASSERT_EQ(out->height, 33u);
  for (std::size_t r = 0; r < in.height; ++r) {
    for (std::size_t c = 0; c < in.width; ++c) {
      ASSERT_EQ(out->points[(2 * r) * out->width + 2 * c].z(), in.points[r * in.width + c].z())
          << c << "," << r;
    }
  }
}

// Resamples `in` at `spacing` with bicubic and compares with f at every
// output node; returns max |error| over nodes at least `margin` from the
// input's x, y bounds.
double MaxBicubicError(const PointPatch& in, double spacing, const Surface& f, double margin,
                       std::size_t* compared) {
  ResampleOptions opt;
  opt.spacing_m = spacing;
  opt.method = ResampleMethod::kBicubic;
  Result<PointPatch> out = Resample(in, opt);
  EXPECT_TRUE(out.ok()) << out.status().ToString();
  if (!out.ok()) return 1e300;
  const Rect b = XYBounds(in);
  double err = 0.0;
  *compared = 0;
  for (const auto& p : out->points) {
    if (p.x() < b.x_min + margin || p.x() > b.x_max - margin || p.y() < b.y_min + margin ||
        p.y() > b.y_max - margin) {
      continue;
    }
    err = std::max(err, std::abs(p.z() - f(p.x(), p.y())));
    ++*compared;
  }
  return err;
}

TEST(Bicubic, ReproducesPlanesAndQuadratics) {
  const double step = 1e-4;
  for (const Surface& f : {Surface(Plane), Surface(Quadratic)}) {
    const PointPatch in = AxisGrid(31, 24, step, f);
    std::size_t n = 0;
    // Interior (one step in from the edge) ...
    EXPECT_LE(MaxBicubicError(in, 0.37 * step, f, step, &n), 1e-12 * MaxAbsZ(in));
    EXPECT_GT(n, 4000u);
    // ... and, with Keys' boundary nodes, the border cells too.
    EXPECT_LE(MaxBicubicError(in, 0.37 * step, f, 0.0, &n), 1e-12 * MaxAbsZ(in));
  }
}

TEST(Bicubic, DoesNotReproduceCubicsButIsThirdOrder) {
  // Guards the tests above against a trivially exact interpolator: a cubic
  // term is not reproduced, and the error shrinks ~8x per halving of step.
  const Surface cubic = [](double x, double y) { return 1e3 * x * x * x + y * y; };
  std::size_t n = 0;
  const PointPatch coarse = MakeGrid(21, 21, {0, 0}, {2e-4, 0}, {0, 2e-4}, cubic);
  const PointPatch fine = MakeGrid(41, 41, {0, 0}, {1e-4, 0}, {0, 1e-4}, cubic);
  const double e_coarse = MaxBicubicError(coarse, 0.3e-4, cubic, 4e-4, &n);
  const double e_fine = MaxBicubicError(fine, 0.3e-4, cubic, 4e-4, &n);
  EXPECT_GT(e_coarse, 1e-6 * MaxAbsZ(coarse));  // far above rounding
  EXPECT_GT(e_coarse / e_fine, 6.0);
  EXPECT_LT(e_coarse / e_fine, 10.0);
}

TEST(Bicubic, RotatedGridReproducesQuadraticAndDropsOutsideNodes) {
  const double c = std::cos(0.4), s = std::sin(0.4);
  const double step = 1e-4;
  const PointPatch in = MakeGrid(25, 20, {0.002, -0.001}, step * Eigen::Vector2d(c, s),
                                 step * Eigen::Vector2d(-s, c), Quadratic);
  ResampleOptions opt;
  opt.spacing_m = 0.5 * step;
  ResampleReport rep;
  Result<PointPatch> out = Resample(in, opt, &rep);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(rep.method, ResampleMethod::kBicubic);
  // The bounding box of a rotated grid has corners without data.
  EXPECT_GT(rep.holes, 0u);
  EXPECT_EQ(rep.holes + out->size(), rep.grid_width * rep.grid_height);
  EXPECT_FALSE(out->organized());
  double err = 0.0;
  for (const auto& p : out->points) err = std::max(err, std::abs(p.z() - Quadratic(p.x(), p.y())));
  EXPECT_LE(err, 1e-12 * MaxAbsZ(in));
  // Area check: kept nodes cover the parallelogram (25-1) x (20-1) steps.
  const double kept_area = static_cast<double>(out->size()) * opt.spacing_m * opt.spacing_m;
  EXPECT_NEAR(kept_area, 24.0 * 19.0 * step * step, 0.05 * 24.0 * 19.0 * step * step);
}

TEST(Bicubic, TwoNodeAxisReproducesPlanes) {
  const PointPatch in = AxisGrid(2, 6, 1e-4, Plane);
  std::size_t n = 0;
  EXPECT_LE(MaxBicubicError(in, 0.25e-4, Plane, 0.0, &n), 1e-12 * MaxAbsZ(in));
  EXPECT_GT(n, 0u);
}

TEST(Bicubic, SlightlyIrregularOrganizedCloudIsResampledAsScattered) {
  // A structured-light style cloud: organized, x, y off the grid by ~1% of
  // the step.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-1e-6, 1e-6);
  PointPatch in = AxisGrid(30, 30, 1e-4, Quadratic);
  for (auto& p : in.points) {
    p.x() += jitter(rng);
    p.y() += jitter(rng);
    p.z() = Quadratic(p.x(), p.y());
  }
  ResampleOptions opt;
  opt.spacing_m = 0.5e-4;
  ResampleReport rep;
  Result<PointPatch> out = Resample(in, opt, &rep);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(rep.method, ResampleMethod::kScattered);
  EXPECT_NE(rep.not_a_grid_reason.find("off the fitted grid"), std::string::npos)
      << rep.not_a_grid_reason;
  double err = 0.0;
  for (const auto& p : out->points) err = std::max(err, std::abs(p.z() - Quadratic(p.x(), p.y())));
  EXPECT_LE(err, 1e-10 * MaxAbsZ(in));

  opt.method = ResampleMethod::kBicubic;
  out = Resample(in, opt);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(out.status().message().find("regular grid"), std::string::npos)
      << out.status().message();
}

}  // namespace
}  // namespace clawplan
