// InferGridShape: the grid shape of points listed row by row, and the lists
// that are not grids.
#include "clawplan/resample/grid_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/synth/synthetic_wall.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;
using Points = std::vector<Eigen::Vector3d>;

// cols x rows nodes, row by row: node (c, r) at origin + c * a + r * b,
// z = a little relief so that z plays no part.
Points Grid(std::size_t cols, std::size_t rows, Eigen::Vector2d a, Eigen::Vector2d b,
            Eigen::Vector2d origin = {0.0123, -0.0456}) {
  Points p;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      const Eigen::Vector2d xy = origin + static_cast<double>(c) * a + static_cast<double>(r) * b;
      p.emplace_back(xy.x(), xy.y(), 1e-5 * std::sin(3.0 * c + 7.0 * r));
    }
  }
  return p;
}

void ExpectShape(const Points& points, std::size_t width, std::size_t height) {
  std::string why;
  const std::optional<RegularGrid> g = InferGridShape(points, kDefaultGridTolerance, &why);
  ASSERT_TRUE(g.has_value()) << why;
  EXPECT_EQ(g->width, width);
  EXPECT_EQ(g->height, height);
}

// Not a grid; the reason contains `reason`.
void ExpectNoGrid(const Points& points, const std::string& reason) {
  std::string why;
  const std::optional<RegularGrid> g = InferGridShape(points, kDefaultGridTolerance, &why);
  EXPECT_FALSE(g.has_value()) << "found " << g->width << " x " << g->height;
  EXPECT_THAT(why, HasSubstr(reason));
}

TEST(InferGridShape, RowMajorXFastest) {
  const Points p = Grid(7, 5, {1e-4, 0}, {0, 1e-4});
  ExpectShape(p, 7, 5);
  const std::optional<RegularGrid> g = InferGridShape(p);
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(g->col_step.x(), 1e-4, 1e-15);
  EXPECT_NEAR(g->row_step.y(), 1e-4, 1e-15);
}

TEST(InferGridShape, RowMajorYFastest) {
  // Runs of 5 points along y, 7 such runs along x: width is the fast run.
  const Points p = Grid(5, 7, {0, 2e-4}, {1e-4, 0});
  ExpectShape(p, 5, 7);
  const std::optional<RegularGrid> g = InferGridShape(p);
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(g->col_step.y(), 2e-4, 1e-15);
  EXPECT_NEAR(g->row_step.x(), 1e-4, 1e-15);
}

TEST(InferGridShape, AnySignOfSteps) {
  ExpectShape(Grid(6, 4, {-1e-4, 0}, {0, 1e-4}), 6, 4);
  ExpectShape(Grid(6, 4, {1e-4, 0}, {0, -1e-4}), 6, 4);
  ExpectShape(Grid(6, 4, {-1e-4, 0}, {0, -1e-4}), 6, 4);
  ExpectShape(Grid(4, 6, {0, -1e-4}, {-3e-4, 0}), 4, 6);
}

TEST(InferGridShape, RotatedAndShearedGrids) {
  const double t = 0.5236;  // ~30 degrees
  const Eigen::Vector2d a(std::cos(t), std::sin(t)), b(-std::sin(t), std::cos(t));
  ExpectShape(Grid(9, 11, 4e-6 * a, 4e-6 * b), 9, 11);
  ExpectShape(Grid(9, 11, 4e-6 * a, 4e-6 * (b + 0.3 * a)), 9, 11);  // sheared
}

TEST(InferGridShape, SmallestGridIsTwoByTwo) {
  ExpectShape(Grid(2, 2, {1, 0}, {0, 1}), 2, 2);
  ExpectShape(Grid(2, 3, {1, 0}, {0, 1}), 2, 3);
  ExpectShape(Grid(3, 2, {1, 0}, {0, 1}), 3, 2);
}

TEST(InferGridShape, SyntheticWallAsGenerated) {
  RoughWallOptions o;
  o.nx = 40;
  o.ny = 25;
  const PointPatch wall = MakeGaussianRoughWall(o);
  ExpectShape(wall.points, 40, 25);
}

