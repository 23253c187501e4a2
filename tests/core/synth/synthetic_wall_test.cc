#include "clawplan/synth/synthetic_wall.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/roughness/roughness.h"
#include "clawplan/units.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;

double Sq(const PointPatch& patch) {
  Result<RoughnessReport> r = ComputeArealRoughness(patch);
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  return r.ok() ? r->parameters.rms_m : -1.0;
}

// Normalised autocorrelation of z along columns (dx = 1) or rows (dy = 1)
// at integer lag k.
double Acf(const PointPatch& p, std::size_t k, bool along_x) {
  const std::size_t w = p.width, h = p.height;
  double num = 0, den = 0;
  std::size_t pairs = 0;
  for (std::size_t r = 0; r < h; ++r) {
    for (std::size_t c = 0; c < w; ++c) {
      den += p.points[r * w + c].z() * p.points[r * w + c].z();
      const std::size_t r2 = along_x ? r : r + k, c2 = along_x ? c + k : c;
      if (r2 >= h || c2 >= w) continue;
      num += p.points[r * w + c].z() * p.points[r2 * w + c2].z();
      ++pairs;
    }
  }
  return (num / static_cast<double>(pairs)) / (den / static_cast<double>(w * h));
}

// Lag (in cells, interpolated in log ACF) where the ACF falls to 1/e.
double OneOverELag(const PointPatch& p, bool along_x) {
  double prev = 1.0;
  for (std::size_t k = 1; k < 100; ++k) {
    const double cur = Acf(p, k, along_x);
    if (cur <= std::exp(-1.0)) {
      // ACF = exp(-tau^2/lambda^2): -log ACF is linear in tau^2.
      const double a = -std::log(prev), b = -std::log(std::max(cur, 1e-12));
      const double t2 =
          (k - 1.0) * (k - 1.0) + (1.0 - a) / (b - a) * (k * k - (k - 1.0) * (k - 1.0));
      return std::sqrt(t2);
    }
    prev = cur;
  }
  return -1;
}

TEST(GaussianRoughWallTest, LayoutIsOrganizedAndCentred) {
  RoughWallOptions o;
  o.nx = 7;
  o.ny = 4;
  o.spacing_m = 5e-6;
  const PointPatch p = MakeGaussianRoughWall(o);
  ASSERT_EQ(p.size(), 28u) << p.source;
  EXPECT_EQ(p.width, 7u);
  EXPECT_EQ(p.height, 4u);
  EXPECT_TRUE(p.organized());
  EXPECT_EQ(p.origin, Eigen::Vector3d::Zero());
  for (std::size_t j = 0; j < 4; ++j) {
    for (std::size_t i = 0; i < 7; ++i) {
      EXPECT_DOUBLE_EQ(p.points[j * 7 + i].x(), (i - 3.0) * 5e-6);
      EXPECT_DOUBLE_EQ(p.points[j * 7 + i].y(), (j - 1.5) * 5e-6);
    }
  }
  EXPECT_THAT(p.source, HasSubstr("seed 1"));
}

TEST(GaussianRoughWallTest, SameSeedIdenticalDifferentSeedDifferent) {
  RoughWallOptions o;
  o.nx = 64;
  o.ny = 48;
  o.xy_jitter_m = 1e-6;
  o.seed = 42;
  const PointPatch a = MakeGaussianRoughWall(o);
  const PointPatch b = MakeGaussianRoughWall(o);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a.points[i], b.points[i]) << i;
  o.seed = 43;
  const PointPatch c = MakeGaussianRoughWall(o);
  ASSERT_EQ(a.size(), c.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += a.points[i].z() != c.points[i].z();
  EXPECT_GT(differ, a.size() * 99 / 100);
}

// Golden values pin the generator down bit for bit: a change of algorithm,
// engine, seeding or arithmetic order fails here. They are the same on every
// IEEE-754 machine (no libm in the generator; see synthetic_wall.h).
TEST(GaussianRoughWallTest, GoldenValues) {
  RoughWallOptions o;
  o.nx = 16;
  o.ny = 12;
  o.seed = 2024;
  const PointPatch p = MakeGaussianRoughWall(o);
  ASSERT_EQ(p.size(), 192u);
  // Hex literals: exact. (-5.1617812432910677e-05, -1.8808817164985452e-05,
  // 1.4127864128888186e-05, -3.0451864509383521e-05.)
  EXPECT_EQ(p.points[0].z(), -0x1.b100687c344b2p-15);
  EXPECT_EQ(p.points[17].z(), -0x1.3b8f412d7821ep-16);
  EXPECT_EQ(p.points[100].z(), 0x1.da0d6dc54cdbdp-17);
  EXPECT_EQ(p.points[191].z(), -0x1.fee5c31d9324bp-16);
}

