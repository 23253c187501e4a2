#include "clawplan/multiscale/catch_model.h"

#include <cmath>
#include <random>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/claw/hook_sweep.h"
#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/synth/synthetic_wall.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;

constexpr double kR = 10e-6;
constexpr double kTol = 10e-6;
constexpr double kThetaMin = 40 * 3.141592653589793 / 180;
constexpr double kCell = 8e-6;

// A 0.6 mm texture patch (4 µm, RMS 7 µm, correlation 30 µm) on a flat
// macro surface, with its contacts, footprint and a flat claw-scale field.
struct TexturePatch {
  PointPatch wall;
  ContactSet contacts;
  OccupancyGrid occupancy;
  SlopeField flat;

  explicit TexturePatch(std::uint64_t seed, std::size_t n = 150) {
    RoughWallOptions o;
    o.nx = o.ny = n;
    o.spacing_m = 4e-6;
    o.rms_height_m = 7e-6;
    o.correlation_length_m = 30e-6;
    o.seed = seed;
    wall = MakeGaussianRoughWall(o);
    DiscriminatorOptions d;
    d.hook_radius_m = kR;
    d.theta_min_rad = kThetaMin;
    d.occupancy_cell_m = kCell;
    contacts = *FindContacts(wall.points, d);
    occupancy = *OccupancyGrid::Build(wall.points, kCell);
    PlaneWallOptions p;
    p.nx = p.ny = 20;
    p.spacing_m = 100e-6;
    flat = *SlopeField::Build(MakePlaneWall(p).points);
  }
  FinePatchSample Sample() const { return {"texture", wall.points, &contacts, &occupancy}; }
};

CatchModelOptions Options() {
  CatchModelOptions o;
  o.hook_tip_radius_m = kR;
  o.theta_min_rad = kThetaMin;
  o.lateral_tolerance_m = kTol;
  o.num_threads = 2;
  return o;
}

// On the patch it was measured on, the model's P(catch within L) matches
// the share of exact hook sweeps (hook_sweep.h) that catch, from random
// start points whose whole path the patch observes.
TEST(CatchModel, PredictsTheExactSweepsOfItsOwnPatchOnAFlatWall) {
  const TexturePatch tp(11);
  const std::vector<FinePatchSample> samples = {tp.Sample()};
  const std::vector<Eigen::Vector2d> drags = {{0, -1}, {1, 0}};
  Result<CatchModel> model = CatchModel::Build(samples, tp.flat, drags, Options());
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  std::mt19937_64 rng(5);
  for (std::size_t k = 0; k < drags.size(); ++k) {
    const HazardEstimate h = model->Hazard(k, 0.0);
    ASSERT_GT(h.rate_per_m, 0);
    EXPECT_LE(h.low_per_m, h.rate_per_m);
    EXPECT_GE(h.high_per_m, h.rate_per_m);
    EXPECT_FALSE(h.extrapolated);
    const double travel = std::min(1 / h.rate_per_m, 200e-6);
    const DirectionResult g = EvaluateGrasp(tp.contacts, tp.wall.size(),
                                            Eigen::Vector3d(drags[k].x(), drags[k].y(), 0),
                                            kThetaMin);
    const HookSweepIndex index(g, drags[k], kTol);
    const double edge = 300e-6 - (kTol + 2 * kR);
    std::uniform_real_distribution<double> u(-edge, edge);
    int caught = 0, hooks = 0;
    while (hooks < 4000) {
      const Eigen::Vector2d rest(u(rng), u(rng));
      const Eigen::Vector2d end = rest + travel * drags[k];
      if (std::fabs(end.x()) > edge || std::fabs(end.y()) > edge) continue;
      ++hooks;
      if (index.Sweep(rest, travel, kTol).caught) ++caught;
    }
    const double observed = static_cast<double>(caught) / hooks;
    const double predicted = 1 - std::exp(-h.rate_per_m * travel);
    EXPECT_NEAR(observed, predicted, 0.06) << "direction " << k << " rate " << h.rate_per_m;
  }
}

