// Benchmarks of the claw-pose planner beside the discrimination it builds on
// (Google Benchmark; not part of the test run):
//   cmake --build build --target pose_planner_bench
//   ./build/tests/bench/pose_planner_bench --benchmark_counters_tabular=true
// Walls: the discriminator benchmark's reference walls (4 µm grid, RMS and
// correlation length 30 µm). The claw is scaled to the patch: arms a fifth
// of the side, stroke a tenth, 3 hooks 24 µm apart per secondary claw,
// 10 µm tips, the paper's force, mass and theta_min.
#include <map>

#include <benchmark/benchmark.h>

#include "clawplan/claw/pose_planner.h"
#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/synth/synthetic_wall.h"
#include "clawplan/units.h"

namespace clawplan {
namespace {

const PointPatch& Wall(std::size_t side) {
  static std::map<std::size_t, PointPatch> cache;
  auto it = cache.find(side);
  if (it == cache.end()) {
    RoughWallOptions o;
    o.nx = o.ny = side;
    o.seed = 2020;
    it = cache.emplace(side, MakeGaussianRoughWall(o)).first;
  }
  return it->second;
}

ClawModel ScaledClaw(std::size_t side) {
  const double length = static_cast<double>(side) * 4e-6;
  ClawModel claw;
  claw.stroke_m = length / 10;
  for (SecondaryClawModel& arm : claw.claws) {
    arm.arm_offset_m = arm.arm_offset_m.normalized() * (length / 5);
    arm.hook_count = 3;
    arm.hook_spacing_m = 24e-6;
  }
  return claw;
}

// Discrimination as the planner needs it: contacts once, four directions.
void BM_Discriminate(benchmark::State& state) {
  const PointPatch& wall = Wall(static_cast<std::size_t>(state.range(0)));
  DiscriminatorOptions options;
  options.drag_directions = ClawDragDirections();
  for (auto _ : state) {
    Result<DiscriminatorResult> r = Discriminate(wall.points, options);
    if (!r.ok()) state.SkipWithError(r.status().ToString().c_str());
  }
  state.counters["points"] = static_cast<double>(wall.size());
}

// Planning on contacts found beforehand (outside the timing); args: side,
// yaw half-range in degrees (0 = yaw 0 only; else 5° steps).
void BM_Plan(benchmark::State& state) {
  const std::size_t side = static_cast<std::size_t>(state.range(0));
  const PointPatch& wall = Wall(side);
  const ClawModel claw = ScaledClaw(side);
  DiscriminatorOptions d;
  d.hook_radius_m = claw.hook_tip_radius_m;
  Result<ContactSet> contacts = FindContacts(wall.points, d);
  if (!contacts.ok()) {
    state.SkipWithError(contacts.status().ToString().c_str());
    return;
  }
  PosePlannerOptions options;
  const double half = DegToRad(static_cast<double>(state.range(1)));
  options.yaw_min_rad = -half;
  options.yaw_max_rad = half;
  std::size_t poses = 0, feasible = 0;
  for (auto _ : state) {
    Result<PosePlan> plan = PlanClawPosesWithContacts(wall.points, *contacts, claw, options);
    if (!plan.ok()) {
      state.SkipWithError(plan.status().ToString().c_str());
      return;
    }
    poses = plan->summary.poses_searched;
    feasible = plan->summary.feasible_poses;
  }
  state.counters["points"] = static_cast<double>(wall.size());
  state.counters["poses_searched"] = static_cast<double>(poses);
  state.counters["feasible"] = static_cast<double>(feasible);
}

BENCHMARK(BM_Discriminate)
    ->Arg(100)
    ->Arg(316)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK(BM_Plan)
    ->Args({100, 0})
    ->Args({100, 30})
    ->Args({316, 0})
    ->Args({316, 30})
    ->Args({1000, 0})
    ->Args({1000, 30})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace clawplan

BENCHMARK_MAIN();