TEST(GaussianRoughWallTest, RmsAfterPlaneRemovalIsExact) {
  struct Case {
    std::size_t nx, ny;
    double rms, corr, jitter;
  };
  for (const Case& c : {Case{100, 100, 30e-6, 30e-6, 0}, Case{73, 41, 130e-6, 12e-6, 1e-6},
                        Case{50, 60, 5e-6, 0, 0}, Case{2, 3, 1e-6, 8e-6, 0}}) {
    RoughWallOptions o;
    o.nx = c.nx;
    o.ny = c.ny;
    o.rms_height_m = c.rms;
    o.correlation_length_m = c.corr;
    o.xy_jitter_m = c.jitter;
    const PointPatch p = MakeGaussianRoughWall(o);
    ASSERT_EQ(p.size(), c.nx * c.ny) << p.source;
    EXPECT_NEAR(Sq(p) / c.rms, 1.0, 1e-9) << p.source;
  }
}

TEST(GaussianRoughWallTest, ZeroRmsGivesFlatWall) {
  RoughWallOptions o;
  o.rms_height_m = 0;
  const PointPatch p = MakeGaussianRoughWall(o);
  ASSERT_EQ(p.size(), 10000u);
  for (const Eigen::Vector3d& q : p.points) EXPECT_EQ(q.z(), 0.0);
}

TEST(GaussianRoughWallTest, CorrelationLengthMatchesAcfDefinition) {
  RoughWallOptions o;
  o.nx = o.ny = 512;
  o.spacing_m = 4e-6;
  o.correlation_length_m = 30e-6;  // 7.5 cells
  o.seed = 9;
  const PointPatch p = MakeGaussianRoughWall(o);
  ASSERT_EQ(p.size(), 512u * 512u);
  const double target = o.correlation_length_m / o.spacing_m;
  const double lx = OneOverELag(p, true), ly = OneOverELag(p, false);
  EXPECT_NEAR(lx / target, 1.0, 0.15) << "x: " << lx << " cells";
  EXPECT_NEAR(ly / target, 1.0, 0.15) << "y: " << ly << " cells";
  // Shape: ACF(lambda/2) = exp(-1/4).
  EXPECT_NEAR(Acf(p, 4, true), std::exp(-(4 / target) * (4 / target)), 0.06);
}

TEST(GaussianRoughWallTest, WhiteNoiseIsUncorrelatedAndGaussian) {
  RoughWallOptions o;
  o.nx = o.ny = 300;
  o.correlation_length_m = 0;
  o.seed = 77;
  const PointPatch p = MakeGaussianRoughWall(o);
  ASSERT_EQ(p.size(), 90000u);
  EXPECT_LT(std::fabs(Acf(p, 1, true)), 0.02);
  EXPECT_LT(std::fabs(Acf(p, 1, false)), 0.02);
  Result<RoughnessReport> r = ComputeArealRoughness(p);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->parameters.skewness, 0.0, 0.05);
  EXPECT_NEAR(r->parameters.kurtosis, 3.0, 0.1);
  // Gaussian: Sa / Sq = sqrt(2 / pi).
  EXPECT_NEAR(r->parameters.mean_abs_m / r->parameters.rms_m, std::sqrt(2 / kPi), 0.01);
}

TEST(GaussianRoughWallTest, JitterStaysWithinBounds) {
  RoughWallOptions o;
  o.nx = 30;
  o.ny = 20;
  o.xy_jitter_m = 0.8e-6;
  const PointPatch p = MakeGaussianRoughWall(o);
  ASSERT_EQ(p.size(), 600u);
  double max_dev = 0;
  for (std::size_t j = 0; j < o.ny; ++j) {
    for (std::size_t i = 0; i < o.nx; ++i) {
      const Eigen::Vector3d& q = p.points[j * o.nx + i];
      max_dev = std::max(max_dev, std::fabs(q.x() - (i - 14.5) * o.spacing_m));
      max_dev = std::max(max_dev, std::fabs(q.y() - (j - 9.5) * o.spacing_m));
    }
  }
  EXPECT_LE(max_dev, 0.8e-6 * (1 + 1e-9));
  EXPECT_GT(max_dev, 0.5e-6);
}

