#include "clawplan/roughness/roughness.h"

#include <cmath>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/synth/synthetic_wall.h"
#include "clawplan/units.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

struct Profile {
  std::vector<double> u, z;
};

// `periods` whole periods of A sin(2 pi u / wavelength + phase), sampled at
// the midpoints of `per_period` equal cells per period.
Profile SampledSine(double amplitude, double wavelength, int periods, int per_period,
                    double phase = 0) {
  Profile p;
  const double du = wavelength / per_period;
  for (int i = 0; i < periods * per_period; ++i) {
    const double u = (i + 0.5) * du;
    p.u.push_back(u);
    p.z.push_back(amplitude * std::sin(2 * kPi * u / wavelength + phase));
  }
  return p;
}

RoughnessOptions MeanOnly() {
  RoughnessOptions o;
  o.remove_plane = false;
  return o;
}

TEST(ProfileRoughnessTest, SineGivesAnalyticRaRq) {
  const double a = 50e-6;
  const Profile p = SampledSine(a, 100e-6, 10, 4000);
  Result<RoughnessReport> r = ComputeProfileRoughness(p.u, p.z, MeanOnly());
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  const RoughnessParameters& q = r->parameters;
  EXPECT_NEAR(q.mean_abs_m / (2 * a / kPi), 1.0, 1e-6);
  EXPECT_NEAR(q.rms_m / (a / std::sqrt(2.0)), 1.0, 1e-6);
  EXPECT_NEAR(q.max_peak_m / a, 1.0, 1e-6);
  EXPECT_NEAR(q.max_valley_m / a, 1.0, 1e-6);
  EXPECT_NEAR(q.max_height_m / (2 * a), 1.0, 1e-6);
  EXPECT_NEAR(q.skewness, 0.0, 1e-9);  // symmetric profile
  EXPECT_NEAR(q.kurtosis, 1.5, 1e-9);  // mean sin^4 / (mean sin^2)^2 = 3/8 / 1/4
  EXPECT_EQ(r->signal, "primary");
  EXPECT_EQ(r->num_samples, p.u.size());
  EXPECT_FALSE(r->plane_removed);
  EXPECT_FALSE(r->flat);
  EXPECT_EQ(r->kind, RoughnessKind::kProfile);
}

TEST(ProfileRoughnessTest, LineRemovalRecoversTiltedCosine) {
  // A cosine even about the profile centre (so the least-squares line of the
  // cosine itself is flat) on top of a tilted line.
  const double a = 20e-6, wavelength = 80e-6;
  const int periods = 6, per_period = 4000;
  const double length = periods * wavelength;
  Profile p = SampledSine(a, wavelength, periods, per_period, kPi / 2);
  for (std::size_t i = 0; i < p.u.size(); ++i) {
    p.z[i] = a * std::cos(2 * kPi * (p.u[i] - length / 2) / wavelength) + 0.15 * p.u[i] + 3e-4;
  }
  Result<RoughnessReport> r = ComputeProfileRoughness(p.u, p.z);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_TRUE(r->plane_removed);
  EXPECT_NEAR(r->slope_x, 0.15, 1e-9);
  EXPECT_NEAR(r->parameters.mean_abs_m / (2 * a / kPi), 1.0, 1e-6);
  EXPECT_NEAR(r->parameters.rms_m / (a / std::sqrt(2.0)), 1.0, 1e-6);
  EXPECT_NEAR(r->parameters.kurtosis, 1.5, 1e-6);
}

TEST(ProfileRoughnessTest, HandComputedParameters) {
  // Residuals about the mean 5 µm are {1, -2, 1, 0} µm.
  const std::vector<double> u = {0, 1e-6, 2e-6, 3e-6};
  const std::vector<double> z = {6e-6, 3e-6, 6e-6, 5e-6};
  Result<RoughnessReport> r = ComputeProfileRoughness(u, z, MeanOnly());
  ASSERT_TRUE(r.ok());
  const RoughnessParameters& q = r->parameters;
  EXPECT_NEAR(q.mean_abs_m, 1e-6, 1e-18);
  EXPECT_NEAR(q.rms_m, std::sqrt(1.5) * 1e-6, 1e-18);
  EXPECT_NEAR(q.max_peak_m, 1e-6, 1e-18);
  EXPECT_NEAR(q.max_valley_m, 2e-6, 1e-18);
  EXPECT_NEAR(q.max_height_m, 3e-6, 1e-18);
  EXPECT_NEAR(q.skewness, -1.5 / std::pow(1.5, 1.5), 1e-12);
  EXPECT_NEAR(q.kurtosis, 2.0, 1e-12);
  EXPECT_NEAR(r->reference_height_m, 5e-6, 1e-18);
}

