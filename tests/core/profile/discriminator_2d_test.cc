// Tests of Discriminate2D: the fast path against the literal oracle, and
// hand-built profiles whose answers are known.
#include "clawplan/profile/discriminator_2d.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "literal_discriminator_2d.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;

constexpr double kUm = 1e-6;

// ---------------------------------------------------------------------------
// Random profiles.

enum class Kind { kRough, kStaircase, kGroove, kDuplicates, kQuantized };
const char* KindName(Kind k) {
  switch (k) {
    case Kind::kRough:
      return "rough";
    case Kind::kStaircase:
      return "staircase";
    case Kind::kGroove:
      return "groove";
    case Kind::kDuplicates:
      return "duplicates";
    case Kind::kQuantized:
      return "quantized";
  }
  return "?";
}

struct Case {
  Profile profile;
  Discriminator2DOptions options;
  Kind kind;
};

double Uniform(std::mt19937_64& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}
int UniformInt(std::mt19937_64& rng, int a, int b) {
  return std::uniform_int_distribution<int>(a, b)(rng);
}

std::vector<ProfilePoint> RoughProfile(std::mt19937_64& rng, int n) {
  std::vector<ProfilePoint> p;
  double u = 0, v = 0;
  for (int i = 0; i < n; ++i) {
    p.push_back({u, v});
    v += Uniform(rng, 0.5, 8) * kUm;
    u += std::normal_distribution<double>(0, 5)(rng) * kUm;
  }
  return p;
}

// Risers (u constant, v rising) and treads (u falling or rising, v
// constant), with optional jitter.
std::vector<ProfilePoint> StaircaseProfile(std::mt19937_64& rng, int steps, bool jitter) {
  std::vector<ProfilePoint> p;
  double u = 0, v = 0;
  p.push_back({u, v});
  for (int s = 0; s < steps; ++s) {
    const int riser_pts = UniformInt(rng, 1, 6);
    const double riser = Uniform(rng, 5, 60) * kUm;
    for (int k = 1; k <= riser_pts; ++k) {
      p.push_back({u, v + riser * k / riser_pts});
    }
    v += riser;
    const int tread_pts = UniformInt(rng, 1, 6);
    const double tread = Uniform(rng, -50, 30) * kUm;
    for (int k = 1; k <= tread_pts; ++k) {
      p.push_back({u + tread * k / tread_pts, v});
    }
    u += tread;
  }
  if (jitter) {
    for (ProfilePoint& q : p) {
      q.u += Uniform(rng, -0.3, 0.3) * kUm;
      q.v += Uniform(rng, -0.3, 0.3) * kUm;
    }
  }
  return p;
}

// A random walk of the heading: the profile turns back in v (B-type
// grooves, overhang loops).
std::vector<ProfilePoint> GrooveProfile(std::mt19937_64& rng, int n) {
  std::vector<ProfilePoint> p;
  double u = 0, v = 0;
  double heading = 0;  // angle from +v towards +u
  for (int i = 0; i < n; ++i) {
    p.push_back({u, v});
    heading += std::normal_distribution<double>(0, 0.7)(rng);
    heading = std::clamp(heading, -2.8, 2.8);
    if (UniformInt(rng, 0, 9) == 0) heading *= 0.3;  // come back up
    const double step = Uniform(rng, 1, 8) * kUm;
    u += step * std::sin(heading);
    v += step * std::cos(heading);
  }
  return p;
}