TEST(InferGridShape, JitterWithinToleranceIsAGrid) {
  const double step = 1e-4;
  Points p = Grid(10, 8, {step, 0}, {0, step});
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.3e-4 * step, 0.3e-4 * step);
  for (auto& q : p) {
    q.x() += u(rng);
    q.y() += u(rng);
  }
  ExpectShape(p, 10, 8);
}

TEST(InferGridShape, JitterBeyondToleranceIsNot) {
  const double step = 1e-4;
  Points p = Grid(10, 8, {step, 0}, {0, step});
  p[45].x() += 3e-4 * step;  // one point 3e-4 steps off: beyond 1e-4
  ExpectNoGrid(p, "point 45");
  // A scanner's xy noise: a few percent of the step everywhere.
  Points q = Grid(10, 8, {step, 0}, {0, step});
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-0.03 * step, 0.03 * step);
  for (auto& r : q) {
    r.x() += u(rng);
    r.y() += u(rng);
  }
  EXPECT_FALSE(InferGridShape(q).has_value());
}

TEST(InferGridShape, OneMissingPointIsNot) {
  // 35 points less one: 34 = 2 x 17, so a wrong width of 2 must fail the fit.
  const Points full = Grid(7, 5, {1e-4, 0}, {0, 1e-4});
  for (std::size_t missing : {0u, 2u, 6u, 7u, 20u, 34u}) {
    SCOPED_TRACE(missing);
    Points p = full;
    p.erase(p.begin() + static_cast<std::ptrdiff_t>(missing));
    std::string why;
    EXPECT_FALSE(InferGridShape(p, kDefaultGridTolerance, &why).has_value());
    EXPECT_FALSE(why.empty());
  }
}

TEST(InferGridShape, DuplicatedPointIsNot) {
  Points last = Grid(6, 5, {1e-4, 0}, {0, 1e-4});
  last.push_back(last.back());
  ExpectNoGrid(last, "not a whole number of rows");
  Points first = Grid(6, 5, {1e-4, 0}, {0, 1e-4});
  first.insert(first.begin(), first.front());
  ExpectNoGrid(first, "points 0 and 1");
  // A whole row repeated keeps n a multiple of w; the fit rejects it.
  Points row = Grid(6, 5, {1e-4, 0}, {0, 1e-4});
  row.insert(row.end(), row.end() - 6, row.end());
  ExpectNoGrid(row, "off the fitted grid");
}

TEST(InferGridShape, TooFewPointsAndOneRowAreNot) {
  ExpectNoGrid({}, "0 points");
  ExpectNoGrid(Grid(2, 1, {1e-4, 0}, {0, 1e-4}), "2 points");
  ExpectNoGrid(Grid(3, 1, {1e-4, 0}, {0, 1e-4}), "3 points");
  ExpectNoGrid(Grid(50, 1, {1e-4, 0}, {0, 1e-4}), "one row");
  ExpectNoGrid(Grid(1, 50, {0, 1e-4}, {1e-4, 0}), "one row");  // a column is a row too
}

TEST(InferGridShape, ScatteredAndSerpentineAreNot) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  Points scattered;
  for (int i = 0; i < 1000; ++i) scattered.emplace_back(u(rng), u(rng), u(rng));
  EXPECT_FALSE(InferGridShape(scattered).has_value());

  Points serpentine = Grid(6, 4, {1e-4, 0}, {0, 1e-4});
  for (std::size_t r = 1; r < 4; r += 2) {
    std::reverse(serpentine.begin() + static_cast<std::ptrdiff_t>(6 * r),
                 serpentine.begin() + static_cast<std::ptrdiff_t>(6 * r + 6));
  }
  EXPECT_FALSE(InferGridShape(serpentine).has_value());
}

TEST(InferGridShape, NonFiniteCoordinatesAreNot) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i : {0u, 1u, 2u, 13u, 23u}) {
    for (double bad : {nan, inf, -inf}) {
      Points p = Grid(6, 4, {1e-4, 0}, {0, 1e-4});
      p[i].y() = bad;
      EXPECT_FALSE(InferGridShape(p).has_value()) << i << " " << bad;
    }
  }
  Points nan_z = Grid(6, 4, {1e-4, 0}, {0, 1e-4});
  nan_z[7].z() = nan;
  ExpectNoGrid(nan_z, "point 7 is not finite");
}

}  // namespace
}  // namespace clawplan