TEST(ProfileRoughnessTest, SkewnessSignFollowsAsymmetry) {
  // Flat with sparse upward spikes: positive skew, heavy tails.
  std::vector<double> u, up, down;
  for (int i = 0; i < 1000; ++i) {
    u.push_back(i * 1e-6);
    up.push_back(i % 50 == 0 ? 20e-6 : 0.0);
    down.push_back(-up.back());
  }
  Result<RoughnessReport> r_up = ComputeProfileRoughness(u, up, MeanOnly());
  Result<RoughnessReport> r_down = ComputeProfileRoughness(u, down, MeanOnly());
  ASSERT_TRUE(r_up.ok() && r_down.ok());
  EXPECT_GT(r_up->parameters.skewness, 5.0);
  EXPECT_LT(r_down->parameters.skewness, -5.0);
  EXPECT_NEAR(r_up->parameters.skewness, -r_down->parameters.skewness, 1e-9);
  EXPECT_GT(r_up->parameters.kurtosis, 10.0);
  EXPECT_GT(r_up->parameters.max_peak_m, 19e-6);
  EXPECT_GT(r_down->parameters.max_valley_m, 19e-6);
}

TEST(ProfileRoughnessTest, TiltedLineIsFlat) {
  std::vector<double> u, z;
  for (int i = 0; i < 500; ++i) {
    u.push_back(0.2 + i * 4e-6);
    z.push_back(-0.7 * u.back() + 0.01);
  }
  Result<RoughnessReport> r = ComputeProfileRoughness(u, z);
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r->parameters.rms_m, 1e-15);
  EXPECT_LT(r->parameters.max_height_m, 1e-14);
  EXPECT_TRUE(r->flat);
  EXPECT_EQ(r->parameters.skewness, 0.0);
  EXPECT_EQ(r->parameters.kurtosis, 0.0);
  EXPECT_THAT(r->BriefReport(), HasSubstr("flat"));
}

TEST(ProfileRoughnessTest, ExactlyZeroHeightsGiveZeroShapeParameters) {
  const std::vector<double> u = {0, 1, 2, 3}, z = {0, 0, 0, 0};
  Result<RoughnessReport> r = ComputeProfileRoughness(u, z);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->parameters.rms_m, 0.0);
  EXPECT_EQ(r->parameters.skewness, 0.0);
  EXPECT_EQ(r->parameters.kurtosis, 0.0);
  EXPECT_TRUE(r->flat);
}