TEST(GaussianRoughWallTest, InvalidOptionsGiveEmptyPatchWithMessage) {
  auto expect_invalid = [](RoughWallOptions o, const char* field) {
    const Status st = ValidateRoughWallOptions(o);
    EXPECT_EQ(st.code(), StatusCode::kInvalidArgument) << field;
    EXPECT_THAT(st.message(), HasSubstr(field));
    const PointPatch p = MakeGaussianRoughWall(o);
    EXPECT_TRUE(p.empty()) << field;
    EXPECT_THAT(p.source, HasSubstr(field));
  };
  RoughWallOptions o;
  EXPECT_TRUE(ValidateRoughWallOptions(o).ok());
  RoughWallOptions a = o;
  a.nx = 1;
  expect_invalid(a, "nx");
  RoughWallOptions b = o;
  b.spacing_m = 0;
  expect_invalid(b, "spacing_m");
  RoughWallOptions c = o;
  c.rms_height_m = -1e-6;
  expect_invalid(c, "rms_height_m");
  RoughWallOptions d = o;
  d.xy_jitter_m = NAN;
  expect_invalid(d, "xy_jitter_m");
  RoughWallOptions e = o;
  e.correlation_length_m = 1.0;  // a metre at 4 µm spacing: huge padding
  expect_invalid(e, "correlation_length_m");
  RoughWallOptions f = o;
  f.nx = f.ny = std::size_t{1} << 20;
  expect_invalid(f, "exceeds");
}

TEST(PlaneWallTest, ExactPlane) {
  PlaneWallOptions o;
  o.nx = 5;
  o.ny = 4;
  o.spacing_m = 10e-6;
  o.slope_x = 0.5;
  o.slope_y = -2;
  o.offset_m = 1e-5;
  const PointPatch p = MakePlaneWall(o);
  ASSERT_EQ(p.size(), 20u);
  EXPECT_TRUE(p.organized());
  for (const Eigen::Vector3d& q : p.points) {
    EXPECT_DOUBLE_EQ(q.z(), 1e-5 + 0.5 * q.x() - 2 * q.y());
  }
  EXPECT_DOUBLE_EQ(p.points[0].x(), -20e-6);
  EXPECT_DOUBLE_EQ(p.points[0].y(), -15e-6);
  o.slope_x = INFINITY;
  EXPECT_TRUE(MakePlaneWall(o).empty());
}

TEST(SineWallTest, MatchesFormulaAlongXAndY) {
  SineWallOptions o;
  o.nx = 50;
  o.ny = 40;
  o.amplitude_m = 7e-6;
  o.wavelength_m = 33e-6;
  o.phase_rad = 0.7;
  PointPatch p = MakeSineWall(o);
  ASSERT_EQ(p.size(), 2000u);
  for (const Eigen::Vector3d& q : p.points) {
    EXPECT_NEAR(q.z(), 7e-6 * std::sin(2 * kPi * q.x() / 33e-6 + 0.7), 1e-19);
  }
  o.along_y = true;
  p = MakeSineWall(o);
  for (const Eigen::Vector3d& q : p.points) {
    EXPECT_NEAR(q.z(), 7e-6 * std::sin(2 * kPi * q.y() / 33e-6 + 0.7), 1e-19);
  }
  o.wavelength_m = 0;
  EXPECT_TRUE(MakeSineWall(o).empty());
  EXPECT_THAT(MakeSineWall(o).source, HasSubstr("wavelength_m"));
}

TEST(LedgeWallTest, UpwardFacingStepWithSampledFace) {
  LedgeWallOptions o;
  o.nx = 6;
  o.ny = 10;  // rows at y = (j - 4.5) * 4 µm: 5 below, 5 above 0
  o.spacing_m = 4e-6;
  o.step_height_m = 10e-6;  // ceil(10 / 4) = 3 face intervals, 4 face rows
  const PointPatch p = MakeLedgeWall(o);
  ASSERT_TRUE(p.organized()) << p.source;
  EXPECT_EQ(p.width, 6u);
  ASSERT_EQ(p.height, 5u + 4u + 5u);
  auto row = [&](std::size_t r) { return p.points[r * p.width]; };
  for (std::size_t r = 0; r < 5; ++r) {
    EXPECT_LT(row(r).y(), 0.0);
    EXPECT_EQ(row(r).z(), 10e-6);
  }
  const double face_z[] = {10e-6, 10e-6 * 2 / 3, 10e-6 / 3, 0.0};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(row(5 + k).y(), 0.0);
    EXPECT_NEAR(row(5 + k).z(), face_z[k], 1e-20);
  }
  for (std::size_t r = 9; r < 14; ++r) {
    EXPECT_GT(row(r).y(), 0.0);
    EXPECT_EQ(row(r).z(), 0.0);
  }
  // Every row spans the same x.
  for (std::size_t r = 0; r < p.height; ++r) {
    for (std::size_t i = 0; i < p.width; ++i) {
      EXPECT_DOUBLE_EQ(p.points[r * p.width + i].x(), (i - 2.5) * 4e-6);
    }
  }
}

