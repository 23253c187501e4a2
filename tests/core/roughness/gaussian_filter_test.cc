#include "clawplan/roughness/gaussian_filter.h"

#include <cmath>
#include <random>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/units.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;

constexpr double kCutoff = 80e-6;  // lambda_c = 0.08 mm

struct Profile {
  std::vector<double> u, z;
};

Profile UniformSine(double spacing, std::size_t n, double amplitude, double wavelength,
                    double phase = 0.3) {
  Profile p;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = static_cast<double>(i) * spacing;
    p.u.push_back(u);
    p.z.push_back(amplitude * std::sin(2 * kPi * u / wavelength + phase));
  }
  return p;
}

// Least-squares ratio sum(out * in) / sum(in^2) over samples at least
// `margin` from both ends: the filter's transmission where it is exact.
double InteriorTransmission(const std::vector<double>& u, const std::vector<double>& in,
                            const std::vector<double>& out, double margin) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (u[i] < u.front() + margin || u[i] > u.back() - margin) continue;
    num += out[i] * in[i];
    den += in[i] * in[i];
  }
  return num / den;
}

TEST(GaussianFilterTest, WeightFunctionAndTransmissionFormula) {
  EXPECT_NEAR(kGaussianFilterAlpha, std::sqrt(std::log(2.0) / kPi), 1e-16);
  EXPECT_NEAR(GaussianFilterWeight(0, kCutoff), 1.0 / (kGaussianFilterAlpha * kCutoff), 1e-6);
  // The weight integrates to one.
  const double dx = kCutoff / 1000;
  double integral = 0;
  for (int i = -3000; i <= 3000; ++i) integral += GaussianFilterWeight(i * dx, kCutoff) * dx;
  EXPECT_NEAR(integral, 1.0, 1e-12);
  // 50 % transmission at the cut-off, ISO 16610-21.
  EXPECT_NEAR(GaussianMeanLineTransmission(kCutoff, kCutoff), 0.5, 1e-15);
  EXPECT_GT(GaussianMeanLineTransmission(50 * kCutoff, kCutoff), 0.999);
  EXPECT_LT(GaussianMeanLineTransmission(kCutoff / 5, kCutoff), 1e-7);
}

TEST(GaussianFilterTest, HalfAmplitudeAtCutoff) {
  const double spacing = kCutoff / 200;
  const Profile p = UniformSine(spacing, 8000, 1e-6, kCutoff);
  Result<std::vector<double>> mean = GaussianProfileMeanLine(p.u, p.z, kCutoff);
  ASSERT_TRUE(mean.ok()) << mean.status().ToString();
  const double t = InteriorTransmission(p.u, p.z, *mean, 1.6 * kCutoff);
  EXPECT_NEAR(t, 0.5, 1e-6);
  // The roughness signal (input minus mean line) keeps the other half.
  std::vector<double> rough(p.z.size());
  for (std::size_t i = 0; i < rough.size(); ++i) rough[i] = p.z[i] - (*mean)[i];
  EXPECT_NEAR(InteriorTransmission(p.u, p.z, rough, 1.6 * kCutoff), 0.5, 1e-6);
}

TEST(GaussianFilterTest, TransmissionCurveMatchesFormula) {
  const double spacing = kCutoff / 100;
  for (double ratio : {0.3, 0.5, 0.8, 1.0, 1.5, 2.0, 5.0}) {
    const double wavelength = ratio * kCutoff;
    const Profile p = UniformSine(spacing, 6000, 2e-6, wavelength);
    Result<std::vector<double>> mean = GaussianProfileMeanLine(p.u, p.z, kCutoff);
    ASSERT_TRUE(mean.ok());
    EXPECT_NEAR(InteriorTransmission(p.u, p.z, *mean, 1.6 * kCutoff),
                GaussianMeanLineTransmission(wavelength, kCutoff), 1e-6)
        << "lambda / lambda_c = " << ratio;
  }
}

