#include "clawplan/profile/datum_interpolation.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace clawplan {
namespace {

using ::testing::HasSubstr;

constexpr double kUm = 1e-6;

Profile Gap(double du, double dv) {
  Profile p;
  p.points = {{1 * kUm, 2 * kUm}, {1 * kUm + du, 2 * kUm + dv}};
  return p;
}

TEST(HalvingsForGapTest, SmallestK) {
  const double l = 4 * kUm;
  const double tau = 1e-9;
  EXPECT_EQ(HalvingsForGap(0, l, tau), 0);
  EXPECT_EQ(HalvingsForGap(3 * kUm, l, tau), 0);
  EXPECT_EQ(HalvingsForGap(4 * kUm, l, tau), 0);
  EXPECT_EQ(HalvingsForGap(4 * kUm * (1 + 0.5e-9), l, tau), 0);  // in band
  EXPECT_EQ(HalvingsForGap(4 * kUm * (1 + 2e-9), l, tau), 1);
  EXPECT_EQ(HalvingsForGap(8 * kUm, l, tau), 1);
  EXPECT_EQ(HalvingsForGap(8.01 * kUm, l, tau), 2);
  EXPECT_EQ(HalvingsForGap(16 * kUm, l, tau), 2);
  EXPECT_EQ(HalvingsForGap(100 * kUm, l, tau), 5);  // 100/32 <= 4 < 100/16
  EXPECT_EQ(HalvingsForGap(100 * kUm, 0, tau), 0);  // no interpolation
}

// Every gap becomes exactly 2^k pieces, k minimal, of equal length.
TEST(InterpolateToDatumLengthTest, PieceCountIsExactlyTwoToTheK) {
  const double l = 2.5 * kUm;
  const double thr = l * (1 + 1e-9);
  for (double g : {0.3, 2.5, 2.6, 5.0, 7.3, 10.0, 10.1, 39.9, 40.0, 41.0, 123.4, 1000.0}) {
    for (double angle : {0.0, 0.7, 2.0, -1.3}) {
      const double du = g * kUm * std::sin(angle);
      const double dv = g * kUm * std::cos(angle);
      DatumInterpolationOptions o;
      o.datum_length = l;
      std::vector<std::size_t> original;
      const Result<Profile> r = InterpolateToDatumLength(Gap(du, dv), o, &original);
      ASSERT_TRUE(r.ok()) << r.status().ToString();
      const std::size_t pieces = r->size() - 1;
      const double gap = std::hypot(du, dv);
      int k = 0;
      while ((std::size_t{1} << k) < pieces) ++k;
      SCOPED_TRACE("g = " + std::to_string(g) + " um, pieces " + std::to_string(pieces));
      EXPECT_EQ(pieces, std::size_t{1} << k);    // a power of two
      EXPECT_LE(gap / std::ldexp(1.0, k), thr);  // short enough
      if (k > 0) {
        EXPECT_GT(gap / std::ldexp(1.0, k - 1), thr);  // minimal
      }
      for (std::size_t i = 0; i < pieces; ++i) {
        const double len =
            std::hypot(r->points[i + 1].u - r->points[i].u, r->points[i + 1].v - r->points[i].v);
        EXPECT_NEAR(len, gap / pieces, 1e-15);
      }
      EXPECT_EQ(original, (std::vector<std::size_t>{0, pieces}));
      EXPECT_EQ(r->points.front(), Gap(du, dv).points.front());
      EXPECT_EQ(r->points.back(), Gap(du, dv).points.back());
    }
  }
}

TEST(InterpolateToDatumLengthTest, MixedGapsAndDuplicates) {
  Profile p;
  p.points = {{0, 0}, {0, 10 * kUm}, {0, 10 * kUm}, {0, 11 * kUm}, {-30 * kUm, 11 * kUm}};
  DatumInterpolationOptions o;
  o.datum_length = 4 * kUm;
  std::vector<std::size_t> original;
  const Result<Profile> r = InterpolateToDatumLength(p, o, &original);
  ASSERT_TRUE(r.ok());
  // 10 -> 4 pieces, 0 -> kept, 1 -> 1, 30 -> 8 pieces.
  EXPECT_EQ(original, (std::vector<std::size_t>{0, 4, 5, 6, 14}));
  EXPECT_EQ(r->size(), 15u);
  EXPECT_EQ(r->points[2], (ProfilePoint{0, 5 * kUm}));
  EXPECT_EQ(r->points[4], r->points[5]);
}

TEST(InterpolateToDatumLengthTest, ZeroDatumLengthIsIdentity) {
  Profile p;
  p.points = {{0, 0}, {0, 1e-3}, {5e-4, 2e-3}};
  const Result<Profile> r = InterpolateToDatumLength(p, {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->points, p.points);
}

// The midpoint tree is symmetric: interpolating the reversed profile gives
// the reversed interpolation bit for bit.
TEST(InterpolateToDatumLengthTest, ReversalCommutesExactly) {
  Profile p;
  p.points = {{0.1234567, 0.0456789},
              {0.1234567 + 37.3 * kUm, 0.0456789 + 91.1 * kUm},
              {0.1234567 - 3.3 * kUm, 0.0456789 + 99.9 * kUm}};
  Profile q = p;
  std::reverse(q.points.begin(), q.points.end());
  DatumInterpolationOptions o;
  o.datum_length = 3 * kUm;
  Result<Profile> a = InterpolateToDatumLength(p, o);
  Result<Profile> b = InterpolateToDatumLength(q, o);
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok());
  std::vector<ProfilePoint> bp = b->points;
  std::reverse(bp.begin(), bp.end());
  EXPECT_EQ(a->points, bp);
  EXPECT_GT(a->size(), 40u);
}

TEST(InterpolateToDatumLengthTest, Errors) {
  DatumInterpolationOptions o;
  o.datum_length = -1;
  Result<Profile> r = InterpolateToDatumLength(Gap(0, 1e-5), o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(r.status().message(), HasSubstr("datum_length"));

  o = {};
  o.tau = -0.5;
  r = InterpolateToDatumLength(Gap(0, 1e-5), o);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.status().message(), HasSubstr("tau"));

  Profile one;
  one.points = {{0, 0}};
  r = InterpolateToDatumLength(one, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);

  // A finite profile whose gap overflows.
  Profile huge;
  huge.points = {{-1e308, 0}, {1e308, 0}};
  r = InterpolateToDatumLength(huge, {});
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.status().message(), HasSubstr("gap 0"));

  o = {};
  o.datum_length = 1e-12;
  r = InterpolateToDatumLength(Gap(0, 1.0), o);  // 2^40 pieces
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kResourceExhausted);
  EXPECT_THAT(r.status().message(), HasSubstr("gap 0"));
}

}  // namespace
}  // namespace clawplan
