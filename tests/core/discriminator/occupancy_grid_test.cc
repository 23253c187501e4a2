// OccupancyGrid: the cells, the exact-touch rule and the limits.
#include "clawplan/discriminator/occupancy_grid.h"

#include <cmath>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/synth/synthetic_wall.h"
#include "clawplan/tiling/tiled_discriminator.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;

// A 4 x 4 grid of points 1 m apart (cells of 1 m: one point each), with the
// point (1, 2) missing: cell (1, 2) is empty.
std::vector<Eigen::Vector3d> GridWithHole() {
  std::vector<Eigen::Vector3d> points;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      if (i == 1 && j == 2) continue;
      points.emplace_back(i, j, 0);
    }
  }
  return points;
}

TEST(OccupancyGrid, CellsAnchoredAtTheBoundingBox) {
  const std::vector<Eigen::Vector3d> points = GridWithHole();
  Result<OccupancyGrid> g = OccupancyGrid::Build(points, 1.0);
  ASSERT_TRUE(g.ok()) << g.status().ToString();
  EXPECT_EQ(g->cells_x(), 4u);
  EXPECT_EQ(g->cells_y(), 4u);
  EXPECT_EQ(g->occupied_cells(), 15u);
  // The empty cell is [1, 2) x [2, 3): its closest point to (0.5, 2.5) is
  // at distance 0.5.
  EXPECT_TRUE(g->NearEmptyCell(0.5, 2.5, 0.5001));
  EXPECT_FALSE(g->NearEmptyCell(0.5, 2.5, 0.5));  // exactly touching: kept
  // Inside the grid, 0.943 from the hole, 1.2 from the empty row below.
  EXPECT_FALSE(g->NearEmptyCell(2.5, 1.2, 0.9));
  EXPECT_TRUE(g->NearEmptyCell(2.5, 1.2, 0.95));
  // Every cell outside the bounding box is empty.
  EXPECT_TRUE(g->NearEmptyCell(3.5, 0.5, 0.5001));
  EXPECT_FALSE(g->NearEmptyCell(3.5, 0.5, 0.5));
  EXPECT_TRUE(g->NearEmptyCell(-10.0, 0.5, 0.1));  // far outside
  EXPECT_TRUE(g->NearEmptyCell(1e300, -1e300, 1e-9));
}

TEST(OccupancyGrid, RefusesBadCellsAndTooManyCells) {
  const std::vector<Eigen::Vector3d> points = GridWithHole();
  for (double bad : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    Result<OccupancyGrid> g = OccupancyGrid::Build(points, bad);
    ASSERT_FALSE(g.ok());
    EXPECT_EQ(g.status().code(), StatusCode::kInvalidArgument);
    EXPECT_THAT(g.status().message(), HasSubstr("occupancy_cell_m"));
  }
  Result<OccupancyGrid> tiny = OccupancyGrid::Build(points, 1e-6);
  ASSERT_FALSE(tiny.ok());
  EXPECT_THAT(tiny.status().message(), HasSubstr("use a larger cell"));
  EXPECT_FALSE(OccupancyGrid::Build(std::vector<Eigen::Vector3d>{}, 1.0).ok());
}

// A gridded wall with a hole: with the occupancy footprint no contact
// centre lies within r of the hole; the bounding-box footprint alone places
// some there, and without the option the answer is the bounding-box one.
TEST(OccupancyFootprint, NoContactOverAHole) {
  RoughWallOptions wall;
  wall.nx = wall.ny = 40;
  wall.seed = 11;
  const PointPatch full = MakeGaussianRoughWall(wall);
  Eigen::Vector2d hole = Eigen::Vector2d::Zero();  // the middle of the wall
  for (const Eigen::Vector3d& p : full.points) hole += p.head<2>();
  hole /= static_cast<double>(full.points.size());
  const double hole_radius = 15e-6;
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3d& p : full.points) {
    if ((p.head<2>() - hole).norm() >= hole_radius) points.push_back(p);
  }
  DiscriminatorOptions options;
  options.hook_radius_m = 10e-6;
  Result<DiscriminatorResult> plain = Discriminate(points, options);
  options.occupancy_cell_m = 8e-6;  // two grid spacings
  Result<DiscriminatorResult> occupied = Discriminate(points, options);
  ASSERT_TRUE(plain.ok() && occupied.ok());
  auto centres_in_hole = [&](const DiscriminatorResult& r) {
    int n = 0;
    for (const Contact& c : r.contacts.contacts) {
      n += (c.centre.head<2>() - hole).norm() < hole_radius;
    }
    return n;
  };
  EXPECT_GT(centres_in_hole(*plain), 0);
  EXPECT_EQ(centres_in_hole(*occupied), 0);
  EXPECT_GT(occupied->summary.contactable_triangles, 0u);
  EXPECT_LT(occupied->summary.contactable_triangles, plain->summary.contactable_triangles);
  // Tiles do not see the whole cloud's grid: refused, not silently ignored.
  Result<ContactSet> tiled = FindContactsTiled(points, options, TilingOptions{});
  ASSERT_FALSE(tiled.ok());
  EXPECT_EQ(tiled.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(tiled.status().message(), HasSubstr("occupancy_cell_m"));
  options.occupancy_cell_m = -1;
  EXPECT_EQ(Discriminate(points, options).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace clawplan
