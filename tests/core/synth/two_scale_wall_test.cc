#include "clawplan/synth/two_scale_wall.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/resample/bicubic.h"
#include "clawplan/resample/regular_grid.h"
#include "clawplan/synth/synthetic_wall.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;

// A claw-scale macro: 41 x 41 nodes every 0.5 mm (20 mm), RMS 1 mm,
// correlation 5 mm, moved to a non-zero origin.
PointPatch ClawScaleMacro() {
  RoughWallOptions o;
  o.nx = 41;
  o.ny = 41;
  o.spacing_m = 0.5e-3;
  o.rms_height_m = 1e-3;
  o.correlation_length_m = 5e-3;
  o.seed = 7;
  PointPatch macro = MakeGaussianRoughWall(o);
  macro.origin = Eigen::Vector3d(0.25, -0.125, 0.5);
  return macro;
}

BicubicInterpolator MacroInterpolator(const PointPatch& macro) {
  std::optional<RegularGrid> grid = DetectRegularGrid(macro, kDefaultGridTolerance);
  EXPECT_TRUE(grid.has_value());
  return BicubicInterpolator(macro, grid.value_or(RegularGrid{}));
}

bool SamePoints(const PointPatch& a, const PointPatch& b) {
  if (a.width != b.width || a.height != b.height || a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (std::bit_cast<std::uint64_t>(a.points[i][k]) !=
          std::bit_cast<std::uint64_t>(b.points[i][k])) {
        return false;
      }
    }
  }
  return a.origin == b.origin;
}

// fine z minus the macro's bicubic height at each node.
std::vector<double> Residual(const PointPatch& fine, const PointPatch& macro) {
  const BicubicInterpolator b = MacroInterpolator(macro);
  std::vector<double> r;
  r.reserve(fine.size());
  for (const Eigen::Vector3d& p : fine.points) {
    double z = 0;
    EXPECT_TRUE(b.Evaluate(p.x(), p.y(), &z));
    r.push_back(p.z() - z);
  }
  return r;
}

double Rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

// A smaller wall for the structural tests: 1.2 mm x 1 mm, two patches.
TwoScaleWallOptions SmallWallOptions() {
  TwoScaleWallOptions o;
  o.size_x_m = 1.2e-3;
  o.size_y_m = 1.0e-3;
  o.claw_scale_stride = 25;  // 100 µm
  o.patch_side_m = 0.3e-3;
  o.patch_centres_m = {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.41e-3, -0.33e-3)};
  return o;
}

