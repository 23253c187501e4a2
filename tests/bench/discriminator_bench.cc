// Benchmarks of the 3D discriminator (Google Benchmark). Not part of the
// test run. Build and run:
//   cmake --build build --target discriminator_bench
//   ./build/tests/bench/discriminator_bench --benchmark_counters_tabular=true
// Reference workload: gridded Gaussian rough wall, spacing 4 µm,
// RMS height 30 µm, correlation length 30 µm, r = 10 µm, theta_min = 40°,
// d = (0, -1, 0), boundary rule on.
#include <sys/resource.h>

#include <cmath>
#include <map>

#include <benchmark/benchmark.h>

#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/synth/synthetic_wall.h"
#include "clawplan/tiling/tiled_discriminator.h"
#include "oracle/brute_force_discriminator.h"

namespace clawplan {
namespace {

// Reference wall with side x side points, generated once per size.
const PointPatch& ReferenceWall(std::size_t side) {
  static std::map<std::size_t, PointPatch> cache;
  auto it = cache.find(side);
  if (it == cache.end()) {
    RoughWallOptions o;
    o.nx = o.ny = side;
    o.spacing_m = 4e-6;
    o.rms_height_m = 30e-6;
    o.correlation_length_m = 30e-6;
    o.seed = 2020;
    it = cache.emplace(side, MakeGaussianRoughWall(o)).first;
  }
  return it->second;
}

double PeakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

void Report(benchmark::State& state, std::size_t points, const DiscriminatorResult& r) {
  state.counters["points"] = static_cast<double>(points);
  // Seconds per point per run, printed with an SI prefix (u = µs).
  state.counters["s_per_point"] = benchmark::Counter(
      static_cast<double>(points),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["contactable"] = static_cast<double>(r.summary.contactable_triangles);
  state.counters["graspable_pts"] = static_cast<double>(r.directions[0].graspable_points.size());
  state.counters["peak_rss_MiB"] = PeakRssMiB();
}

// Fast path; args: side (points = side^2), threads.
void BM_Fast(benchmark::State& state) {
  const PointPatch& wall = ReferenceWall(static_cast<std::size_t>(state.range(0)));
  DiscriminatorOptions options;
  options.num_threads = static_cast<int>(state.range(1));
  DiscriminatorResult last;
  for (auto _ : state) {
    Result<DiscriminatorResult> r = Discriminate(wall.points, options);
    if (!r.ok()) {
      state.SkipWithError(r.status().ToString().c_str());
      return;
    }
    last = std::move(r).value();
  }
  Report(state, wall.size(), last);
  state.counters["neighbours_s"] = last.summary.contact.neighbours_s;
  state.counters["triangles_s"] = last.summary.contact.triangles_s;
}

// The server's tiled mode (--tile-points); args: side, tile points, tiles at
// once (each single-threaded). peak_rss_MiB is the process's: run one size
// per process (--benchmark_filter) to compare memory with BM_Fast.
void BM_Tiled(benchmark::State& state) {
  const PointPatch& wall = ReferenceWall(static_cast<std::size_t>(state.range(0)));
  DiscriminatorOptions options;
  TilingOptions tiling;
  tiling.target_tile_points = static_cast<std::size_t>(state.range(1));
  tiling.concurrent_tiles = static_cast<int>(state.range(2));
  DiscriminatorResult last;
  TiledStats ts;
  for (auto _ : state) {
    Result<DiscriminatorResult> r = DiscriminateTiled(wall.points, options, tiling, &ts);
    if (!r.ok()) {
      state.SkipWithError(r.status().ToString().c_str());
      return;
    }
    last = std::move(r).value();
  }
  Report(state, wall.size(), last);
  state.counters["tiles"] = ts.tiles_run;
  state.counters["halo_overhead"] =
      static_cast<double>(ts.tile_points) / static_cast<double>(wall.size()) - 1;
}

// The literal oracle, at sizes where it finishes.
void BM_BruteForce(benchmark::State& state) {
  const PointPatch& wall = ReferenceWall(static_cast<std::size_t>(state.range(0)));
  DiscriminatorOptions options;
  std::size_t graspable = 0;
  for (auto _ : state) {
    oracle::OracleResult r = oracle::BruteForceDiscriminate(wall.points, options);
    graspable = r.directions[0].graspable_points.size();
    benchmark::DoNotOptimize(graspable);
  }
  state.counters["points"] = static_cast<double>(wall.size());
  state.counters["graspable_pts"] = static_cast<double>(graspable);
}

// Fast and brute force side by side at 100, 400, 900 points.
BENCHMARK(BM_BruteForce)->Arg(10)->Arg(20)->Arg(30)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Fast)
    ->Args({10, 1})
    ->Args({20, 1})
    ->Args({30, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// 1e4, 1e5, 1e6 points; 1 vs 2 threads.
BENCHMARK(BM_Fast)
    ->Args({100, 1})
    ->Args({100, 2})
    ->Args({316, 1})
    ->Args({316, 2})
    ->Args({1000, 1})
    ->Args({1000, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
// 1e6 points in tiles of 250,000 (the server's default) and 62,500, two at
// a time; 1e5 in tiles of 25,000.
BENCHMARK(BM_Tiled)
    ->Args({316, 25000, 2})
    ->Args({1000, 250000, 2})
    ->Args({1000, 62500, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace clawplan

BENCHMARK_MAIN();
