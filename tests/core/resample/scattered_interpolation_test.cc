// Moving-least-squares quadratic interpolation of scattered clouds.
#include "clawplan/resample/scattered_interpolation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "clawplan/resample/grid_resampler.h"

namespace clawplan {
namespace {

using Surface = std::function<double(double, double)>;

double Plane(double x, double y) { return 3e-4 - 0.4 * x + 0.25 * y; }
double Quadratic(double x, double y) {
  return -1e-5 + 0.01 * x + 0.03 * y - 6.0 * x * x + 2.0 * x * y + 3.0 * y * y;
}

// A jittered lattice (spacing h, jitter +-0.45 h) over [0, n h)^2 plus an
// offset far from 0, z = f.
PointPatch Jittered(int n, double h, const Surface& f, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> j(-0.45 * h, 0.45 * h);
  PointPatch p;
  p.source = "jittered";
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double x = 0.05 + c * h + j(rng), y = -0.03 + r * h + j(rng);
      p.points.emplace_back(x, y, f(x, y));
    }
  }
  return p;
}

double MaxAbsZ(const PointPatch& p) {
  double m = 0.0;
  for (const auto& q : p.points) m = std::max(m, std::abs(q.z()));
  return m;
}

TEST(ScatteredInterpolation, ReproducesPlaneAndQuadraticOnJitteredPoints) {
  for (const Surface& f : {Surface(Plane), Surface(Quadratic)}) {
    const PointPatch in = Jittered(60, 1e-4, f, 11);
    Result<ScatteredInterpolator> interp = ScatteredInterpolator::Create(in, {});
    ASSERT_TRUE(interp.ok()) << interp.status().ToString();
    const double scale = MaxAbsZ(in);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> ux(0.05, 0.05 + 59e-4), uy(-0.03, -0.03 + 59e-4);
    double err = 0.0;
    for (int i = 0; i < 5000; ++i) {
      const double x = ux(rng), y = uy(rng);
      double z;
      ASSERT_TRUE(interp->Evaluate(x, y, &z)) << x << " " << y;
      err = std::max(err, std::abs(z - f(x, y)));
    }
    // At the input points themselves too.
    for (const auto& p : in.points) {
      double z;
      ASSERT_TRUE(interp->Evaluate(p.x(), p.y(), &z));
      err = std::max(err, std::abs(z - p.z()));
    }
    EXPECT_LE(err, 1e-10 * scale);
  }
}

TEST(ScatteredInterpolation, DoesNotReproduceCubics) {
  // The exactness above is a property of the quadratic basis, not a
  // tautology: a cubic term leaves an error.
  const Surface cubic = [](double x, double y) {
    return 1e4 * (x - 0.05) * (x - 0.05) * (x - 0.05);
  };
  const PointPatch in = Jittered(30, 1e-4, cubic, 4);
  Result<ScatteredInterpolator> interp = ScatteredInterpolator::Create(in, {});
  ASSERT_TRUE(interp.ok());
  double err = 0.0;
  for (double x = 0.0505; x < 0.0525; x += 1.3e-5) {
    double z;
    ASSERT_TRUE(interp->Evaluate(x, -0.0285, &z));
    err = std::max(err, std::abs(z - cubic(x, -0.0285)));
  }
  EXPECT_GT(err, 1e-6 * MaxAbsZ(in));
}

// The k nearest neighbours of (x, y) as a sorted index list.
std::vector<std::uint32_t> NearestSet(const NeighbourGrid& grid, double x, double y,
                                      std::size_t k) {
  std::vector<NeighbourGrid::Neighbour> nb(k);
  const std::size_t n = grid.Nearest(x, y, k, std::numeric_limits<double>::infinity(), nb.data());
  std::vector<std::uint32_t> idx;
  for (std::size_t i = 0; i < n; ++i) idx.push_back(nb[i].index);
  std::sort(idx.begin(), idx.end());
  return idx;
}