TEST(GaussianFilterTest, LongWaveRemovedShortWaveKept) {
  const double spacing = kCutoff / 50;
  const double amplitude = 10e-6;
  // Long: lambda = 50 lambda_c, two periods.
  {
    const Profile p = UniformSine(spacing, 5000, amplitude, 50 * kCutoff);
    Result<std::vector<double>> mean = GaussianProfileMeanLine(p.u, p.z, kCutoff);
    ASSERT_TRUE(mean.ok());
    double max_rough = 0;
    for (std::size_t i = 0; i < p.z.size(); ++i) {
      if (p.u[i] < 1.6 * kCutoff || p.u[i] > p.u.back() - 1.6 * kCutoff) continue;
      max_rough = std::max(max_rough, std::fabs(p.z[i] - (*mean)[i]));
    }
    EXPECT_LT(max_rough, 1e-3 * amplitude);
  }
  // Short: lambda = lambda_c / 5.
  {
    const Profile p = UniformSine(spacing, 2000, amplitude, kCutoff / 5);
    Result<std::vector<double>> mean = GaussianProfileMeanLine(p.u, p.z, kCutoff);
    ASSERT_TRUE(mean.ok());
    double max_mean = 0;
    for (std::size_t i = 0; i < p.z.size(); ++i) {
      if (p.u[i] < 1.6 * kCutoff || p.u[i] > p.u.back() - 1.6 * kCutoff) continue;
      max_mean = std::max(max_mean, std::fabs((*mean)[i]));
    }
    EXPECT_LT(max_mean, 1e-6 * amplitude);
  }
}

TEST(GaussianFilterTest, ConstantReproducedUpToTheEnds) {
  const double spacing = kCutoff / 20;
  std::vector<double> u, z;
  for (int i = 0; i < 300; ++i) {
    u.push_back(0.05 + i * spacing);
    z.push_back(7e-6);
  }
  Result<std::vector<double>> mean = GaussianProfileMeanLine(u, z, kCutoff);
  ASSERT_TRUE(mean.ok());
  for (double m : *mean) EXPECT_NEAR(m, 7e-6, 1e-20);
}

TEST(GaussianFilterTest, NonUniformSampling) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> gap(0.5, 1.5);
  const double spacing = kCutoff / 100;
  std::vector<double> u = {0.0}, z, c;
  while (u.size() < 6000) u.push_back(u.back() + gap(rng) * spacing);
  for (double x : u) {
    z.push_back(1e-6 * std::sin(2 * kPi * x / kCutoff));
    c.push_back(-3e-6);
  }
  Result<std::vector<double>> mean = GaussianProfileMeanLine(u, z, kCutoff);
  ASSERT_TRUE(mean.ok());
  EXPECT_NEAR(InteriorTransmission(u, z, *mean, 1.6 * kCutoff), 0.5, 5e-3);
  Result<std::vector<double>> flat = GaussianProfileMeanLine(u, c, kCutoff);
  ASSERT_TRUE(flat.ok());
  for (double m : *flat) EXPECT_NEAR(m, -3e-6, 1e-20);
}