TEST(LedgeWallTest, GridRowOnTheStepIsReplacedAndNegativeStep) {
  LedgeWallOptions o;
  o.nx = 3;
  o.ny = 5;                 // rows at -8, -4, 0, 4, 8 µm
  o.step_height_m = -8e-6;  // downward-facing
  o.face_spacing_m = 2e-6;  // 4 intervals, 5 face rows
  const PointPatch p = MakeLedgeWall(o);
  ASSERT_EQ(p.height, 2u + 5u + 2u);
  EXPECT_EQ(p.points[0].z(), -8e-6);
  EXPECT_EQ(p.points[2 * 3].z(), -8e-6);  // face top row, at y = 0
  EXPECT_EQ(p.points[2 * 3].y(), 0.0);
  EXPECT_EQ(p.points[6 * 3].z(), 0.0);  // face bottom row
  EXPECT_EQ(p.points[8 * 3].z(), 0.0);
  EXPECT_EQ(p.points[8 * 3].y(), 8e-6);
}

TEST(HeightFieldWallTest, GenericAndInvalid) {
  const PointPatch p = MakeHeightFieldWall(3, 2, 1e-6, [](double x, double y) { return x * y; });
  ASSERT_EQ(p.size(), 6u);
  EXPECT_DOUBLE_EQ(p.points[5].z(), 1e-6 * 0.5e-6);
  EXPECT_TRUE(MakeHeightFieldWall(0, 2, 1e-6, [](double, double) { return 0.0; }).empty());
  EXPECT_TRUE(MakeHeightFieldWall(2, 2, -1, [](double, double) { return 0.0; }).empty());
  EXPECT_TRUE(MakeHeightFieldWall(2, 2, 1e-6, nullptr).empty());
}

TEST(JitterTest, HeightJitterBoundedDeterministicKeepsXy) {
  PlaneWallOptions o;
  const PointPatch base = MakePlaneWall(o);
  PointPatch a = base, b = base, c = base;
  AddHeightJitter(a, 2e-6, 5);
  AddHeightJitter(b, 2e-6, 5);
  AddHeightJitter(c, 2e-6, 6);
  double max_dz = 0;
  for (std::size_t i = 0; i < base.size(); ++i) {
    EXPECT_EQ(a.points[i], b.points[i]);
    EXPECT_EQ(a.points[i].head<2>(), base.points[i].head<2>());
    max_dz = std::max(max_dz, std::fabs(a.points[i].z() - base.points[i].z()));
  }
  EXPECT_LE(max_dz, 2e-6);
  EXPECT_GT(max_dz, 1.9e-6);
  EXPECT_NE(a.points[0].z(), c.points[0].z());
  EXPECT_EQ(a.width, base.width);
  PointPatch d = base;
  AddHeightJitter(d, 0, 5);
  EXPECT_EQ(d.points, base.points);
}

TEST(JitterTest, XyJitterBoundedKeepsZ) {
  PlaneWallOptions o;
  const PointPatch base = MakePlaneWall(o);
  PointPatch a = base;
  AddXyJitter(a, 1e-6, 8);
  for (std::size_t i = 0; i < base.size(); ++i) {
    EXPECT_EQ(a.points[i].z(), base.points[i].z());
    EXPECT_LE((a.points[i] - base.points[i]).cwiseAbs().maxCoeff(), 1e-6);
  }
  EXPECT_NE(a.points[3], base.points[3]);
}

TEST(DuplicateTest, AppendsCopiesAndDropsGridShape) {
  PlaneWallOptions o;
  o.nx = 4;
  o.ny = 3;
  o.slope_x = 1;
  PointPatch p = MakePlaneWall(o);
  const PointPatch base = p;
  const std::vector<std::size_t> idx = {5, 0, 5};
  ASSERT_TRUE(DuplicatePoints(p, idx).ok());
  ASSERT_EQ(p.size(), 15u);
  EXPECT_EQ(p.points[12], base.points[5]);
  EXPECT_EQ(p.points[13], base.points[0]);
  EXPECT_EQ(p.points[14], base.points[5]);
  EXPECT_FALSE(p.organized());
  EXPECT_EQ(p.width, 0u);

  PointPatch q = base;
  const std::vector<std::size_t> bad = {1, 12};
  Status st = DuplicatePoints(q, bad);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(st.message(), HasSubstr("12"));
  EXPECT_EQ(q.points, base.points);
  EXPECT_TRUE(q.organized());

  PointPatch r = base;
  DuplicateEveryNthPoint(r, 5);  // 0, 5, 10
  ASSERT_EQ(r.size(), 15u);
  EXPECT_EQ(r.points[14], base.points[10]);
  PointPatch s = base;
  DuplicateEveryNthPoint(s, 0);
  EXPECT_EQ(s.size(), 12u);
  EXPECT_TRUE(s.organized());
}

}  // namespace
}  // namespace clawplan