Case RandomCase(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Case c;
  c.kind = static_cast<Kind>(seed % 5);
  std::vector<ProfilePoint> p;
  switch (c.kind) {
    case Kind::kRough:
      p = RoughProfile(rng, UniformInt(rng, 2, 120));
      break;
    case Kind::kStaircase:
      p = StaircaseProfile(rng, UniformInt(rng, 1, 8), UniformInt(rng, 0, 1));
      break;
    case Kind::kGroove:
      p = GrooveProfile(rng, UniformInt(rng, 2, 120));
      break;
    case Kind::kDuplicates: {
      std::vector<ProfilePoint> base =
          UniformInt(rng, 0, 1) ? RoughProfile(rng, 60) : GrooveProfile(rng, 60);
      for (std::size_t i = 0; i < base.size(); ++i) {
        p.push_back(base[i]);
        const int r = UniformInt(rng, 0, 5);
        if (r == 0) p.push_back(base[i]);               // consecutive duplicate
        if (r == 1 && i > 3) p.push_back(base[i - 3]);  // revisit
      }
      break;
    }
    case Kind::kQuantized: {
      // Multiples of 2 µm: many points exactly at distance r of a centre.
      p = UniformInt(rng, 0, 1) ? RoughProfile(rng, 80) : StaircaseProfile(rng, 5, false);
      for (ProfilePoint& q : p) {
        q.u = std::round(q.u / (2 * kUm)) * 2 * kUm;
        q.v = std::round(q.v / (2 * kUm)) * 2 * kUm;
      }
      break;
    }
  }
  if (UniformInt(rng, 0, 1)) std::reverse(p.begin(), p.end());
  if (UniformInt(rng, 0, 3) == 0) {  // far from the origin
    const double du = Uniform(rng, -0.2, 0.2), dv = Uniform(rng, -0.2, 0.2);
    for (ProfilePoint& q : p) {
      q.u += du;
      q.v += dv;
    }
  }
  c.profile.points = p;
  Discriminator2DOptions& o = c.options;
  const int rk = UniformInt(rng, 0, 2);
  o.hook_radius = rk == 0 ? 10 * kUm : rk == 1 ? 20 * kUm : Uniform(rng, 3, 25) * kUm;
  o.theta_min = Uniform(rng, 0, 1.5);
  if (UniformInt(rng, 0, 2) == 0) {
    const double a = Uniform(rng, -kPi, kPi);
    o.drag_direction = Uniform(rng, 0.1, 5) * Eigen::Vector2d(std::sin(a), std::cos(a));
  }
  o.datum_length = UniformInt(rng, 0, 1) ? 0 : Uniform(rng, 1.5, 6) * kUm;
  o.include_boundary = UniformInt(rng, 0, 3) == 0;
  return c;
}

test_support::LiteralOptions2D LiteralFrom(const Discriminator2DOptions& o) {
  test_support::LiteralOptions2D l;
  l.r = o.hook_radius;
  l.theta_min = o.theta_min;
  l.d = o.drag_direction;
  l.l = o.datum_length;
  l.tau = o.tau;
  l.include_boundary = o.include_boundary;
  return l;
}

std::vector<std::size_t> GraspableSegments(const Discriminator2DResult& r) {
  std::vector<std::size_t> out;
  for (const Segment2D& s : r.segments) {
    if (s.graspable) out.push_back(s.index);
  }
  return out;
}

// ---------------------------------------------------------------------------
// Fast == literal.

TEST(Discriminate2DTest, MatchesLiteralOracleOnRandomProfiles) {
  constexpr int kCases = 400;
  std::size_t total_graspable = 0, total_contactable = 0, total_boundary = 0, total_nonempty = 0,
              total_zero = 0;
  int reversed_cases = 0;
  for (int seed = 1; seed <= kCases; ++seed) {
    const Case c = RandomCase(seed);
    SCOPED_TRACE("seed " + std::to_string(seed) + " (" + KindName(c.kind) + ", " +
                 std::to_string(c.profile.size()) + " points)");
    if (c.profile.size() < 2) continue;
    const Result<Discriminator2DResult> fast = Discriminate2D(c.profile, c.options);
    ASSERT_TRUE(fast.ok()) << fast.status().ToString();
    const test_support::LiteralResult2D lit =
        test_support::LiteralDiscriminate2D(c.profile.points, LiteralFrom(c.options));

    ASSERT_EQ(fast->profile.points, lit.points);
    EXPECT_EQ(fast->reversed, lit.reversed);
    ASSERT_EQ(fast->segments.size(), lit.segments.size());
    for (std::size_t i = 0; i < lit.segments.size(); ++i) {
      const Segment2D& f = fast->segments[i];
      const test_support::LiteralSegment2D& l = lit.segments[i];
      SCOPED_TRACE("segment " + std::to_string(i));
      EXPECT_EQ(f.index, i);
      EXPECT_EQ(f.zero_length, l.zero_length);
      EXPECT_EQ(f.empty, l.empty);
      EXPECT_EQ(f.boundary, l.boundary);
      EXPECT_EQ(f.contactable, l.contactable);
      EXPECT_EQ(f.graspable, l.graspable);
      if (l.zero_length) {
        EXPECT_TRUE(std::isnan(f.theta));
      } else {
        EXPECT_NEAR(f.theta, l.theta, 1e-12);
      }
      total_nonempty += !l.zero_length && !l.empty;
      total_boundary += l.boundary && l.empty;
      total_zero += l.zero_length;
    }
    EXPECT_EQ(fast->graspable_points, lit.graspable_points);
    total_graspable += lit.graspable_points.size();
    total_contactable += fast->summary.num_contactable_segments;
    reversed_cases += lit.reversed;

    // Summary consistent with the per-segment flags.
    const Discriminator2DSummary& s = fast->summary;
    EXPECT_EQ(s.num_input_points, c.profile.size());
    EXPECT_EQ(s.num_points, lit.points.size());
    EXPECT_EQ(s.num_segments, lit.segments.size());
    std::size_t zero = 0, boundary = 0, contactable = 0, graspable = 0;
    for (const auto& l : lit.segments) {
      zero += l.zero_length;
      boundary += l.empty && l.boundary;
      contactable += l.contactable;
      graspable += l.graspable;
    }
    EXPECT_EQ(s.num_zero_length_segments, zero);
    EXPECT_EQ(s.num_boundary_contacts, boundary);
    EXPECT_EQ(s.num_contactable_segments, contactable);
    EXPECT_EQ(s.num_graspable_segments, graspable);
    EXPECT_EQ(s.num_graspable_points, lit.graspable_points.size());
    // input_to_profile maps every input sample onto itself.
    ASSERT_EQ(fast->input_to_profile.size(), c.profile.size());
    for (std::size_t i = 0; i < c.profile.size(); ++i) {
      EXPECT_EQ(fast->profile.points[fast->input_to_profile[i]], c.profile.points[i]);
    }
  }
  // The generator must exercise every branch, or the comparison is empty.
  EXPECT_GT(total_graspable, 500u);
  EXPECT_GT(total_contactable, 1000u);
  EXPECT_GT(total_nonempty, 1000u);
  EXPECT_GT(total_boundary, 50u);
  EXPECT_GT(total_zero, 20u);
  EXPECT_GT(reversed_cases, 50);
}