TEST(ProfileRoughnessTest, GaussianFilterReportsRoughnessSignal) {
  // Short wave (lambda_c / 8) on a long wave (30 lambda_c): the roughness
  // signal is the short wave; the long wave only leaks in near the ends.
  const double cutoff = 80e-6, spacing = cutoff / 100;
  const double a_short = 5e-6, a_long = 5e-6;
  std::vector<double> u, z;
  for (int i = 0; i < 24000; ++i) {  // 24 lambda_c
    u.push_back(i * spacing);
    z.push_back(a_short * std::sin(2 * kPi * u.back() / (cutoff / 8)) +
                a_long * std::sin(2 * kPi * u.back() / (30 * cutoff) + 0.5));
  }
  RoughnessOptions o;
  o.gaussian_cutoff_m = cutoff;
  Result<RoughnessReport> r = ComputeProfileRoughness(u, z, o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_TRUE(r->gaussian_filtered);
  EXPECT_EQ(r->signal,
            "roughness (Gaussian \xCE\xBB"
            "c=80 \xC2\xB5m)");
  EXPECT_NEAR(r->parameters.rms_m / (a_short / std::sqrt(2.0)), 1.0, 0.01);
  EXPECT_NEAR(r->parameters.kurtosis, 1.5, 0.03);

  Result<RoughnessReport> primary = ComputeProfileRoughness(u, z);
  ASSERT_TRUE(primary.ok());
  EXPECT_EQ(primary->signal, "primary");
  EXPECT_GT(primary->parameters.rms_m, 1.3 * r->parameters.rms_m);
}

TEST(ProfileRoughnessTest, RejectsBadInput) {
  const std::vector<double> two = {0, 1};
  Result<RoughnessReport> few = ComputeProfileRoughness(two, two);
  EXPECT_EQ(few.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(few.status().message(), HasSubstr("at least 3"));

  const std::vector<double> same = {1, 1, 1}, z = {0, 1, 0};
  Result<RoughnessReport> degenerate = ComputeProfileRoughness(same, z);
  EXPECT_EQ(degenerate.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(degenerate.status().message(), HasSubstr("positions are equal"));
  // Without line removal the positions do not matter.
  EXPECT_TRUE(ComputeProfileRoughness(same, z, MeanOnly()).ok());

  const std::vector<double> four = {0, 1, 2, 3};
  EXPECT_EQ(ComputeProfileRoughness(four, z).status().code(), StatusCode::kInvalidArgument);

  const std::vector<double> nan = {0, NAN, 1};
  EXPECT_EQ(ComputeProfileRoughness(z, nan).status().code(), StatusCode::kInvalidArgument);

  RoughnessOptions negative;
  negative.gaussian_cutoff_m = -1;
  Result<RoughnessReport> bad = ComputeProfileRoughness(four, four, negative);
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(bad.status().message(), HasSubstr("gaussian_cutoff_m"));

  RoughnessOptions filtered;
  filtered.gaussian_cutoff_m = 100;
  const std::vector<double> unsorted = {0, 2, 1, 3};
  Result<RoughnessReport> order = ComputeProfileRoughness(unsorted, four, filtered);
  EXPECT_EQ(order.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(order.status().message(), HasSubstr("sorted"));
  // Unsorted positions are fine without the filter.
  EXPECT_TRUE(ComputeProfileRoughness(unsorted, four).ok());
}

TEST(ArealRoughnessTest, TiltedPlaneIsFlatOrganizedAndScattered) {
  PlaneWallOptions o;
  o.nx = 40;
  o.ny = 30;
  o.slope_x = 0.4;
  o.slope_y = -1.2;
  o.offset_m = 2e-4;
  PointPatch wall = MakePlaneWall(o);
  Result<RoughnessReport> r = ComputeArealRoughness(wall);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->kind, RoughnessKind::kAreal);
  EXPECT_LT(r->parameters.rms_m, 1e-18);
  EXPECT_LT(r->parameters.max_height_m, 1e-17);
  EXPECT_TRUE(r->flat);
  EXPECT_EQ(r->parameters.skewness, 0.0);
  EXPECT_EQ(r->parameters.kurtosis, 0.0);
  EXPECT_NEAR(r->slope_x, 0.4, 1e-12);
  EXPECT_NEAR(r->slope_y, -1.2, 1e-12);
  EXPECT_NEAR(r->reference_height_m, 2e-4, 1e-16);  // grid centred on 0

  // Scattered: jitter x, y (moving points along the plane would change z, so
  // recompute z on the plane), drop the grid shape.
  AddXyJitter(wall, 1e-6, 3);
  for (Eigen::Vector3d& p : wall.points) p.z() = 2e-4 + 0.4 * p.x() - 1.2 * p.y();
  wall.width = wall.height = 0;
  Result<RoughnessReport> s = ComputeArealRoughness(wall);
  ASSERT_TRUE(s.ok());
  EXPECT_LT(s->parameters.rms_m, 1e-18);
  EXPECT_TRUE(s->flat);

  // Without plane removal the tilt is roughness.
  Result<RoughnessReport> tilted = ComputeArealRoughness(wall, MeanOnly());
  ASSERT_TRUE(tilted.ok());
  EXPECT_GT(tilted->parameters.rms_m, 1e-5);
  EXPECT_FALSE(tilted->plane_removed);
  EXPECT_EQ(tilted->slope_x, 0.0);
}

TEST(ArealRoughnessTest, SineWallGivesAnalyticSaSq) {
  SineWallOptions o;
  o.amplitude_m = 30e-6;
  o.wavelength_m = 200e-6;
  o.spacing_m = o.wavelength_m / 2000;  // 2000 samples per period
  o.nx = 4000;                          // two whole periods
  o.ny = 3;
  o.phase_rad = kPi / 2;  // even about x = 0: no fitted tilt
  const PointPatch wall = MakeSineWall(o);
  Result<RoughnessReport> r = ComputeArealRoughness(wall);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  const double a = o.amplitude_m;
  EXPECT_NEAR(r->parameters.mean_abs_m / (2 * a / kPi), 1.0, 1e-6);
  EXPECT_NEAR(r->parameters.rms_m / (a / std::sqrt(2.0)), 1.0, 1e-6);
  EXPECT_NEAR(r->parameters.skewness, 0.0, 1e-9);
  EXPECT_NEAR(r->parameters.kurtosis, 1.5, 1e-9);
  EXPECT_NEAR(r->slope_x, 0.0, 1e-12);
  EXPECT_EQ(r->num_samples, wall.size());
}

TEST(ArealRoughnessTest, PlaneRemovalIgnoresAddedTilt) {
  RoughWallOptions o;
  o.nx = o.ny = 80;
  o.seed = 11;
  PointPatch wall = MakeGaussianRoughWall(o);
  ASSERT_FALSE(wall.empty()) << wall.source;
  Result<RoughnessReport> level = ComputeArealRoughness(wall);
  for (Eigen::Vector3d& p : wall.points) p.z() += 0.3 * p.x() + 0.2 * p.y() + 1e-3;
  Result<RoughnessReport> tilted = ComputeArealRoughness(wall);
  ASSERT_TRUE(level.ok() && tilted.ok());
  EXPECT_NEAR(tilted->parameters.rms_m / level->parameters.rms_m, 1.0, 1e-9);
  EXPECT_NEAR(tilted->parameters.mean_abs_m / level->parameters.mean_abs_m, 1.0, 1e-9);
  EXPECT_NEAR(tilted->parameters.skewness, level->parameters.skewness, 1e-6);
  EXPECT_NEAR(tilted->slope_x, 0.3, 1e-9);
}

TEST(ArealRoughnessTest, GaussianFilterOnOrganizedGrid) {
  RoughWallOptions o;
  o.nx = o.ny = 120;
  o.spacing_m = 4e-6;
  o.correlation_length_m = 20e-6;
  o.seed = 5;
  PointPatch wall = MakeGaussianRoughWall(o);
  // Add a long wave (4 x the cut-off) that the filter should mostly remove.
  const double cutoff = 100e-6;
  for (Eigen::Vector3d& p : wall.points) p.z() += 60e-6 * std::sin(2 * kPi * p.x() / 400e-6);
  RoughnessOptions f;
  f.gaussian_cutoff_m = cutoff;
  Result<RoughnessReport> rough = ComputeArealRoughness(wall, f);
  Result<RoughnessReport> primary = ComputeArealRoughness(wall);
  ASSERT_TRUE(rough.ok()) << rough.status().ToString();
  ASSERT_TRUE(primary.ok());
  EXPECT_EQ(rough->signal,
            "roughness (Gaussian \xCE\xBB"
            "c=100 \xC2\xB5m)");
  EXPECT_TRUE(rough->gaussian_filtered);
  EXPECT_EQ(rough->gaussian_cutoff_m, cutoff);
  EXPECT_GT(primary->parameters.rms_m, 40e-6);
  EXPECT_LT(rough->parameters.rms_m, 32e-6);
  EXPECT_GT(rough->parameters.rms_m, 10e-6);
  EXPECT_THAT(rough->BriefReport(), HasSubstr("Sq="));
  EXPECT_THAT(rough->BriefReport(), HasSubstr("plane removed"));
}

TEST(ArealRoughnessTest, JitteredGridIsFilteredLedgeIsNot) {
  RoughWallOptions o;
  o.nx = o.ny = 60;
  o.xy_jitter_m = o.spacing_m / 4;
  RoughnessOptions f;
  f.gaussian_cutoff_m = 40e-6;
  EXPECT_TRUE(ComputeArealRoughness(MakeGaussianRoughWall(o), f).ok());

  LedgeWallOptions l;
  const PointPatch ledge = MakeLedgeWall(l);
  ASSERT_TRUE(ledge.organized());
  Result<RoughnessReport> r = ComputeArealRoughness(ledge, f);
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(r.status().message(), HasSubstr("regular grid"));
  // Plane removal alone works on it.
  EXPECT_TRUE(ComputeArealRoughness(ledge).ok());
}

TEST(ArealRoughnessTest, RejectsBadInput) {
  PointPatch few;
  few.points = {{0, 0, 0}, {1, 0, 0}};
  Result<RoughnessReport> a = ComputeArealRoughness(few);
  EXPECT_EQ(a.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(a.status().message(), HasSubstr("at least 3"));

  PointPatch strip;  // collinear in x, y: a vertical strip
  for (int i = 0; i < 20; ++i) strip.points.emplace_back(0.0, i * 1e-6, (i % 2) * 1e-6);
  strip.source = "strip.pcd";
  Result<RoughnessReport> b = ComputeArealRoughness(strip);
  EXPECT_EQ(b.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(b.status().message(), HasSubstr("collinear"));
  EXPECT_THAT(b.status().message(), HasSubstr("strip.pcd"));

  RoughWallOptions o;
  o.nx = o.ny = 20;
  PointPatch scattered = MakeGaussianRoughWall(o);
  scattered.width = scattered.height = 0;
  RoughnessOptions f;
  f.gaussian_cutoff_m = 40e-6;
  Result<RoughnessReport> c = ComputeArealRoughness(scattered, f);
  EXPECT_EQ(c.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(c.status().message(), HasSubstr("organized"));
  EXPECT_TRUE(ComputeArealRoughness(scattered).ok());

  PointPatch nan = MakeGaussianRoughWall(o);
  nan.points[7].z() = NAN;
  Result<RoughnessReport> d = ComputeArealRoughness(nan);
  EXPECT_EQ(d.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(d.status().message(), HasSubstr("point 7"));

  RoughnessOptions inf;
  inf.gaussian_cutoff_m = INFINITY;
  EXPECT_EQ(ComputeArealRoughness(MakeGaussianRoughWall(o), inf).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(PrescreenTest, VerdictBooleansAndText) {
  RoughnessParameters p;
  p.mean_abs_m = 120e-6;
  p.rms_m = 150e-6;
  AttachmentPrescreen v = PrescreenAttachment(p);
  EXPECT_TRUE(v.mean_abs_exceeds);
  EXPECT_TRUE(v.rms_exceeds);
  EXPECT_TRUE(v.rougher_than_test_wall);
  EXPECT_THAT(v.text, HasSubstr("Ra 120.0 \xC2\xB5m > 93.0 \xC2\xB5m"));
  EXPECT_THAT(v.text, HasSubstr("rougher than the paper's test wall"));
  EXPECT_THAT(v.text, HasSubstr("information only"));
  EXPECT_EQ(v.text.find('\n'), std::string::npos);

  p.mean_abs_m = 93e-6;  // equal is not above
  v = PrescreenAttachment(p);
  EXPECT_FALSE(v.mean_abs_exceeds);
  EXPECT_TRUE(v.rms_exceeds);
  EXPECT_FALSE(v.rougher_than_test_wall);
  EXPECT_THAT(v.text, HasSubstr("only partly"));

  p.mean_abs_m = 100e-6;
  p.rms_m = 130e-6;
  v = PrescreenAttachment(p);
  EXPECT_TRUE(v.mean_abs_exceeds);
  EXPECT_FALSE(v.rms_exceeds);
  EXPECT_FALSE(v.rougher_than_test_wall);

  p.mean_abs_m = 10e-6;
  p.rms_m = 12e-6;
  v = PrescreenAttachment(p, RoughnessKind::kAreal);
  EXPECT_FALSE(v.mean_abs_exceeds || v.rms_exceeds || v.rougher_than_test_wall);
  EXPECT_THAT(v.text, HasSubstr("Sa 10.0"));
  EXPECT_THAT(v.text, HasSubstr("Sq 12.0"));
  EXPECT_THAT(v.text, HasSubstr("not rougher"));
  EXPECT_THAT(v.text, Not(HasSubstr("Ra ")));

  p.mean_abs_m = NAN;
  p.rms_m = NAN;
  v = PrescreenAttachment(p);
  EXPECT_FALSE(v.mean_abs_exceeds || v.rms_exceeds);

  PrescreenThresholds low;
  low.mean_abs_m = 5e-6;
  low.rms_m = 6e-6;
  RoughnessReport report;
  report.kind = RoughnessKind::kAreal;
  report.parameters.mean_abs_m = 10e-6;
  report.parameters.rms_m = 12e-6;
  v = PrescreenAttachment(report, low);
  EXPECT_TRUE(v.rougher_than_test_wall);
  EXPECT_THAT(v.text, HasSubstr("Sa"));
}

TEST(HeightParametersTest, DirectComputationAndFlatThreshold) {
  const std::vector<double> z = {2e-6, -2e-6, 2e-6, -2e-6};
  RoughnessParameters p = ComputeHeightParameters(z);
  EXPECT_DOUBLE_EQ(p.mean_abs_m, 2e-6);
  EXPECT_DOUBLE_EQ(p.rms_m, 2e-6);
  EXPECT_DOUBLE_EQ(p.max_height_m, 4e-6);
  EXPECT_DOUBLE_EQ(p.kurtosis, 1.0);
  EXPECT_DOUBLE_EQ(p.skewness, 0.0);
  RoughnessParameters q = ComputeHeightParameters(z, 3e-6);  // below threshold: flat
  EXPECT_EQ(q.kurtosis, 0.0);
  EXPECT_DOUBLE_EQ(q.rms_m, 2e-6);
  RoughnessParameters empty = ComputeHeightParameters({});
  EXPECT_EQ(empty.rms_m, 0.0);
}

}  // namespace
}  // namespace clawplan