TEST(CatchModel, CatchesMoreWhereTheWallRisesAlongTheDrag) {
  const TexturePatch tp(12);
  const std::vector<FinePatchSample> samples = {tp.Sample()};
  const std::vector<Eigen::Vector2d> drags = {{0, -1}};
  Result<CatchModel> model = CatchModel::Build(samples, tp.flat, drags, Options());
  ASSERT_TRUE(model.ok());
  const double deg = 3.141592653589793 / 180;
  const double down = model->Hazard(0, -30 * deg).rate_per_m;
  const double flat = model->Hazard(0, 0).rate_per_m;
  const double up = model->Hazard(0, 30 * deg).rate_per_m;
  EXPECT_LT(down, flat);
  EXPECT_LT(flat, up);
  // Risen by 50 degrees, every upward face is graspable at theta_min 40.
  EXPECT_GT(model->Hazard(0, 50 * deg).rate_per_m, 3 * flat);
  EXPECT_TRUE(model->Hazard(0, 70 * deg).extrapolated);
  // Interpolation between bins.
  const double a = model->Hazard(0, 0).rate_per_m, b = model->Hazard(0, 2.5 * deg).rate_per_m;
  EXPECT_NEAR(model->Hazard(0, 1.25 * deg).rate_per_m, 0.5 * (a + b), 1e-9 * (a + b));
}

TEST(CatchModel, NeighbouringLanesAreCorrelatedAndTheSampleSizeSaysSo) {
  const TexturePatch tp(13);
  const std::vector<FinePatchSample> samples = {tp.Sample()};
  const std::vector<Eigen::Vector2d> drags = {{0, -1}};
  Result<CatchModel> model = CatchModel::Build(samples, tp.flat, drags, Options());
  ASSERT_TRUE(model.ok());
  const CatchDirectionSummary& s = model->direction_summary(0);
  EXPECT_GT(s.lanes, 20u);
  EXPECT_GE(s.reference_catches, 20u);
  EXPECT_GT(s.lane_correlation[0], 0.1);  // lanes 20 µm apart, texture correlation 30 µm
  EXPECT_LT(s.lane_correlation[kCorrelationLags - 1], s.lane_correlation[0]);
  EXPECT_GT(s.tau, 1.2);
  EXPECT_NEAR(s.effective_sample_size, s.reference_catches / s.tau, 1e-9);
  EXPECT_EQ(model->LateralCorrelation(0, 0), 1);
  EXPECT_NEAR(model->LateralCorrelation(0, 2 * kTol), s.lane_correlation[0], 1e-12);
  EXPECT_EQ(model->LateralCorrelation(0, 1e-3), 0);
  EXPECT_GT(model->summary().min_effective_sample_size, 0);
}

TEST(CatchModel, RejectsBadInputNamingIt) {
  const TexturePatch tp(14, 40);
  const std::vector<Eigen::Vector2d> drags = {{0, -1}};
  std::vector<FinePatchSample> none;
  EXPECT_THAT(CatchModel::Build(none, tp.flat, drags, Options()).status().message(),
              HasSubstr("at least one fine patch"));
  std::vector<FinePatchSample> samples = {tp.Sample()};
  std::vector<Eigen::Vector2d> bad = {{0, 0}};
  EXPECT_THAT(CatchModel::Build(samples, tp.flat, bad, Options()).status().message(),
              HasSubstr("drag direction 0"));
  CatchModelOptions o = Options();
  o.lateral_tolerance_m = 0;
  EXPECT_THAT(CatchModel::Build(samples, tp.flat, drags, o).status().message(),
              HasSubstr("lateral_tolerance_m"));
  o = Options();
  o.slope_step_rad = 0;
  EXPECT_THAT(CatchModel::Build(samples, tp.flat, drags, o).status().message(),
              HasSubstr("slope_step_rad"));
  samples[0].contacts = nullptr;
  EXPECT_THAT(CatchModel::Build(samples, tp.flat, drags, Options()).status().message(),
              HasSubstr("texture: points, contacts"));
  // A band wider than the patch: no observed lane.
  samples = {tp.Sample()};
  o = Options();
  o.lateral_tolerance_m = 100e-6;
  Result<CatchModel> narrow = CatchModel::Build(samples, tp.flat, drags, o);
  EXPECT_EQ(narrow.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(narrow.status().message(), HasSubstr("texture: no lane"));
}

}  // namespace
}  // namespace clawplan
