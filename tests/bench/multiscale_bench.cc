// The multi-scale planner at the paper's scale (issue 12's targets), Google
// Benchmark (not part of the test run):
//   cmake --build build --target multiscale_bench
//   ./build/tests/bench/multiscale_bench --benchmark_counters_tabular=true
// Scene: the paper's default claw (every ClawModel default, unscaled) on a
// 150 x 150 mm claw-scale scan at 0.5 mm (90,000 points, RMS 1 mm,
// correlation 5 mm), with one 2 x 2 mm fine patch at 4 µm (251,001 points,
// texture RMS 7 µm, correlation 30 µm) under the upper arm, or four (one
// under each arm); yaws -30..30 degrees in 5. Each iteration is a whole
// PlanClawPoses(PlanningScene): the claw-scale scan's contacts, the fine
// patches' discrimination, the catch model, every pose. Targets: <= 5 s
// with one patch, <= 8 s with four, peak memory <= 1 GB (peak_rss_mb is
// the process's high-water mark, VmHWM).
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "clawplan/claw/pose_planner.h"
#include "clawplan/synth/synthetic_wall.h"
#include "clawplan/synth/two_scale_wall.h"

namespace clawplan {
namespace {

constexpr double kDeg = 3.141592653589793 / 180;

const PointPatch& ClawScale() {
  static const PointPatch wall = [] {
    RoughWallOptions o;
    o.nx = o.ny = 300;
    o.spacing_m = 0.5e-3;
    o.rms_height_m = 1e-3;
    o.correlation_length_m = 5e-3;
    return MakeGaussianRoughWall(o);
  }();
  return wall;
}

// Fine patches under the arms of a claw centred on (0, 0) at yaw 0.
const std::vector<PointPatch>& FinePatches(int count) {
  static std::vector<PointPatch> patches = [] {
    std::vector<PointPatch> out;
    const double arm = 40e-3;
    const Eigen::Vector2d centres[4] = {{0, arm}, {0, -arm}, {-arm, 0}, {arm, 0}};
    for (int k = 0; k < 4; ++k) {
      FinePatchOptions o;
      o.x_min_m = centres[k].x() - 1e-3;
      o.x_max_m = centres[k].x() + 1e-3;
      o.y_min_m = centres[k].y() - 1e-3;
      o.y_max_m = centres[k].y() + 1e-3;
      o.texture.seed = 10 + static_cast<std::uint64_t>(k);
      out.push_back(*MakeFinePatch(ClawScale(), o));
    }
    return out;
  }();
  static std::vector<PointPatch> one(patches.begin(), patches.begin() + 1);
  return count == 1 ? one : patches;
}

double PeakRssMb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024;
  }
  return 0;
}

void BM_PaperClawMultiScale(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  PlanningScene scene;
  scene.claw_scale = ClawScale().points;
  const std::vector<PointPatch>& patches = FinePatches(count);
  std::size_t fine_points = 0;
  for (std::size_t k = 0; k < patches.size(); ++k) {
    scene.fine_patches.push_back({"arm " + std::to_string(k), patches[k].points});
    fine_points += patches[k].size();
  }
  PosePlannerOptions o;
  o.yaw_min_rad = -30 * kDeg;
  o.yaw_max_rad = 30 * kDeg;
  o.yaw_step_rad = 5 * kDeg;
  PosePlan plan;
  for (auto _ : state) {
    Result<PosePlan> r = PlanClawPoses(scene, ClawModel(), o);
    if (!r.ok()) {
      state.SkipWithError(r.status().ToString().c_str());
      return;
    }
    plan = std::move(*r);
  }
  const PosePlannerSummary& s = plan.summary;
  state.counters["fine_patches"] = static_cast<double>(count);
  state.counters["fine_points"] = static_cast<double>(fine_points);
  state.counters["poses_evaluated"] = static_cast<double>(s.poses_evaluated);
  state.counters["feasible"] = static_cast<double>(s.feasible_poses);
  state.counters["best_p_feasible"] = plan.poses.empty() ? 0 : plan.poses[0].feasible_probability;
  state.counters["fine_patches_s"] = s.fine_patches_s;
  state.counters["catch_model_s"] = s.catch_model_s;
  state.counters["sweep_s"] = s.sweep_s;
  state.counters["min_ess"] = s.catch_model.min_effective_sample_size;
  state.counters["peak_rss_mb"] = PeakRssMb();
}
BENCHMARK(BM_PaperClawMultiScale)->Arg(1)->Arg(4)->Unit(benchmark::kSecond)->Iterations(2);

}  // namespace
}  // namespace clawplan

BENCHMARK_MAIN();
