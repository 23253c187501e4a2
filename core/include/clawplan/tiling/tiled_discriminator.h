// Exact tiled discrimination (spec: "Locality fact useful for exact
// speed-ups and tiling").
//
// DiscriminateTiled splits the x-y bounding box of the cloud into tiles
// (TileLayout), runs FindContacts on each tile's core + halo points, keeps
// from each tile only the contacts of the triangles it owns (the tile of
// the triangle's first vertex a, see tile_layout.h), maps local indices back
// to global ones and merges. With a halo >= 2r(1+tau) every point that can
// decide an owned triangle (its other vertices, every point that can lie in
// its ball or above it on an open side) is in the tile, and:
//  - every tile runs with the footprint of the WHOLE cloud (the caller's
//    options.footprint, or else the global x-y bounding box), so the
//    boundary rule is the untiled one;
//  - a tile's points keep their global order, so a < b < c, m and every
//    floating-point operation (the finder computes relative to vertex a, on
//    the coordinates as stored) are bit-identical to the untiled run.
// Hence contacts (triangle, centre, normal, order), contactable count,
// boundary-contact count, and per-direction graspable triangles and points
// equal Discriminate's. Other ContactStats counters (neighbour_pairs,
// surviving_edges, candidate_triangles, times) are SUMS over tiles,
// halo work included, so they exceed the untiled ones; stats.points is the
// global point count, stats.threads the per-tile thread count.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/tiling/tile_layout.h"

namespace clawplan {

struct TilingOptions {
  // Tile grid, the first rule that applies:
  //  - target_tile_points > 0: about that many points per tile (a grid of
  //    ceil(n / target) tiles, shaped like the cloud's x-y bounding box);
  //  - tile_size_m > 0: tiles of at most tile_size_m x tile_size_m metres;
  //  - else tile_count_x x tile_count_y tiles.
  int tile_count_x = 2;
  int tile_count_y = 2;
  double tile_size_m = 0;
  std::size_t target_tile_points = 0;
  // Extra halo beyond ExactHalo(r, tau) (metres, >= 0).
  double halo_margin_m = 0;
  // TESTING ONLY: replaces the halo (metres). A halo below 2r(1+tau) makes
  // results inexact; it exists so tests can prove they detect that.
  double halo_override_m = -1;
  // Tiles run at once (>= 1). With 1, tiles run one after another, each
  // with options.num_threads; with k > 1, k tiles run on k threads, each
  // single-threaded (peak memory: k tiles' working sets instead of the
  // whole cloud's). The result does not depend on it.
  int concurrent_tiles = 1;
};

struct TiledStats {
  int tiles = 0;                // tiles of the layout
  int tiles_run = 0;            // tiles with at least one core point
  std::size_t tile_points = 0;  // sum of working-set sizes (core + halo)
  double halo_m = 0;
};

// How a cloud is split: the layout, every tile's working set, and the
// options each tile runs with (footprint = the caller's or the whole
// cloud's x-y bounding box; everything else as the caller's).
struct TilePlan {
  TileLayout layout;
  std::vector<TilePoints> tiles;
  DiscriminatorOptions tile_options;
};

// Validates `options` (as FindContacts does: non-finite coordinates name the
// global index) and `tiling`, and splits `points`. INVALID_ARGUMENT for bad
// options, and for options.occupancy_cell_m > 0 (a tile does not see the
// whole cloud's occupancy grid; not offered with tiling yet).
Result<TilePlan> PlanTiles(PointsView points, const DiscriminatorOptions& options,
                           const TilingOptions& tiling);

// Steps 1-6 on ONE tile's working set `points` (core and halo points, in
// increasing global order), keeping only the contacts of triangles whose
// first vertex is owned (owned[i], one flag per point). options.footprint
// must be set: the WHOLE cloud's footprint (TilePlan::tile_options), since
// the boundary rule is the untiled one. Boundary contacts of owned
// triangles are counted in stats.boundary_contacts and kept only with
// options.include_boundary. Indices stay local to `points`;
// contactable_triangle_count counts the owned triangles kept. This is the
// work of one tile, on this machine or on a server (grasp.v1 TileSpec).
// Errors: INVALID_ARGUMENT (unset footprint, owned.size() != points.size(),
// or as FindContacts), CANCELLED.
Result<ContactSet> FindOwnedContacts(PointsView points, const std::vector<bool>& owned,
                                     const DiscriminatorOptions& options);

// Merges per-tile FindOwnedContacts results (owned[t] for plan.tiles[t];
// empty sets for tiles not run) into the untiled ContactSet of the whole
// cloud of `point_count` points: global indices, sorted by triangle.
// Counters as in the header comment (sums over tiles).
ContactSet MergeOwnedContacts(const TilePlan& plan, std::vector<ContactSet> owned,
                              std::size_t point_count);

// The tiles of `plan` that own at least one point, in tile order: the ones
// worth running.
std::vector<int> TilesToRun(const TilePlan& plan);

// One tile's work: FindOwnedContacts of tile run[k] (== t), here or on a
// server. Called from up to `workers` threads at once.
using TileWork = std::function<Result<ContactSet>(std::size_t k, int t)>;

// Runs `work` for every tile of `run` on min(workers, run.size()) threads
// (on the calling thread when that is 1), handing tiles out in `run`
// order, and merges the answers (MergeOwnedContacts). After the first
// failure no further tile is started; the error returned is that of the
// earliest failed tile in `run` order, so the answer does not depend on
// timing. `on_tile_done(finished)` (optional) runs after each tile with the
// number finished so far, one call at a time.
Result<ContactSet> RunTiles(const TilePlan& plan, const std::vector<int>& run, int workers,
                            const TileWork& work, std::size_t point_count,
                            const std::function<void(std::size_t finished)>& on_tile_done = {});

// The same result as Discriminate(points, options) (see above), computed
// per tile (tiling.concurrent_tiles at once). Errors as Discriminate
// (non-finite coordinates name the global index), plus INVALID_ARGUMENT
// for bad tiling options; with several tiles failing, the first tile's
// error (in tile order).
Result<DiscriminatorResult> DiscriminateTiled(PointsView points,
                                              const DiscriminatorOptions& options,
                                              const TilingOptions& tiling,
                                              TiledStats* stats = nullptr);

// Steps 1-6 only, tiled: equals FindContacts(points, options).
Result<ContactSet> FindContactsTiled(PointsView points, const DiscriminatorOptions& options,
                                     const TilingOptions& tiling, TiledStats* stats = nullptr);

}  // namespace clawplan
