#include "clawplan/profile/curve_typing.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/profile/datum_interpolation.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;

constexpr double kUm = 1e-6;

// The stretches tile the profile.
void ExpectCovers(const CurveTyping& t, std::size_t n) {
  ASSERT_FALSE(t.stretches.empty());
  EXPECT_EQ(t.stretches.front().first_index, 0u);
  EXPECT_EQ(t.stretches.back().last_index, n - 1);
  for (std::size_t i = 0; i < t.stretches.size(); ++i) {
    EXPECT_LT(t.stretches[i].first_index, t.stretches[i].last_index);
    if (i > 0) {
      EXPECT_EQ(t.stretches[i].first_index, t.stretches[i - 1].last_index);
    }
  }
}

std::string Types(const CurveTyping& t) {
  std::string s;
  for (const CurveStretch& c : t.stretches) s += CurveTypeName(c.type);
  return s;
}

std::vector<std::size_t> Cuts(const CurveTyping& t) {
  std::vector<std::size_t> out;
  for (const CurveStretch& c : t.stretches) out.push_back(c.first_index);
  return out;
}

// u = amplitude * sin(2 pi v / wavelength), v = 0, 1, ... 300 steps.
Profile Sine(double amplitude, double wavelength, double step, int n) {
  Profile p;
  for (int i = 0; i <= n; ++i) {
    const double v = i * step;
    p.points.push_back({amplitude * std::sin(2 * kPi * v / wavelength), v});
  }
  return p;
}

TEST(TypeCurvesTest, GentleSineIsAllA) {
  // 10 µm amplitude, 200 µm wavelength, 2 µm steps over 600 µm: u extrema
  // at v = 50, 150, ... 550 µm (indices 25, 75, ... 275).
  const Profile p = Sine(10 * kUm, 200 * kUm, 2 * kUm, 300);
  const Result<CurveTyping> t = TypeCurves(p, {});
  ASSERT_TRUE(t.ok()) << t.status().ToString();
  ExpectCovers(*t, p.size());
  EXPECT_FALSE(t->reversed);
  EXPECT_EQ(Types(*t), "AAAAAAA");
  EXPECT_EQ(Cuts(*t), (std::vector<std::size_t>{0, 25, 75, 125, 175, 225, 275}));
  EXPECT_DOUBLE_EQ(t->stretches[1].v_min, 50 * kUm);
  EXPECT_DOUBLE_EQ(t->stretches[1].v_max, 150 * kUm);
  for (const CurveStretch& c : t->stretches) {
    EXPECT_FALSE(c.graspable_from_above);
    EXPECT_FALSE(c.graspable_from_below);
  }
}

TEST(TypeCurvesTest, SteepSineAlternatesCAndA) {
  // Chord of each half wave: 100 µm of u over 50 µm of v, 63° from the
  // wall: rising halves face down (C), falling halves face up (A, graspable
  // from above).
  const Profile p = Sine(50 * kUm, 100 * kUm, 1 * kUm, 300);
  const Result<CurveTyping> t = TypeCurves(p, {});
  ASSERT_TRUE(t.ok());
  ExpectCovers(*t, p.size());
  EXPECT_EQ(Types(*t), "CACACAC");
  for (const CurveStretch& c : t->stretches) {
    EXPECT_EQ(c.graspable_from_above, c.type == CurveType::kA);
    EXPECT_EQ(c.graspable_from_below, c.type == CurveType::kC);
  }
  // At theta_min = 70° neither half is steep enough.
  CurveTypingOptions strict;
  strict.theta_min = DegToRad(70);
  const Result<CurveTyping> s = TypeCurves(p, strict);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(Types(*s), "AAAAAAA");
}

// A mushroom cap whose lip hangs down: up the wall at u = 0, out along
// v = 100 µm, down the lip's inner face to v = 80 µm, out, up the lip's
// outer face, back to the wall at v = 140 µm, up. Between the wall and the
// lip the profile holds three heights for each v in (80, 100) µm.
Profile Mushroom() {
  Profile p;
  for (int k = 0; k <= 10; ++k) p.points.push_back({0, k * 10 * kUm});  // 0-10
  p.points.push_back({15 * kUm, 100 * kUm});                            // 11
  p.points.push_back({30 * kUm, 100 * kUm});                            // 12
  p.points.push_back({30 * kUm, 90 * kUm});                             // 13
  p.points.push_back({30 * kUm, 80 * kUm});                             // 14
  p.points.push_back({40 * kUm, 80 * kUm});                             // 15
  p.points.push_back({40 * kUm, 100 * kUm});                            // 16
  p.points.push_back({40 * kUm, 120 * kUm});                            // 17
  p.points.push_back({40 * kUm, 140 * kUm});                            // 18
  p.points.push_back({20 * kUm, 140 * kUm});                            // 19
  for (int k = 0; k <= 6; ++k) {
    p.points.push_back({0, (140 + 10 * k) * kUm});  // 20-26
  }
  return p;
}

TEST(TypeCurvesTest, OverhangLoopIsB) {
  const Profile p = Mushroom();
  const Result<CurveTyping> t = TypeCurves(p, {});
  ASSERT_TRUE(t.ok());
  ExpectCovers(*t, p.size());
  EXPECT_EQ(Types(*t), "ABA");
  ASSERT_EQ(t->stretches.size(), 3u);
  const CurveStretch& b = t->stretches[1];
  // From the last point at or below the lip's bottom (v = 80, index 8) to
  // the first point back at the lip's top (v = 100, index 16).
  EXPECT_EQ(b.first_index, 8u);
  EXPECT_EQ(b.last_index, 16u);
  EXPECT_DOUBLE_EQ(b.v_min, 80 * kUm);
  EXPECT_DOUBLE_EQ(b.v_max, 100 * kUm);
}

