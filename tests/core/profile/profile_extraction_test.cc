#include "clawplan/profile/profile_extraction.h"

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/profile/discriminator_2d.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;

constexpr double kUm = 1e-6;
constexpr double kSpacing = 4 * kUm;

double Height(double x, double y) {
  return 20 * kUm * std::sin(x / (37 * kUm)) * std::cos(y / (23 * kUm));
}

// A 11 x 21 organized grid, 4 µm spacing, x in [-20, 20] µm, y in [0, 80].
PointPatch Grid() {
  PointPatch patch;
  patch.width = 11;
  patch.height = 21;
  patch.source = "grid";
  patch.origin = Eigen::Vector3d(0.25, 0.5, 0.125);  // not used by the cut
  for (std::size_t row = 0; row < patch.height; ++row) {
    for (std::size_t col = 0; col < patch.width; ++col) {
      const double x = (static_cast<double>(col) - 5) * kSpacing;
      const double y = static_cast<double>(row) * kSpacing;
      patch.points.emplace_back(x, y, Height(x, y));
    }
  }
  return patch;
}

TEST(ExtractProfileTest, OneGridColumn) {
  ProfileExtractionOptions o;
  o.line_point = Eigen::Vector2d(2 * kSpacing, 10 * kUm);
  ProfileExtractionStats stats;
  const Result<Profile> r = ExtractProfile(Grid(), o, &stats);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 21u);
  EXPECT_EQ(stats.num_in_band, 21u);
  EXPECT_EQ(stats.num_samples, 21u);
  const double x = 2 * kSpacing;
  for (std::size_t row = 0; row < 21; ++row) {
    const double y = static_cast<double>(row) * kSpacing;
    EXPECT_EQ(r->points[row].v, y - 10 * kUm);
    EXPECT_EQ(r->points[row].u, Height(x, y));
  }
  EXPECT_EQ(r->source, "grid");
}

TEST(ExtractProfileTest, BandOfThreeColumnsIsSortedByVThenU) {
  ProfileExtractionOptions o;
  o.half_width = kSpacing;  // the columns at exactly +-w are kept
  const Result<Profile> r = ExtractProfile(Grid(), o);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->size(), 63u);
  for (std::size_t i = 0; i + 1 < r->size(); ++i) {
    const ProfilePoint& a = r->points[i];
    const ProfilePoint& b = r->points[i + 1];
    EXPECT_TRUE(a.v < b.v || (a.v == b.v && a.u <= b.u)) << i;
  }
  for (std::size_t row = 0; row < 21; ++row) {
    std::vector<double> us;
    for (double x : {-kSpacing, 0.0, kSpacing}) {
      us.push_back(Height(x, static_cast<double>(row) * kSpacing));
    }
    std::sort(us.begin(), us.end());
    for (int k = 0; k < 3; ++k) EXPECT_EQ(r->points[3 * row + k].u, us[k]);
  }
}

TEST(ExtractProfileTest, ObliqueLineMatchesDirectProjection) {
  const PointPatch patch = Grid();
  ProfileExtractionOptions o;
  o.line_point = Eigen::Vector2d(-3 * kUm, 40 * kUm);
  o.line_direction = Eigen::Vector2d(2, 5);  // not unit
  o.half_width = 6 * kUm;
  const Result<Profile> r = ExtractProfile(patch, o);
  ASSERT_TRUE(r.ok());
  const Eigen::Vector2d n = o.line_direction.normalized();
  std::vector<std::pair<double, double>> expected;  // (v, u)
  for (const Eigen::Vector3d& p : patch.points) {
    const Eigen::Vector2d d(p.x() - o.line_point.x(), p.y() - o.line_point.y());
    const double perp = std::abs(d.x() * n.y() - d.y() * n.x());
    if (perp <= o.half_width) expected.emplace_back(d.dot(n), p.z());
  }
  std::sort(expected.begin(), expected.end());
  ASSERT_EQ(r->size(), expected.size());
  ASSERT_GT(expected.size(), 20u);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(r->points[i].v, expected[i].first, 1e-18);
    EXPECT_EQ(r->points[i].u, expected[i].second);
  }
}

TEST(ExtractProfileTest, DownwardDirectionReversesV) {
  ProfileExtractionOptions o;
  o.line_direction = Eigen::Vector2d(0, -1);
  const Result<Profile> r = ExtractProfile(Grid(), o);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->size(), 21u);
  EXPECT_EQ(r->points.front().v, -80 * kUm);
  EXPECT_EQ(r->points.front().u, Height(0, 80 * kUm));
  EXPECT_EQ(r->points.back().v, 0.0);
}