// ---------------------------------------------------------------------------
// Staircase.
//
// A ziggurat seen in profile: walking up the wall, a riser (u constant, v
// rising 40 µm) then a tread at constant v where the surface steps back
// into the wall (u falls by 40 µm). Walking up, the tread's tangent is
// (-1, 0), so its outer normal m = (t_v, -t_u) = (0, 1): the tread is the
// upward-facing top of a ledge (a ledge's upper face: seen from top to
// bottom the profile runs outward there), theta = 0 for d = (0, -1). A
// riser has m = (1, 0), theta = pi/2, graspable only when theta_min == 0.

constexpr int kSteps = 4;
constexpr double kStep = 40 * kUm;

Profile Ziggurat() {
  Profile p;
  double u = kSteps * kStep;
  double v = 0;
  p.points.push_back({u, v});
  for (int s = 0; s < kSteps; ++s) {
    v += kStep;
    p.points.push_back({u, v});  // riser
    u -= kStep;
    p.points.push_back({u, v});  // tread
  }
  v += kStep;
  p.points.push_back({u, v});  // top riser
  return p;
}

bool IsTread(const Profile& p, std::size_t i) {
  return p.points[i].v == p.points[i + 1].v && p.points[i + 1].u < p.points[i].u;
}

TEST(Discriminate2DTest, StaircaseTreadsAreExactlyTheGraspableSegments) {
  const Profile p = Ziggurat();
  Discriminator2DOptions o;  // r = 10 µm, theta_min = 40°, d = (0, -1)
  const Result<Discriminator2DResult> r = Discriminate2D(p, o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_FALSE(r->reversed);
  std::vector<std::size_t> treads;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    if (IsTread(p, i)) treads.push_back(i);
  }
  ASSERT_EQ(treads.size(), static_cast<std::size_t>(kSteps));
  EXPECT_EQ(GraspableSegments(*r), treads);
  for (std::size_t i : treads) {
    EXPECT_DOUBLE_EQ(r->segments[i].theta, 0.0);
    EXPECT_FALSE(r->segments[i].boundary);
  }
  EXPECT_EQ(r->summary.num_graspable_segments, treads.size());
  EXPECT_EQ(r->graspable_points.size(), 2 * treads.size());
  // The bottom and top risers touch the footprint.
  EXPECT_TRUE(r->segments.front().boundary);
  EXPECT_TRUE(r->segments.back().boundary);
}

