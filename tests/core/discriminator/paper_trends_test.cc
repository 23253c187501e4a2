// The paper's trends (Section 4) on its kind of patch: about 1,200 points
// at 4 µm spacing. Averaged over seeded rough patches, a larger hook tip
// (20 µm vs 10 µm) and a stricter minimum graspable angle (50° vs 40°)
// both leave fewer graspable points. Single patches may buck the trend;
// they are printed, not failed.
#include <cstdio>

#include <gtest/gtest.h>

#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/synth/synthetic_wall.h"
#include "clawplan/units.h"

namespace clawplan {
namespace {

std::size_t GraspablePoints(const PointPatch& wall, double r, double theta_min_deg) {
  DiscriminatorOptions options;
  options.hook_radius_m = r;
  options.theta_min_rad = DegToRad(theta_min_deg);
  Result<DiscriminatorResult> result = Discriminate(wall.points, options);
  EXPECT_TRUE(result.ok()) << result.status().ToString();
  return result.ok() ? result->directions[0].graspable_points.size() : 0;
}

TEST(PaperTrends, FewerGraspablePointsForLargerHooksAndStricterAngles) {
  constexpr int kPatches = 12;
  double sum_r10 = 0, sum_r20 = 0, sum_t40 = 0, sum_t50 = 0;
  for (int seed = 1; seed <= kPatches; ++seed) {
    RoughWallOptions o;
    o.nx = o.ny = 36;  // 1,296 points, within the paper's 1,176-1,436
    o.spacing_m = 4e-6;
    o.rms_height_m = 30e-6;
    o.correlation_length_m = 30e-6;
    o.seed = static_cast<std::uint64_t>(seed);
    const PointPatch wall = MakeGaussianRoughWall(o);
    const std::size_t r10 = GraspablePoints(wall, 10e-6, 40);
    const std::size_t r20 = GraspablePoints(wall, 20e-6, 40);
    const std::size_t t50 = GraspablePoints(wall, 10e-6, 50);
    sum_r10 += r10;
    sum_r20 += r20;
    sum_t40 += r10;
    sum_t50 += t50;
    if (r20 >= r10 || t50 > r10) {
      std::printf("patch seed %d bucks a trend: r=10um %zu, r=20um %zu, theta_min=50 %zu\n", seed,
                  r10, r20, t50);
    }
    // theta_min only removes contacts: never more points at 50° than 40°.
    EXPECT_LE(t50, r10) << "seed " << seed;
  }
  std::printf(
      "mean graspable points over %d patches: r=10um %.1f, r=20um %.1f; "
      "theta_min=40 %.1f, theta_min=50 %.1f\n",
      kPatches, sum_r10 / kPatches, sum_r20 / kPatches, sum_t40 / kPatches, sum_t50 / kPatches);
  EXPECT_LT(sum_r20, sum_r10);
  EXPECT_LT(sum_t50, sum_t40);
  EXPECT_GT(sum_t50, 0);  // not vacuous
}

}  // namespace
}  // namespace clawplan