TEST(FinePatchTest, LayoutFrameAndHeightIsMacroBicubicPlusTexture) {
  const PointPatch macro = ClawScaleMacro();
  FinePatchOptions o;
  o.x_min_m = -1.0e-3;
  o.x_max_m = 0.6e-3;
  o.y_min_m = 0.2e-3;
  o.y_max_m = 1.0e-3;
  o.texture.seed = 11;
  Result<PointPatch> fine = MakeFinePatch(macro, o);
  ASSERT_TRUE(fine.ok()) << fine.status().ToString();
  ASSERT_EQ(fine->width, 401u);
  ASSERT_EQ(fine->height, 201u);
  ASSERT_TRUE(fine->organized());
  EXPECT_EQ(fine->origin, macro.origin);

  RoughWallOptions t;
  t.nx = 401;
  t.ny = 201;
  t.spacing_m = 4e-6;
  t.rms_height_m = o.texture.rms_height_m;
  t.correlation_length_m = o.texture.correlation_length_m;
  t.seed = 11;
  const PointPatch texture = MakeGaussianRoughWall(t);
  ASSERT_EQ(texture.size(), fine->size());
  const BicubicInterpolator b = MacroInterpolator(macro);
  std::size_t mismatches = 0;
  for (std::size_t j = 0; j < fine->height; ++j) {
    for (std::size_t i = 0; i < fine->width; ++i) {
      const Eigen::Vector3d& p = fine->points[j * fine->width + i];
      ASSERT_EQ(p.x(), o.x_min_m + static_cast<double>(i) * 4e-6);
      ASSERT_EQ(p.y(), o.y_min_m + static_cast<double>(j) * 4e-6);
      double z = 0;
      ASSERT_TRUE(b.Evaluate(p.x(), p.y(), &z));
      if (p.z() != z + texture.points[j * fine->width + i].z()) ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_NEAR(fine->points.back().x(), o.x_max_m, 1e-15);
  EXPECT_NEAR(fine->points.back().y(), o.y_max_m, 1e-15);
}

TEST(FinePatchTest, RotatedPlaneMacroIsReproducedUnderTheTexture) {
  // A plane on a grid rotated by 30 degrees: bicubic reproduces planes, so
  // fine - texture is the plane, in the macro's coordinates.
  PointPatch macro;
  macro.width = 12;
  macro.height = 10;
  macro.origin = Eigen::Vector3d(-3, 4, 1);
  const double c = std::cos(0.5235987755982988), s = std::sin(0.5235987755982988);
  auto plane = [](double x, double y) { return 1e-3 + 0.4 * x - 0.25 * y; };
  for (std::size_t r = 0; r < 10; ++r) {
    for (std::size_t k = 0; k < 12; ++k) {
      const double u = (static_cast<double>(k) - 5.5) * 1e-3,
                   v = (static_cast<double>(r) - 4.5) * 1e-3;
      const double x = c * u - s * v, y = s * u + c * v;
      macro.points.emplace_back(x, y, plane(x, y));
    }
  }
  FinePatchOptions o;  // 0.8 mm square on (0, 0)
  o.texture.rms_height_m = 0;
  Result<PointPatch> fine = MakeFinePatch(macro, o);
  ASSERT_TRUE(fine.ok()) << fine.status().ToString();
  EXPECT_EQ(fine->size(), 201u * 201u);
  double worst = 0;
  for (const Eigen::Vector3d& p : fine->points) {
    worst = std::max(worst, std::abs(p.z() - plane(p.x(), p.y())));
  }
  EXPECT_LT(worst, 1e-15);
}

TEST(FinePatchTest, TextureRmsAfterRemovingTheMacro) {
  const PointPatch macro = ClawScaleMacro();
  FinePatchOptions o;
  o.texture.rms_height_m = 6e-6;
  Result<PointPatch> fine = MakeFinePatch(macro, o);
  ASSERT_TRUE(fine.ok()) << fine.status().ToString();
  const std::vector<double> r = Residual(*fine, macro);
  double mean = 0;
  for (double v : r) mean += v;
  mean /= static_cast<double>(r.size());
  EXPECT_NEAR(Rms(r), 6e-6, 1e-9 * 6e-6);
  EXPECT_LT(std::abs(mean), 1e-12);
}

TEST(FinePatchTest, SameOptionsIdenticalOtherSeedDifferent) {
  const PointPatch macro = ClawScaleMacro();
  FinePatchOptions o;
  Result<PointPatch> a = MakeFinePatch(macro, o);
  Result<PointPatch> b = MakeFinePatch(macro, o);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_TRUE(SamePoints(*a, *b));
  o.texture.seed = 3;
  Result<PointPatch> c = MakeFinePatch(macro, o);
  ASSERT_TRUE(c.ok());
  EXPECT_FALSE(SamePoints(*a, *c));
}

struct ErrorCase {
  const char* name;
  std::function<void(FinePatchOptions&, PointPatch&)> edit;
  const char* expected;  // substring of the message naming the field
};

TEST(FinePatchTest, EveryErrorNamesItsField) {
  const double nan = std::nan("");
  const std::vector<ErrorCase> cases = {
      {"spacing zero", [](auto& o, auto&) { o.spacing_m = 0; },
       "FinePatchOptions.spacing_m must be finite and > 0 (got 0)"},
      {"spacing nan", [&](auto& o, auto&) { o.spacing_m = nan; }, "FinePatchOptions.spacing_m"},
      {"x_min nan", [&](auto& o, auto&) { o.x_min_m = nan; },
       "FinePatchOptions.x_min_m must be finite"},
      {"y_max inf", [](auto& o, auto&) { o.y_max_m = INFINITY; },
       "FinePatchOptions.y_max_m must be finite"},
      {"empty x", [](auto& o, auto&) { o.x_max_m = o.x_min_m; },
       "FinePatchOptions.x_max_m must be >="},
      {"reversed y", [](auto& o, auto&) { o.y_max_m = -1e-3; },
       "FinePatchOptions.y_max_m must be >="},
      {"narrower than a spacing", [](auto& o, auto&) { o.x_max_m = o.x_min_m + 3e-6; },
       "(at least 2 nodes along x)"},
      {"too many points", [](auto& o, auto&) { o.spacing_m = 1e-9; },
       "FinePatchOptions: the rectangle at spacing_m 0.001 µm needs"},
      {"texture rms", [](auto& o, auto&) { o.texture.rms_height_m = -1e-6; },
       "FinePatchOptions.texture.rms_height_m must be finite and >= 0"},
      {"texture correlation nan", [&](auto& o, auto&) { o.texture.correlation_length_m = nan; },
       "FinePatchOptions.texture.correlation_length_m must be finite and >= 0"},
      {"texture correlation too long", [](auto& o, auto&) { o.texture.correlation_length_m = 1; },
       "FinePatchOptions.texture.correlation_length_m is too long"},
      {"macro not organized", [](auto&, auto& m) { m.width = 0; },
       "macro is not a regular grid: the patch is not organized"},
      {"macro irregular", [](auto&, auto& m) { m.points[50].x() += 0.1e-3; },
       "macro is not a regular grid: point "},
      {"macro too small",
       [](auto&, auto& m) {
         m.points.resize(41);
         m.height = 1;
       },
       "macro is not a regular grid: the grid is 41 x 1"},
      {"corner outside", [](auto& o, auto&) { o.x_max_m = 10.5e-3; },
       "FinePatchOptions: corner (x_max_m, y_min_m) = (0.0105, -4e-04) lies outside the macro"},
      {"rectangle outside",
       [](auto& o, auto&) {
         o.y_min_m = -20e-3;
         o.y_max_m = -19e-3;
       },
       "corner (x_min_m, y_min_m)"},
  };
  for (const ErrorCase& c : cases) {
    SCOPED_TRACE(c.name);
    FinePatchOptions o;
    PointPatch macro = ClawScaleMacro();
    c.edit(o, macro);
    Result<PointPatch> fine = MakeFinePatch(macro, o);
    ASSERT_FALSE(fine.ok());
    EXPECT_EQ(fine.status().code(), StatusCode::kInvalidArgument);
    EXPECT_THAT(fine.status().message(), HasSubstr(c.expected));
  }
  // The unedited case is valid, so each case above fails for its own reason.
  EXPECT_TRUE(MakeFinePatch(ClawScaleMacro(), FinePatchOptions{}).ok());
}

TEST(TwoScaleWallTest, DefaultsSameOptionsGiveIdenticalPoints) {
  const TwoScaleWallOptions o;
  const auto t0 = std::chrono::steady_clock::now();
  Result<TwoScaleWall> a = MakeTwoScaleWall(o);
  const auto t1 = std::chrono::steady_clock::now();
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  std::printf("MakeTwoScaleWall defaults: %zu fine points (%zu x %zu) in %.3f s\n", a->fine.size(),
              a->fine.width, a->fine.height, std::chrono::duration<double>(t1 - t0).count());
  EXPECT_EQ(a->fine.width, 1001u);
  EXPECT_EQ(a->fine.height, 1001u);
  EXPECT_EQ(a->claw_scale.width, 21u);
  EXPECT_EQ(a->claw_scale.height, 21u);
  EXPECT_EQ(a->macro.width, 81u);
  Result<TwoScaleWall> b = MakeTwoScaleWall(o);
  ASSERT_TRUE(b.ok());
  EXPECT_TRUE(SamePoints(a->macro, b->macro));
  EXPECT_TRUE(SamePoints(a->fine, b->fine));
  EXPECT_TRUE(SamePoints(a->claw_scale, b->claw_scale));
  EXPECT_EQ(a->macro_slope_rms_x, b->macro_slope_rms_x);
  EXPECT_EQ(a->macro_slope_rms_y, b->macro_slope_rms_y);
  std::printf("macro slope RMS dz/dx %.4f, dz/dy %.4f, nominal %.4f\n", a->macro_slope_rms_x,
              a->macro_slope_rms_y, a->macro_slope_rms_nominal);
}

TEST(TwoScaleWallTest, SeedsChangeTheirScaleOnly) {
  TwoScaleWallOptions o = SmallWallOptions();
  Result<TwoScaleWall> a = MakeTwoScaleWall(o);
  o.texture.seed = 99;
  Result<TwoScaleWall> b = MakeTwoScaleWall(o);
  o.macro_seed = 98;
  Result<TwoScaleWall> c = MakeTwoScaleWall(o);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_TRUE(SamePoints(a->macro, b->macro));
  EXPECT_FALSE(SamePoints(a->fine, b->fine));
  EXPECT_FALSE(SamePoints(b->macro, c->macro));
}

TEST(TwoScaleWallTest, FineIsMakeFinePatchOfItsMacro) {
  const TwoScaleWallOptions o = SmallWallOptions();
  Result<TwoScaleWall> wall = MakeTwoScaleWall(o);
  ASSERT_TRUE(wall.ok()) << wall.status().ToString();
  EXPECT_EQ(wall->fine.width, 301u);
  EXPECT_EQ(wall->fine.height, 251u);
  FinePatchOptions f;
  f.x_min_m = wall->fine.points.front().x();
  f.y_min_m = wall->fine.points.front().y();
  f.x_max_m = wall->fine.points.back().x();
  f.y_max_m = wall->fine.points.back().y();
  EXPECT_EQ(f.x_min_m, -0.6e-3);
  EXPECT_EQ(f.y_min_m, -0.5e-3);
  f.spacing_m = o.fine_spacing_m;
  f.texture = o.texture;
  Result<PointPatch> fine = MakeFinePatch(wall->macro, f);
  ASSERT_TRUE(fine.ok()) << fine.status().ToString();
  EXPECT_TRUE(SamePoints(*fine, wall->fine));
}

TEST(TwoScaleWallTest, ClawScaleNodesAreFineNodes) {
  const TwoScaleWallOptions o = SmallWallOptions();
  Result<TwoScaleWall> wall = MakeTwoScaleWall(o);
  ASSERT_TRUE(wall.ok()) << wall.status().ToString();
  const PointPatch& cs = wall->claw_scale;
  ASSERT_EQ(cs.width, 13u);   // fine columns 0, 25, ..., 300
  ASSERT_EQ(cs.height, 11u);  // fine rows 0, 25, ..., 250
  ASSERT_TRUE(cs.organized());
  EXPECT_EQ(cs.origin, wall->fine.origin);
  for (std::size_t b = 0; b < cs.height; ++b) {
    for (std::size_t a = 0; a < cs.width; ++a) {
      ASSERT_EQ(cs.points[b * cs.width + a], wall->fine.points[25 * b * wall->fine.width + 25 * a]);
    }
  }
  EXPECT_TRUE(DetectRegularGrid(cs, kDefaultGridTolerance).has_value());
}

TEST(TwoScaleWallTest, PatchesAreExactSubsetsOfFine) {
  const TwoScaleWallOptions o = SmallWallOptions();
  Result<TwoScaleWall> wall = MakeTwoScaleWall(o);
  ASSERT_TRUE(wall.ok()) << wall.status().ToString();
  ASSERT_EQ(wall->patches.size(), 2u);
  const PointPatch& fine = wall->fine;
  for (std::size_t n = 0; n < 2; ++n) {
    SCOPED_TRACE(n);
    const FineCrop& crop = wall->patches[n];
    const PointPatch& p = crop.patch;
    ASSERT_TRUE(p.organized());
    EXPECT_GE(p.width, 75u);
    EXPECT_LE(p.width, 76u);
    EXPECT_GE(p.height, 75u);
    const Eigen::Vector2d c = o.patch_centres_m[n];
    const double h = 0.5 * o.patch_side_m;
    for (std::size_t j = 0; j < p.height; ++j) {
      for (std::size_t i = 0; i < p.width; ++i) {
        const Eigen::Vector3d& q = p.points[j * p.width + i];
        ASSERT_EQ(q, fine.points[(crop.first_row + j) * fine.width + crop.first_col + i]);
        ASSERT_LE(std::abs(q.x() - c.x()), h + 1e-12);
        ASSERT_LE(std::abs(q.y() - c.y()), h + 1e-12);
      }
    }
    // Maximal: the fine nodes just outside the crop are outside the square.
    EXPECT_GT(std::abs(fine.points[crop.first_col - 1].x() - c.x()), h);
    EXPECT_GT(std::abs(fine.points[crop.first_col + p.width].x() - c.x()), h);
    EXPECT_GT(std::abs(fine.points[(crop.first_row - 1) * fine.width].y() - c.y()), h);
    EXPECT_GT(std::abs(fine.points[(crop.first_row + p.height) * fine.width].y() - c.y()), h);
  }
}

TEST(TwoScaleWallTest, TextureRmsAfterRemovingTheMacro) {
  TwoScaleWallOptions o = SmallWallOptions();
  o.texture.rms_height_m = 8e-6;
  Result<TwoScaleWall> wall = MakeTwoScaleWall(o);
  ASSERT_TRUE(wall.ok()) << wall.status().ToString();
  EXPECT_NEAR(Rms(Residual(wall->fine, wall->macro)), 8e-6, 1e-9 * 8e-6);
  // The macro dominates the heights: RMS 0.1 mm against 8 µm.
  std::vector<double> z;
  for (const Eigen::Vector3d& p : wall->fine.points) z.push_back(p.z());
  EXPECT_GT(Rms(z), 5 * 8e-6);
}

TEST(TwoScaleWallTest, ReportedSlopeRmsIsTheMacroSurfaceSlope) {
  const TwoScaleWallOptions o = SmallWallOptions();
  Result<TwoScaleWall> wall = MakeTwoScaleWall(o);
  ASSERT_TRUE(wall.ok()) << wall.status().ToString();
  // Recompute from the macro alone at the fine nodes.
  const PointPatch& f = wall->fine;
  const std::vector<double> r = Residual(f, wall->macro);
  std::vector<double> bz(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) bz[k] = f.points[k].z() - r[k];
  double sx = 0, sy = 0;
  std::size_t nx = 0, ny = 0;
  for (std::size_t j = 0; j < f.height; ++j) {
    for (std::size_t i = 0; i < f.width; ++i) {
      const std::size_t k = j * f.width + i;
      if (i + 1 < f.width) {
        const double s = (bz[k + 1] - bz[k]) / (f.points[k + 1].x() - f.points[k].x());
        sx += s * s;
        ++nx;
      }
      if (j + 1 < f.height) {
        const double s = (bz[k + f.width] - bz[k]) / (f.points[k + f.width].y() - f.points[k].y());
        sy += s * s;
        ++ny;
      }
    }
  }
  EXPECT_NEAR(wall->macro_slope_rms_x, std::sqrt(sx / nx), 1e-9);
  EXPECT_NEAR(wall->macro_slope_rms_y, std::sqrt(sy / ny), 1e-9);
  EXPECT_DOUBLE_EQ(wall->macro_slope_rms_nominal, std::sqrt(2.0) * 0.1e-3 / 0.5e-3);
}

TEST(TwoScaleWallTest, SlopeRmsNearTheRequest) {
  // The slope statistics without the fine grid's cost: a coarse fine grid
  // (20 µm) over the default 4 mm region, several macro seeds.
  TwoScaleWallOptions o;
  o.fine_spacing_m = 20e-6;
  o.claw_scale_stride = 10;
  double mean = 0;
  const int seeds = 8;
  for (int seed = 1; seed <= seeds; ++seed) {
    o.macro_seed = static_cast<std::uint64_t>(seed);
    Result<TwoScaleWall> wall = MakeTwoScaleWall(o);
    ASSERT_TRUE(wall.ok()) << wall.status().ToString();
    const double nominal = wall->macro_slope_rms_nominal;
    std::printf("macro seed %d: slope RMS dz/dx %.4f, dz/dy %.4f, nominal %.4f\n", seed,
                wall->macro_slope_rms_x, wall->macro_slope_rms_y, nominal);
    // 40 seeds gave 0.89 .. 1.30 times the nominal value (header).
    EXPECT_NEAR(wall->macro_slope_rms_x, nominal, 0.35 * nominal);
    EXPECT_NEAR(wall->macro_slope_rms_y, nominal, 0.35 * nominal);
    mean += 0.5 * (wall->macro_slope_rms_x + wall->macro_slope_rms_y) / seeds;
    if (seed == 1) {
      // Most slopes along x within +-30 degrees (tan 30 = 0.577).
      const PointPatch& f = wall->fine;
      const std::vector<double> r = Residual(f, wall->macro);
      std::size_t within = 0, pairs = 0;
      for (std::size_t k = 0; k + 1 < f.size(); ++k) {
        if ((k + 1) % f.width == 0) continue;
        const double dz = (f.points[k + 1].z() - r[k + 1]) - (f.points[k].z() - r[k]);
        within += std::abs(dz / (f.points[k + 1].x() - f.points[k].x())) <= 0.5773502691896258;
        ++pairs;
      }
      std::printf("macro seed 1: %.1f %% of the dz/dx within +-30 degrees\n",
                  100.0 * within / pairs);
      EXPECT_GT(within, 0.9 * pairs);
      EXPECT_LT(within, 0.99 * pairs);
    }
  }
  // On average a little above the nominal value (plane removal, exact RMS).
  const double nominal = std::sqrt(2.0) * 0.1e-3 / 0.5e-3;
  EXPECT_GE(mean, nominal);
  EXPECT_LE(mean, 1.2 * nominal);
  // Twice the correlation length halves the slopes.
  o.macro_seed = 1;
  o.macro_correlation_length_m = 1e-3;
  o.size_x_m = o.size_y_m = 8e-3;
  o.fine_spacing_m = 40e-6;
  Result<TwoScaleWall> wall = MakeTwoScaleWall(o);
  ASSERT_TRUE(wall.ok()) << wall.status().ToString();
  EXPECT_NEAR(wall->macro_slope_rms_x, 0.5 * mean, 0.25 * 0.5 * mean);
}

struct WallErrorCase {
  const char* name;
  std::function<void(TwoScaleWallOptions&)> edit;
  const char* expected;
};

TEST(TwoScaleWallTest, EveryErrorNamesItsField) {
  const double nan = std::nan("");
  const std::vector<WallErrorCase> cases = {
      {"size_x zero", [](auto& o) { o.size_x_m = 0; },
       "TwoScaleWallOptions.size_x_m must be finite and > 0 (got 0)"},
      {"size_y inf", [](auto& o) { o.size_y_m = INFINITY; }, "TwoScaleWallOptions.size_y_m"},
      {"macro spacing", [](auto& o) { o.macro_spacing_m = -1; },
       "TwoScaleWallOptions.macro_spacing_m must be finite and > 0"},
      {"macro rms", [&](auto& o) { o.macro_rms_height_m = nan; },
       "TwoScaleWallOptions.macro_rms_height_m must be finite and >= 0"},
      {"macro correlation", [](auto& o) { o.macro_correlation_length_m = -1; },
       "TwoScaleWallOptions.macro_correlation_length_m must be finite and >= 0"},
      {"macro grid too large", [](auto& o) { o.macro_spacing_m = 1e-8; },
       "TwoScaleWallOptions.macro_spacing_m 0.01 µm: the macro grid needs"},
      {"macro correlation too long", [](auto& o) { o.macro_correlation_length_m = 10; },
       "TwoScaleWallOptions.macro_correlation_length_m is too long"},
      {"fine spacing", [](auto& o) { o.fine_spacing_m = 0; },
       "TwoScaleWallOptions.fine_spacing_m must be finite and > 0"},
      {"fine spacing above the size", [](auto& o) { o.fine_spacing_m = 5e-3; },
       "TwoScaleWallOptions.fine_spacing_m must be at most size_x_m and size_y_m"},
      {"fine grid too large", [](auto& o) { o.fine_spacing_m = 1e-7; },
       "TwoScaleWallOptions.fine_spacing_m 0.1 µm: the fine grid needs"},
      {"texture rms", [](auto& o) { o.texture.rms_height_m = -7e-6; },
       "TwoScaleWallOptions.texture.rms_height_m must be finite and >= 0"},
      {"texture correlation too long", [](auto& o) { o.texture.correlation_length_m = 0.1; },
       "TwoScaleWallOptions.texture.correlation_length_m is too long"},
      {"stride zero", [](auto& o) { o.claw_scale_stride = 0; },
       "TwoScaleWallOptions.claw_scale_stride must be in [1, 1000]"},
      {"stride too long", [](auto& o) { o.claw_scale_stride = 1001; },
       "TwoScaleWallOptions.claw_scale_stride must be in [1, 1000]"},
      {"patch side", [](auto& o) { o.patch_side_m = 0; },
       "TwoScaleWallOptions.patch_side_m must be finite and > 0"},
      {"patch centre nan",
       [&](auto& o) {
         o.patch_centres_m = {Eigen::Vector2d(0, 0), Eigen::Vector2d(nan, 0)};
       },
       "TwoScaleWallOptions.patch_centres_m[1] must be finite"},
      {"patch outside", [](auto& o) { o.patch_centres_m = {Eigen::Vector2d(1.7e-3, 0)}; },
       "TwoScaleWallOptions.patch_centres_m[0] = (0.0017, 0): the square of side patch_side_m "
       "800 µm reaches outside the fine grid"},
      {"patch too small",
       [](auto& o) {
         o.patch_side_m = 3e-6;
         o.patch_centres_m = {Eigen::Vector2d(1e-6, 1e-6)};
       },
       "TwoScaleWallOptions.patch_centres_m[0] = (1e-06, 1e-06): the square of side "
       "patch_side_m 3 µm holds 1 x 1 fine nodes"},
  };
  for (const WallErrorCase& c : cases) {
    SCOPED_TRACE(c.name);
    TwoScaleWallOptions o;
    o.patch_centres_m = {Eigen::Vector2d(0, 0)};
    c.edit(o);
    const Status st = ValidateTwoScaleWallOptions(o);
    EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
    EXPECT_THAT(st.message(), HasSubstr(c.expected));
    if (std::string(c.name) == "size_x zero" || std::string(c.name) == "patch outside") {
      // MakeTwoScaleWall returns the same error.
      Result<TwoScaleWall> wall = MakeTwoScaleWall(o);
      ASSERT_FALSE(wall.ok());
      EXPECT_EQ(wall.status().message(), st.message());
    }
  }
  TwoScaleWallOptions valid;
  valid.patch_centres_m = {Eigen::Vector2d(0, 0)};
  EXPECT_TRUE(ValidateTwoScaleWallOptions(valid).ok());
}

}  // namespace
}  // namespace clawplan