TEST(Discriminate2DTest, StaircaseGivenTopDownIsTheSame) {
  Profile p = Ziggurat();
  std::reverse(p.points.begin(), p.points.end());
  const Result<Discriminator2DResult> r = Discriminate2D(p, {});
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->reversed);
  EXPECT_EQ(r->profile.points, Ziggurat().points);
  EXPECT_EQ(GraspableSegments(*r), (std::vector<std::size_t>{1, 3, 5, 7}));
}

TEST(Discriminate2DTest, StaircaseRisersJoinAtThetaMinZero) {
  Discriminator2DOptions o;
  o.theta_min = 0;
  const Result<Discriminator2DResult> r = Discriminate2D(Ziggurat(), o);
  ASSERT_TRUE(r.ok());
  // Every segment but the bottom and top risers (boundary).
  std::vector<std::size_t> expected;
  for (std::size_t i = 1; i + 1 < r->segments.size(); ++i) {
    expected.push_back(i);
  }
  EXPECT_EQ(GraspableSegments(*r), expected);
  o.include_boundary = true;
  const Result<Discriminator2DResult> all = Discriminate2D(Ziggurat(), o);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->summary.num_graspable_segments, all->segments.size());
  EXPECT_EQ(all->summary.num_boundary_contacts, 2u);
}

// With a datum length of r/4 every riser and tread becomes 16 pieces of
// 2.5 µm. The circle above a tread point at distance j*2.5 µm from the
// inner (concave) corner contains the riser point r above the corner iff
// j*2.5 µm < r, so of the 16 tread pieces exactly the 12 whose ends are
// both at least r from the inner corner stay graspable.
TEST(Discriminate2DTest, InterpolatedStaircaseLosesTheConcaveCorner) {
  Discriminator2DOptions o;
  o.datum_length = 2.5 * kUm;
  const Result<Discriminator2DResult> r = Discriminate2D(Ziggurat(), o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  const Profile& p = r->profile;
  ASSERT_EQ(p.size(), (2 * kSteps + 1) * 16 + 1u);
  std::vector<std::size_t> expected;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    if (!IsTread(p, i)) continue;
    // Distance of the segment's inner end from the tread's inner corner
    // (a multiple of 40 µm; the inner end is never the outer corner).
    const double inner_u = std::floor(p.points[i + 1].u / kStep + 1e-9) * kStep;
    const double gap = p.points[i + 1].u - inner_u;
    if (gap >= 10 * kUm - 1e-12) expected.push_back(i);
  }
  ASSERT_EQ(expected.size(), 12u * kSteps);
  EXPECT_EQ(GraspableSegments(*r), expected);
}

// ---------------------------------------------------------------------------
// Properties.

TEST(Discriminate2DTest, SmallerThetaMinNeverLosesGraspablePoints) {
  const std::vector<double> thetas = {0.0, 0.2, 0.5, DegToRad(40), DegToRad(50), 1.2, 1.5};
  std::size_t strict = 0;
  for (int seed = 1; seed <= 100; ++seed) {
    Case c = RandomCase(1000 + seed);
    if (c.profile.size() < 2) continue;
    std::vector<std::size_t> previous;
    for (std::size_t k = 0; k < thetas.size(); ++k) {
      c.options.theta_min = thetas[k];
      const Result<Discriminator2DResult> r = Discriminate2D(c.profile, c.options);
      ASSERT_TRUE(r.ok());
      const std::vector<std::size_t>& now = r->graspable_points;
      if (k > 0) {
        EXPECT_TRUE(std::includes(previous.begin(), previous.end(), now.begin(), now.end()))
            << "seed " << seed << " theta_min " << thetas[k];
        strict += now.size() < previous.size();
      }
      previous = now;
    }
  }
  EXPECT_GT(strict, 50u);  // the property is not vacuous
}

TEST(Discriminate2DTest, ReversedInputGivesTheSameGraspableSet) {
  int compared = 0;
  for (int seed = 1; seed <= 150; ++seed) {
    const Case c = RandomCase(2000 + seed);
    const std::vector<ProfilePoint>& p = c.profile.points;
    if (p.size() < 2 || p.front().v == p.back().v) continue;
    Profile rev = c.profile;
    std::reverse(rev.points.begin(), rev.points.end());
    const Result<Discriminator2DResult> a = Discriminate2D(c.profile, c.options);
    const Result<Discriminator2DResult> b = Discriminate2D(rev, c.options);
    ASSERT_TRUE(a.ok());
    ASSERT_TRUE(b.ok());
    EXPECT_NE(a->reversed, b->reversed);
    EXPECT_EQ(a->profile.points, b->profile.points);
    EXPECT_EQ(a->graspable_points, b->graspable_points);
    EXPECT_EQ(GraspableSegments(*a), GraspableSegments(*b));
    // Mapped through the input indices: sample i of one is sample N-1-i of
    // the other.
    const std::size_t n = p.size();
    std::set<std::size_t> ga(a->graspable_points.begin(), a->graspable_points.end());
    std::set<std::size_t> gb(b->graspable_points.begin(), b->graspable_points.end());
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(a->input_to_profile[i], b->input_to_profile[n - 1 - i]);
      EXPECT_EQ(ga.count(a->input_to_profile[i]), gb.count(b->input_to_profile[n - 1 - i]));
    }
    ++compared;
  }
  EXPECT_GT(compared, 100);
}