TEST(TypeCurvesTest, TwoOverlappingFoldsMerge) {
  // A zig-zag that goes back down twice within the same v range.
  Profile p;
  p.points = {{0, 0},         {0, 50e-6},     {10e-6, 30e-6}, {20e-6, 60e-6},
              {30e-6, 40e-6}, {40e-6, 90e-6}, {40e-6, 150e-6}};
  const Result<CurveTyping> t = TypeCurves(p, {});
  ASSERT_TRUE(t.ok());
  ExpectCovers(*t, p.size());
  // Fold 1: retreat 1->2 (50 -> 30), s = 0, e = 3. Fold 2: retreat 3->4
  // (60 -> 40), s = 2, e = 5. They share segment 2-3: one B [0, 5].
  EXPECT_EQ(Types(*t), "BA");
  EXPECT_EQ(t->stretches[0].last_index, 5u);
}

// Saw-tooth: gentle ramps back into the wall (10 µm over 100 µm of v) and
// steep outward facets (10 µm over 2 µm of v) that face down.
Profile SawTooth(int teeth) {
  Profile p;
  double v = 0;
  p.points.push_back({0, v});
  for (int k = 0; k < teeth; ++k) {
    v += 100 * kUm;
    p.points.push_back({-10 * kUm, v});
    v += 2 * kUm;
    p.points.push_back({0, v});
  }
  return p;
}

TEST(TypeCurvesTest, SawToothDownwardFacetsAreC) {
  const Profile p = SawTooth(4);
  const Result<CurveTyping> t = TypeCurves(p, {});
  ASSERT_TRUE(t.ok());
  ExpectCovers(*t, p.size());
  EXPECT_EQ(Types(*t), "ACACACAC");
  EXPECT_EQ(Cuts(*t), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7}));
  for (const CurveStretch& c : t->stretches) {
    EXPECT_FALSE(c.graspable_from_above);
    EXPECT_EQ(c.graspable_from_below, c.type == CurveType::kC);
  }
}

TEST(TypeCurvesTest, SampledSawToothKeepsItsPeriods) {
  DatumInterpolationOptions o;
  o.datum_length = 3 * kUm;
  const Result<Profile> p = InterpolateToDatumLength(SawTooth(4), o);
  ASSERT_TRUE(p.ok());
  const Result<CurveTyping> t = TypeCurves(*p, {});
  ASSERT_TRUE(t.ok());
  ExpectCovers(*t, p->size());
  EXPECT_EQ(Types(*t), "ACACACAC");
  // Each C stretch is exactly one facet: from a ramp's bottom (u = -10 µm)
  // to the next tooth tip (u = 0).
  for (const CurveStretch& c : t->stretches) {
    if (c.type != CurveType::kC) continue;
    EXPECT_EQ(p->points[c.first_index].u, -10 * kUm);
    EXPECT_EQ(p->points[c.last_index].u, 0.0);
    EXPECT_NEAR(c.v_max - c.v_min, 2 * kUm, 1e-15);
  }
}

TEST(TypeCurvesTest, ReversedInputGivesTheSameTyping) {
  for (const Profile& p : {Mushroom(), SawTooth(3), Sine(50 * kUm, 100 * kUm, 1 * kUm, 300)}) {
    Profile q = p;
    std::reverse(q.points.begin(), q.points.end());
    const Result<CurveTyping> a = TypeCurves(p, {});
    const Result<CurveTyping> b = TypeCurves(q, {});
    ASSERT_TRUE(a.ok());
    ASSERT_TRUE(b.ok());
    EXPECT_FALSE(a->reversed);
    EXPECT_TRUE(b->reversed);
    EXPECT_EQ(Types(*a), Types(*b));
    EXPECT_EQ(Cuts(*a), Cuts(*b));
  }
}

TEST(TypeCurvesTest, DuplicatesAndFlatRunsStayInTheirPeriod) {
  Profile p;
  // Up-and-out, a duplicate, a flat top, then back in.
  p.points = {{0, 0}, {40e-6, 10e-6}, {40e-6, 10e-6}, {40e-6, 30e-6}, {0, 60e-6}, {0, 80e-6}};
  const Result<CurveTyping> t = TypeCurves(p, {});
  ASSERT_TRUE(t.ok());
  ExpectCovers(*t, p.size());
  // The flat segments (du == 0) after the outward one stay in the first
  // period; the cut is at the start of the first inward segment.
  EXPECT_EQ(Cuts(*t), (std::vector<std::size_t>{0, 3}));
  EXPECT_EQ(Types(*t), "CA");
}

TEST(TypeCurvesTest, RejectsInvalidInput) {
  Profile one;
  one.points = {{0, 0}};
  Result<CurveTyping> t = TypeCurves(one, {});
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(t.status().message(), HasSubstr("at least 2 samples"));

  Profile nan = SawTooth(1);
  nan.points[1].v = std::nan("");
  t = TypeCurves(nan, {});
  ASSERT_FALSE(t.ok());
  EXPECT_THAT(t.status().message(), HasSubstr("sample 1"));

  for (double bad : {-0.1, kPi / 2, std::nan("")}) {
    CurveTypingOptions o;
    o.theta_min = bad;
    t = TypeCurves(SawTooth(1), o);
    ASSERT_FALSE(t.ok());
    EXPECT_EQ(t.status().code(), StatusCode::kInvalidArgument);
    EXPECT_THAT(t.status().message(), HasSubstr("theta_min"));
  }
}

}  // namespace
}  // namespace clawplan