TEST(ScatteredInterpolation, IsContinuousWhereTheNeighbourSetChanges) {
  // Walk along a line over a rough surface; wherever the set of the 16
  // nearest points changes, bisect to a few ulps and compare both sides.
  // The (k+1)-th-neighbour radius makes the swapped point's weight vanish,
  // so there is no jump (a radius of, say, 1.1 x the k-th distance would
  // jump by ~1e-8 here).
  const Surface rough = [](double x, double y) {
    return 1e-4 * std::sin(3e4 * x) * std::cos(2e4 * y);
  };
  const PointPatch in = Jittered(40, 1e-4, rough, 8);
  Result<ScatteredInterpolator> interp = ScatteredInterpolator::Create(in, {});
  ASSERT_TRUE(interp.ok());
  const NeighbourGrid grid(in.points);
  const std::size_t k = ScatteredOptions{}.neighbours;
  auto at = [&](double t, double* x, double* y) {
    *x = 0.0505 + t * 2e-3;
    *y = -0.0285 + t * 0.7e-3;
  };
  int events = 0;
  double max_jump = 0.0;
  double x, y;
  at(0.0, &x, &y);
  std::vector<std::uint32_t> prev = NearestSet(grid, x, y, k);
  const int steps = 2000;
  for (int i = 1; i <= steps; ++i) {
    double a = static_cast<double>(i - 1) / steps, b = static_cast<double>(i) / steps;
    at(b, &x, &y);
    std::vector<std::uint32_t> cur = NearestSet(grid, x, y, k);
    if (cur == prev) continue;
    ++events;
    for (int it = 0; it < 200 && b - a > 4e-16; ++it) {
      const double m = 0.5 * (a + b);
      at(m, &x, &y);
      if (NearestSet(grid, x, y, k) == prev)
        a = m;
      else
        b = m;
    }
    double za, zb;
    at(a, &x, &y);
    ASSERT_TRUE(interp->Evaluate(x, y, &za));
    at(b, &x, &y);
    ASSERT_TRUE(interp->Evaluate(x, y, &zb));
    max_jump = std::max(max_jump, std::abs(za - zb));
    prev = std::move(cur);
  }
  EXPECT_GT(events, 20);
  EXPECT_LT(max_jump, 1e-13);
}

TEST(ScatteredInterpolation, HolesBeyondMaxGap) {
  // Two patches 10 spacings apart: the band between them is a hole.
  PointPatch in = Jittered(20, 1e-4, Plane, 1);
  const PointPatch right = Jittered(20, 1e-4, Plane, 2);
  for (auto p : right.points) {
    p.x() += 3e-3;
    p.z() = Plane(p.x(), p.y());
    in.points.push_back(p);
  }
  Result<ScatteredInterpolator> interp = ScatteredInterpolator::Create(in, {});
  ASSERT_TRUE(interp.ok());
  EXPECT_GT(interp->typical_spacing_m(), 0.3e-4);
  EXPECT_LT(interp->typical_spacing_m(), 1.2e-4);
  EXPECT_DOUBLE_EQ(interp->max_gap_m(), 2.0 * interp->typical_spacing_m());
  double z;
  EXPECT_TRUE(interp->Evaluate(0.051, -0.029, &z));
  EXPECT_FALSE(interp->Evaluate(0.0525, -0.029, &z));  // middle of the gap

  ResampleOptions opt;
  opt.spacing_m = 0.5e-4;
  ResampleReport rep;
  Result<PointPatch> out = Resample(in, opt, &rep);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(rep.method, ResampleMethod::kScattered);
  EXPECT_GT(rep.holes, 0u);
  EXPECT_EQ(rep.holes + out->size(), rep.grid_width * rep.grid_height);
  EXPECT_FALSE(out->organized());
  EXPECT_EQ(rep.max_gap_m, interp->max_gap_m());
  for (const auto& p : out->points) {
    // Every kept node lies on the reported grid.
    const double i = (p.x() - rep.x0) / rep.spacing_m, j = (p.y() - rep.y0) / rep.spacing_m;
    ASSERT_NEAR(i, std::round(i), 1e-6);
    ASSERT_NEAR(j, std::round(j), 1e-6);
    ASSERT_NEAR(p.z(), Plane(p.x(), p.y()), 1e-12);
  }

  // An explicit max_gap_m bridges the gap; infinity never leaves a hole.
  opt.scattered.max_gap_m = std::numeric_limits<double>::infinity();
  out = Resample(in, opt, &rep);
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(rep.holes, 0u);
  EXPECT_TRUE(out->organized());
}