// Ends at the same height: never reversed, so walking the other way flips
// which side is outside (documented; the spec does not cover the case).
TEST(Discriminate2DTest, EqualEndsKeepTheCallersOrder) {
  Profile p;
  p.points = {{0, 0}, {-50 * kUm, 0}};  // one tread, ends at equal v
  Discriminator2DOptions o;
  o.include_boundary = true;
  const Result<Discriminator2DResult> a = Discriminate2D(p, o);
  ASSERT_TRUE(a.ok());
  EXPECT_FALSE(a->reversed);
  EXPECT_EQ(a->segments[0].normal, Eigen::Vector2d(0, 1));
  EXPECT_TRUE(a->segments[0].graspable);
  std::reverse(p.points.begin(), p.points.end());
  const Result<Discriminator2DResult> b = Discriminate2D(p, o);
  ASSERT_TRUE(b.ok());
  EXPECT_FALSE(b->reversed);
  EXPECT_EQ(b->segments[0].normal, Eigen::Vector2d(0, -1));
  EXPECT_FALSE(b->segments[0].graspable);
}

TEST(Discriminate2DTest, DragUpwardCatchesDownwardFacets) {
  // A saw-tooth: gentle receding ramps and steep outward facets.
  Profile p;
  double v = 0;
  p.points.push_back({0, v});
  for (int k = 0; k < 5; ++k) {
    v += 100 * kUm;
    p.points.push_back({-10 * kUm, v});  // ramp
    v += 2 * kUm;
    p.points.push_back({0, v});  // facet facing down
  }
  v += 100 * kUm;
  p.points.push_back({-10 * kUm, v});
  Discriminator2DOptions down;
  const Result<Discriminator2DResult> rd = Discriminate2D(p, down);
  ASSERT_TRUE(rd.ok());
  EXPECT_TRUE(GraspableSegments(*rd).empty());
  Discriminator2DOptions up;
  up.drag_direction = Eigen::Vector2d(0, 3);  // not unit: normalised
  const Result<Discriminator2DResult> ru = Discriminate2D(p, up);
  ASSERT_TRUE(ru.ok());
  EXPECT_EQ(GraspableSegments(*ru), (std::vector<std::size_t>{1, 3, 5, 7, 9}));
  const double expected_theta = std::acos(5 / std::sqrt(26.0));
  EXPECT_NEAR(ru->segments[1].theta, expected_theta, 1e-12);
}

// Two circles side by side: a point r*(1 - tau/2) from a centre is not
// inside (tolerance keeps the boundary case), r*(1 - 2 tau) is.
TEST(Discriminate2DTest, InsideOnlyBelowROneMinusTau) {
  const double r = 10 * kUm;
  for (const auto& [factor, empty] :
       std::vector<std::pair<double, bool>>{{1 - 0.5e-9, true}, {1 - 2e-9, false}, {1.0, true}}) {
    Profile p;
    // Vertical segment from (0, 0) to (0, 100 µm): m = (1, 0); the centre of
    // the lower end is (r, 0)... put the probe r*factor above the upper
    // centre (r, 100 µm), and extend the profile so nothing is boundary.
    p.points = {
        {0, -50 * kUm}, {0, 0}, {0, 100 * kUm}, {r, 100 * kUm + r * factor}, {0, 300 * kUm}};
    Discriminator2DOptions o;
    o.theta_min = 0;
    const Result<Discriminator2DResult> res = Discriminate2D(p, o);
    ASSERT_TRUE(res.ok());
    EXPECT_EQ(res->segments[1].empty, empty) << factor;
  }
}

