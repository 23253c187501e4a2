// NeighbourGrid against a brute-force k-nearest search.
#include "clawplan/resample/neighbour_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace clawplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> BruteForce(const std::vector<Eigen::Vector3d>& pts, double x, double y,
                               std::size_t k) {
  std::vector<double> d2;
  for (const auto& p : pts) {
    d2.push_back((p.x() - x) * (p.x() - x) + (p.y() - y) * (p.y() - y));
  }
  std::sort(d2.begin(), d2.end());
  d2.resize(std::min(k, d2.size()));
  return d2;
}

void ExpectMatchesBruteForce(const std::vector<Eigen::Vector3d>& pts,
                             const std::vector<Eigen::Vector2d>& queries, std::size_t k) {
  const NeighbourGrid grid(pts);
  std::vector<NeighbourGrid::Neighbour> out(k);
  for (const auto& q : queries) {
    const std::size_t n = grid.Nearest(q.x(), q.y(), k, kInf, out.data());
    const std::vector<double> want = BruteForce(pts, q.x(), q.y(), k);
    ASSERT_EQ(n, want.size());
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_EQ(out[i].d2, want[i]) << "query (" << q.x() << ", " << q.y() << ") rank " << i;
      const auto& p = pts[out[i].index];
      ASSERT_EQ(out[i].x, p.x());
      ASSERT_EQ(out[i].y, p.y());
      ASSERT_EQ(out[i].z, p.z());
    }
  }
}

std::vector<Eigen::Vector2d> Queries(std::mt19937_64& rng, double lo, double hi, int n) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Eigen::Vector2d> q;
  for (int i = 0; i < n; ++i) q.emplace_back(u(rng), u(rng));
  return q;
}

TEST(NeighbourGrid, UniformCloudMatchesBruteForce) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1e-2);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 3000; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  // Queries inside and well outside the data.
  ExpectMatchesBruteForce(pts, Queries(rng, -5e-3, 1.5e-2, 300), 17);
  ExpectMatchesBruteForce(pts, Queries(rng, 0.0, 1e-2, 100), 1);
  ExpectMatchesBruteForce(pts, Queries(rng, 0.0, 1e-2, 50), 64);
}

TEST(NeighbourGrid, ClustersDuplicatesAndLines) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0.0, 1e-5);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 500; ++i) pts.emplace_back(g(rng), g(rng), 0.0);         // cluster
  for (int i = 0; i < 500; ++i) pts.emplace_back(1e-2 + g(rng), g(rng), 1.0);  // cluster
  for (int i = 0; i < 50; ++i) pts.emplace_back(5e-3, 5e-3, 2.0);              // duplicates
  ExpectMatchesBruteForce(pts, Queries(rng, -2e-3, 1.2e-2, 200), 20);

  std::vector<Eigen::Vector3d> line;  // all on one x, y line: a 1-D grid
  for (int i = 0; i < 400; ++i) line.emplace_back(i * 1e-5, 2.0 * i * 1e-5, 0.0);
  ExpectMatchesBruteForce(line, Queries(rng, -1e-3, 1e-2, 200), 17);

  std::vector<Eigen::Vector3d> spot(30, Eigen::Vector3d(1.0, 2.0, 3.0));  // one x, y
  ExpectMatchesBruteForce(spot, Queries(rng, 0.0, 3.0, 20), 17);
}

TEST(NeighbourGrid, FewerPointsThanK) {
  const std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const NeighbourGrid grid(pts);
  NeighbourGrid::Neighbour out[8];
  EXPECT_EQ(grid.Nearest(0.1, 0.1, 8, kInf, out), 3u);
  EXPECT_EQ(out[0].index, 0u);

  const NeighbourGrid empty(std::vector<Eigen::Vector3d>{});
  EXPECT_EQ(empty.Nearest(0.0, 0.0, 8, kInf, out), 0u);
}

TEST(NeighbourGrid, MaxNearestGivesHoles) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) pts.emplace_back(i * 1e-4, j * 1e-4, 0.0);
  }
  const NeighbourGrid grid(pts);
  NeighbourGrid::Neighbour out[16];
  // Nearest point exactly 0.5e-4 away.
  EXPECT_EQ(grid.Nearest(0.5e-4, 0.0, 16, 0.51e-4, out), 16u);
  EXPECT_EQ(grid.Nearest(0.5e-4, 0.0, 16, 0.49e-4, out), 0u);
  // Far outside the data.
  EXPECT_EQ(grid.Nearest(1.0, 1.0, 16, 1e-3, out), 0u);
  EXPECT_EQ(grid.Nearest(-1e-3, 1e-3, 16, 0.99e-3, out), 0u);
  EXPECT_EQ(grid.Nearest(-1e-3, 1e-3, 16, 1.01e-3, out), 16u);
}

}  // namespace
}  // namespace clawplan