TEST(ScatteredInterpolation, DegenerateInputsStayFinite) {
  // Collinear x, y (a single profile line): quadratic and plane fits are
  // singular; the fit along the line reproduces a height linear along it,
  // and off the line gives the value at the projection.
  PointPatch line;
  for (int i = 0; i < 100; ++i) line.points.emplace_back(i * 1e-5, 0.0, 1e-6 * i);
  Result<ScatteredInterpolator> interp =
      ScatteredInterpolator::Create(line, {.neighbours = 16, .max_gap_m = 1.0});
  ASSERT_TRUE(interp.ok());
  double z = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(interp->Evaluate(5.03e-4, 0.0, &z));
  EXPECT_NEAR(z, 5.03e-5, 1e-18);
  ASSERT_TRUE(interp->Evaluate(5.03e-4, 1e-5, &z));
  EXPECT_NEAR(z, 5.03e-5, 1e-18);

  // Two dense scan lines far apart. Midway the neighbours lie on both
  // lines (v^2 undetermined: the plane fit); near a line they all lie on it
  // (the fit along the line). Both are exact for a plane on the lines.
  PointPatch lines;
  for (int i = 0; i < 200; ++i) {
    for (double y : {0.0, 1e-3}) lines.points.emplace_back(i * 1e-5, y, Plane(i * 1e-5, y));
  }
  interp = ScatteredInterpolator::Create(lines, {.neighbours = 16, .max_gap_m = 1.0});
  ASSERT_TRUE(interp.ok());
  for (double y : {0.0, 5e-4, 1e-3}) {
    ASSERT_TRUE(interp->Evaluate(1.003e-3, y, &z));
    EXPECT_NEAR(z, Plane(1.003e-3, y), 1e-15) << y;
  }

  // Fewer points than neighbours + 1: all are used; a plane is still exact.
  PointPatch few;
  const double xs[] = {0.0, 1.0, 0.0, 1.0, 0.5, 0.2, 0.9, 0.3, 0.7, 0.45};
  const double ys[] = {0.0, 0.0, 1.0, 1.0, 0.5, 0.8, 0.3, 0.1, 0.6, 0.95};
  for (int i = 0; i < 10; ++i) few.points.emplace_back(xs[i], ys[i], Plane(xs[i], ys[i]));
  interp = ScatteredInterpolator::Create(few, {});
  ASSERT_TRUE(interp.ok());
  ASSERT_TRUE(interp->Evaluate(0.4, 0.4, &z));
  EXPECT_NEAR(z, Plane(0.4, 0.4), 1e-12);

  // Duplicated points: no division by zero.
  PointPatch dup;
  for (int i = 0; i < 40; ++i) dup.points.emplace_back(0.0, 0.0, 2.0);
  interp = ScatteredInterpolator::Create(dup, {});
  ASSERT_TRUE(interp.ok());
  ASSERT_TRUE(interp->Evaluate(0.0, 0.0, &z));
  EXPECT_EQ(z, 2.0);
  ASSERT_TRUE(interp->Evaluate(0.3, 0.0, &z));  // max_gap is infinite here
  EXPECT_EQ(z, 2.0);
}

TEST(ScatteredInterpolation, OptionErrors) {
  const PointPatch in = Jittered(10, 1e-4, Plane, 1);
  auto code = [&](ScatteredOptions o) {
    return ScatteredInterpolator::Create(in, o).status().code();
  };
  EXPECT_EQ(code({.neighbours = 5}), StatusCode::kInvalidArgument);
  EXPECT_EQ(code({.neighbours = 65}), StatusCode::kInvalidArgument);
  EXPECT_EQ(code({.neighbours = 16, .max_gap_m = -1.0}), StatusCode::kInvalidArgument);
  EXPECT_EQ(code({.neighbours = 16, .max_gap_m = std::nan("")}), StatusCode::kInvalidArgument);
  EXPECT_TRUE(ScatteredInterpolator::Create(in, {.neighbours = 6}).ok());
  EXPECT_TRUE(ScatteredInterpolator::Create(in, {.neighbours = 64}).ok());
  Result<ScatteredInterpolator> r = ScatteredInterpolator::Create(in, {.neighbours = 5});
  EXPECT_NE(r.status().message().find("neighbours"), std::string::npos);
  EXPECT_EQ(ScatteredInterpolator::Create(PointPatch{}, {}).status().code(),
            StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace clawplan