TEST(Discriminate2DTest, DuplicatesGiveZeroLengthSegments) {
  Profile p;
  p.points = {{0, 0}, {0, 50 * kUm}, {0, 50 * kUm}, {-30 * kUm, 50 * kUm}, {-30 * kUm, 120 * kUm}};
  const Result<Discriminator2DResult> r = Discriminate2D(p, {});
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->segments[1].zero_length);
  EXPECT_FALSE(r->segments[1].contactable);
  EXPECT_TRUE(std::isnan(r->segments[1].theta));
  EXPECT_EQ(r->segments[1].normal, Eigen::Vector2d::Zero());
  EXPECT_EQ(r->summary.num_zero_length_segments, 1u);
  // The duplicate of the tread's first end point sits at distance exactly r
  // from that end's centre: not inside, the tread stays graspable.
  EXPECT_TRUE(r->segments[2].graspable);
  EXPECT_EQ(r->graspable_points, (std::vector<std::size_t>{2, 3}));
}

// ---------------------------------------------------------------------------
// Validation.

Profile TwoPoints() {
  Profile p;
  p.points = {{0, 0}, {0, 1e-4}};
  return p;
}

void ExpectInvalid(const Discriminator2DOptions& o, const Profile& p, const std::string& field) {
  const Result<Discriminator2DResult> r = Discriminate2D(p, o);
  ASSERT_FALSE(r.ok()) << field;
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument) << field;
  EXPECT_THAT(r.status().message(), HasSubstr(field));
}

TEST(Discriminate2DTest, RejectsInvalidOptions) {
  const double nan = std::nan("");
  const double inf = INFINITY;
  for (double bad : {0.0, -1e-5, nan, inf}) {
    Discriminator2DOptions o;
    o.hook_radius = bad;
    ExpectInvalid(o, TwoPoints(), "hook_radius");
  }
  for (double bad : {-1e-3, kPi / 2, 2.0, nan, inf}) {
    Discriminator2DOptions o;
    o.theta_min = bad;
    ExpectInvalid(o, TwoPoints(), "theta_min");
  }
  for (const Eigen::Vector2d& bad : {Eigen::Vector2d(0, 0), Eigen::Vector2d(nan, -1),
                                     Eigen::Vector2d(0, -inf), Eigen::Vector2d(inf, 0)}) {
    Discriminator2DOptions o;
    o.drag_direction = bad;
    ExpectInvalid(o, TwoPoints(), "drag_direction");
  }
  for (double bad : {-1e-6, nan, inf}) {
    Discriminator2DOptions o;
    o.datum_length = bad;
    ExpectInvalid(o, TwoPoints(), "datum_length");
  }
  for (double bad : {-1e-9, 1.0, nan}) {
    Discriminator2DOptions o;
    o.tau = bad;
    ExpectInvalid(o, TwoPoints(), "tau");
  }
  Discriminator2DOptions o;
  o.max_points = 1;
  ExpectInvalid(o, TwoPoints(), "max_points");
  // The boundary values themselves are valid.
  Discriminator2DOptions ok;
  ok.theta_min = 0;
  ok.tau = 0;
  ok.datum_length = 0;
  EXPECT_TRUE(Discriminate2D(TwoPoints(), ok).ok());
}

TEST(Discriminate2DTest, RejectsInvalidProfiles) {
  Profile empty;
  ExpectInvalid({}, empty, "at least 2 samples");
  Profile one;
  one.points = {{0, 0}};
  ExpectInvalid({}, one, "at least 2 samples");
  Profile nan_u = TwoPoints();
  nan_u.points[1].u = std::nan("");
  ExpectInvalid({}, nan_u, "sample 1 has a non-finite u");
  Profile inf_v = TwoPoints();
  inf_v.points[0].v = -INFINITY;
  ExpectInvalid({}, inf_v, "sample 0 has a non-finite v");
}

TEST(Discriminate2DTest, InterpolationBeyondMaxPointsIsResourceExhausted) {
  Discriminator2DOptions o;
  o.datum_length = 1e-9;  // 1e-4 m gap -> 2^17 pieces
  o.hook_radius = 1e-8;   // keeps the sliding window short
  o.max_points = 1000;
  const Result<Discriminator2DResult> r = Discriminate2D(TwoPoints(), o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kResourceExhausted);
  o.max_points = (1u << 17) + 1;
  const Result<Discriminator2DResult> fits = Discriminate2D(TwoPoints(), o);
  ASSERT_TRUE(fits.ok()) << fits.status().ToString();
  EXPECT_EQ(fits->profile.size(), (1u << 17) + 1);
}

}  // namespace
}  // namespace clawplan
