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
#include <vector>

#include "core/discriminator/discriminator_3d.h"
#include "core/tiling/tile_layout.h"

namespace clawplan {

struct TilingOptions {
  // Tile grid: tile_count_x x tile_count_y tiles when tile_size_m is 0;
  // otherwise tiles of at most tile_size_m x tile_size_m metres.
  int tile_count_x = 2;
  int tile_count_y = 2;
  double tile_size_m = 0;
  // Extra halo beyond ExactHalo(r, tau) (metres, >= 0).
  double halo_margin_m = 0;
  // TESTING ONLY: replaces the halo (metres). A halo below 2r(1+tau) makes
  // results inexact; it exists so tests can prove they detect that.
  double halo_override_m = -1;
};

struct TiledStats {
  int tiles = 0;             // tiles of the layout
  int tiles_run = 0;         // tiles with at least one core point
  std::size_t tile_points = 0;  // sum of working-set sizes (core + halo)
  double halo_m = 0;
};

// The same result as Discriminate(points, options) (see above), computed
// per tile; tiles run one after another, each with options.num_threads.
// Errors as Discriminate (non-finite coordinates name the global index),
// plus INVALID_ARGUMENT for bad tiling options.
Result<DiscriminatorResult> DiscriminateTiled(PointsView points,
                                              const DiscriminatorOptions& options,
                                              const TilingOptions& tiling,
                                              TiledStats* stats = nullptr);

// Steps 1-6 only, tiled: equals FindContacts(points, options).
Result<ContactSet> FindContactsTiled(PointsView points, const DiscriminatorOptions& options,
                                     const TilingOptions& tiling,
                                     TiledStats* stats = nullptr);

}  // namespace clawplan