TEST(GaussianFilterTest, ProfileRejectsBadInput) {
  const double s = kCutoff / 10;
  std::vector<double> u = {0, s, 3 * s, 2 * s, 4 * s}, z(5, 0.0);
  Result<std::vector<double>> unsorted = GaussianProfileMeanLine(u, z, kCutoff);
  EXPECT_EQ(unsorted.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(unsorted.status().message(), HasSubstr("sorted"));

  std::vector<double> coarse_u = {0, kCutoff / 2, kCutoff}, coarse_z(3, 0.0);
  Result<std::vector<double>> coarse = GaussianProfileMeanLine(coarse_u, coarse_z, kCutoff);
  EXPECT_EQ(coarse.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(coarse.status().message(), HasSubstr("too coarse"));

  std::vector<double> ok_u = {0, s, 2 * s};
  for (double bad : {0.0, -1.0, double{NAN}, double{INFINITY}}) {
    EXPECT_EQ(GaussianProfileMeanLine(ok_u, coarse_z, bad).status().code(),
              StatusCode::kInvalidArgument);
  }
  EXPECT_EQ(GaussianProfileMeanLine(ok_u, z, kCutoff).status().code(),
            StatusCode::kInvalidArgument);  // size mismatch
  std::vector<double> same = {1, 1, 1};
  EXPECT_EQ(GaussianProfileMeanLine(same, coarse_z, kCutoff).status().code(),
            StatusCode::kInvalidArgument);
}

// A cut-off of ~1e80 sample spacings (found by analyze_request_fuzzer: it
// sized the kernel past size_t) is a valid request: every weight the row can
// read is then ~1/a, so the mean line is the plain mean of the row.
TEST(GaussianFilterTest, HugeCutoffAgainstSpacingGivesTheRowMean) {
  const double spacing = 1e-85;
  std::vector<double> u, z;
  double sum = 0;
  for (int i = 0; i < 50; ++i) {
    u.push_back(i * spacing);
    z.push_back(1e-6 * i);
    sum += z.back();
  }
  Result<std::vector<double>> mean = GaussianProfileMeanLine(u, z, 1e-3);
  ASSERT_TRUE(mean.ok()) << mean.status().ToString();
  for (double m : *mean) EXPECT_NEAR(m, sum / 50, 1e-18);

  std::vector<double> grid(6 * 5);
  for (std::size_t i = 0; i < grid.size(); ++i) grid[i] = 1e-7 * static_cast<double>(i);
  Result<std::vector<double>> areal =
      GaussianArealMeanSurface(grid, 6, 5, spacing, 2 * spacing, 1e-3);
  ASSERT_TRUE(areal.ok()) << areal.status().ToString();
  for (double m : *areal) EXPECT_NEAR(m, 1e-7 * 14.5, 1e-18);
}

// Areal: separable product of the profile kernels is the isotropic areal
// Gaussian, so a wave of wavelength lambda_c in any direction transmits 50 %.
TEST(GaussianArealFilterTest, HalfAmplitudeAtCutoffAlongAxesAndDiagonal) {
  const std::size_t w = 260, h = 250;
  const double dx = kCutoff / 40, dy = kCutoff / 40;
  const double margin = 1.6 * kCutoff;
  struct Wave {
    double kx, ky;  // cycles per metre
  };
  const double k = 1 / kCutoff;
  for (const Wave& wave : {Wave{k, 0}, Wave{0, k}, Wave{k / std::sqrt(2.0), k / std::sqrt(2.0)},
                           Wave{0.6 * k, 0.8 * k}}) {
    std::vector<double> z(w * h);
    for (std::size_t r = 0; r < h; ++r) {
      for (std::size_t c = 0; c < w; ++c) {
        z[r * w + c] = 1e-6 * std::sin(2 * kPi * (wave.kx * c * dx + wave.ky * r * dy) + 0.4);
      }
    }
    Result<std::vector<double>> mean = GaussianArealMeanSurface(z, w, h, dx, dy, kCutoff);
    ASSERT_TRUE(mean.ok()) << mean.status().ToString();
    double num = 0, den = 0;
    for (std::size_t r = 0; r < h; ++r) {
      for (std::size_t c = 0; c < w; ++c) {
        if (c * dx < margin || (w - 1 - c) * dx < margin) continue;
        if (r * dy < margin || (h - 1 - r) * dy < margin) continue;
        num += (*mean)[r * w + c] * z[r * w + c];
        den += z[r * w + c] * z[r * w + c];
      }
    }
    EXPECT_NEAR(num / den, 0.5, 1e-6) << "kx=" << wave.kx << " ky=" << wave.ky;
  }
}

TEST(GaussianArealFilterTest, ConstantReproducedIncludingCorners) {
  const std::size_t w = 40, h = 30;
  std::vector<double> z(w * h, 2.5e-6);
  Result<std::vector<double>> mean =
      GaussianArealMeanSurface(z, w, h, kCutoff / 10, kCutoff / 8, kCutoff);
  ASSERT_TRUE(mean.ok());
  for (double m : *mean) EXPECT_NEAR(m, 2.5e-6, 1e-20);
}

TEST(GaussianArealFilterTest, RejectsBadInput) {
  std::vector<double> z(12, 0.0);
  const double s = kCutoff / 10;
  EXPECT_EQ(GaussianArealMeanSurface(z, 5, 2, s, s, kCutoff).status().code(),
            StatusCode::kInvalidArgument);  // 12 != 10
  EXPECT_EQ(GaussianArealMeanSurface(z, 12, 1, s, s, kCutoff).status().code(),
            StatusCode::kInvalidArgument);  // one row
  EXPECT_EQ(GaussianArealMeanSurface(z, 4, 3, s, 0.0, kCutoff).status().code(),
            StatusCode::kInvalidArgument);
  Result<std::vector<double>> coarse = GaussianArealMeanSurface(z, 4, 3, s, kCutoff, kCutoff);
  EXPECT_EQ(coarse.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(coarse.status().message(), HasSubstr("row spacing"));
  z[5] = NAN;
  Result<std::vector<double>> nan = GaussianArealMeanSurface(z, 4, 3, s, s, kCutoff);
  EXPECT_EQ(nan.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(nan.status().message(), HasSubstr("row 1, column 1"));
}

}  // namespace
}  // namespace clawplan