TEST(ExtractProfileTest, BinsAverageAlongTheLine) {
  ProfileExtractionOptions o;
  o.half_width = kSpacing;
  // Two rows per bin. Bins are anchored at the line point; putting it 2 µm
  // below row 0 keeps every row 2 µm away from a bin edge.
  o.line_point = Eigen::Vector2d(0, -2 * kUm);
  o.bin_length = 8 * kUm;
  ProfileExtractionStats stats;
  const Result<Profile> r = ExtractProfile(Grid(), o, &stats);
  ASSERT_TRUE(r.ok());
  // Rows 0..20 at v = 2, 6, 10, ... 82 µm: bins [0,8), [8,16), ...
  // [80, 88): 11 bins, the last one holds row 20 only.
  ASSERT_EQ(r->size(), 11u);
  EXPECT_EQ(stats.num_in_band, 63u);
  EXPECT_EQ(stats.num_samples, 11u);
  for (std::size_t b = 0; b < 11; ++b) {
    double su = 0, sv = 0;
    int count = 0;
    for (std::size_t row = 2 * b; row <= std::min<std::size_t>(2 * b + 1, 20); ++row) {
      for (double x : {-kSpacing, 0.0, kSpacing}) {
        const double y = static_cast<double>(row) * kSpacing;
        su += Height(x, y);
        sv += y + 2 * kUm;
        ++count;
      }
    }
    EXPECT_NEAR(r->points[b].u, su / count, 1e-18) << b;
    EXPECT_NEAR(r->points[b].v, sv / count, 1e-18) << b;
  }
}

TEST(ExtractProfileTest, SkipsNonFinitePoints) {
  PointPatch patch = Grid();
  patch.points[5].z() = std::nan("");   // row 0, col 5 (x = 0)
  patch.points[11 + 5].y() = INFINITY;  // row 1, col 5
  ProfileExtractionStats stats;
  const Result<Profile> r = ExtractProfile(patch, {}, &stats);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->size(), 19u);
  EXPECT_EQ(stats.num_nonfinite_skipped, 2u);
  EXPECT_EQ(r->points.front().v, 2 * kSpacing);
}

TEST(ExtractProfileTest, ResultIsAcceptedByTheDiscriminator) {
  ProfileExtractionOptions o;
  o.half_width = 2 * kUm;
  const Result<Profile> r = ExtractProfile(Grid(), o);
  ASSERT_TRUE(r.ok());
  Discriminator2DOptions d;
  d.datum_length = 1 * kUm;
  const Result<Discriminator2DResult> res = Discriminate2D(*r, d);
  ASSERT_TRUE(res.ok()) << res.status().ToString();
  EXPECT_EQ(res->summary.num_input_points, 21u);
  EXPECT_FALSE(res->reversed);
}

TEST(ExtractProfileTest, EmptyOrTinyBandIsInvalidArgument) {
  ProfileExtractionOptions o;
  o.line_point = Eigen::Vector2d(1.0, 0);  // a metre away
  ProfileExtractionStats stats;
  Result<Profile> r = ExtractProfile(Grid(), o, &stats);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(r.status().message(), HasSubstr("holds 0 points"));
  EXPECT_EQ(stats.num_in_band, 0u);

  // A line through grid point (0, 0), band 0, that misses every other
  // grid point: a band of 1 point.
  o = {};
  o.line_point = Eigen::Vector2d(0, 0);
  o.line_direction = Eigen::Vector2d(1, 1e-3);
  r = ExtractProfile(Grid(), o);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.status().message(), HasSubstr("holds 1 points"));

  // Binning that leaves a single sample.
  o = {};
  o.half_width = kSpacing;
  o.bin_length = 1.0;
  r = ExtractProfile(Grid(), o);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.status().message(), HasSubstr("gives 1 samples"));

  r = ExtractProfile(PointPatch(), {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
}

TEST(ExtractProfileTest, RejectsInvalidOptions) {
  const double nan = std::nan("");
  struct Bad {
    ProfileExtractionOptions o;
    std::string field;
  };
  std::vector<Bad> bad;
  bad.push_back({{}, "line_point"});
  bad.back().o.line_point.x() = nan;
  bad.push_back({{}, "line_direction"});
  bad.back().o.line_direction = Eigen::Vector2d::Zero();
  bad.push_back({{}, "line_direction"});
  bad.back().o.line_direction = Eigen::Vector2d(INFINITY, 0);
  bad.push_back({{}, "half_width"});
  bad.back().o.half_width = -1e-6;
  bad.push_back({{}, "half_width"});
  bad.back().o.half_width = nan;
  bad.push_back({{}, "bin_length"});
  bad.back().o.bin_length = -1;
  bad.push_back({{}, "bin_length"});
  bad.back().o.bin_length = INFINITY;
  bad.push_back({{}, "tau"});
  bad.back().o.tau = 2;
  for (const Bad& b : bad) {
    const Result<Profile> r = ExtractProfile(Grid(), b.o);
    ASSERT_FALSE(r.ok()) << b.field;
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_THAT(r.status().message(), HasSubstr(b.field));
  }
  ProfileExtractionOptions tiny;
  tiny.line_point = Eigen::Vector2d(0, 0);
  tiny.bin_length = 1e-300;
  const Result<Profile> r = ExtractProfile(Grid(), tiny);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.status().message(), HasSubstr("2^52"));
}

}  // namespace
}  // namespace clawplan
