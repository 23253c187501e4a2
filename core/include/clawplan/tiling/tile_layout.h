// TileLayout: a regular split of the x-y bounding box of a cloud into
// tiles, for exact tiled discrimination (see tiled_discriminator.h).
//
// Ownership rule: a point belongs to (is a core point of) exactly one tile,
// TileOf(x, y): column floor((x - x_min) / tile_w) and row
// floor((y - y_min) / tile_h), both clamped to the grid. A triangle is owned
// by the tile of its first vertex a (the smallest global index, a < b < c).
// Each tile's working set is its core points plus every point whose x, y
// lies within `halo` of the core points' own x-y bounding box (computed
// from the core points, so rounding in TileOf never shrinks the halo).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "clawplan/discriminator/discriminator_options.h"
#include "clawplan/points_view.h"

namespace clawplan {

struct TileLayout {
  FootprintRect bounds;  // x-y bounding box of the cloud
  int nx = 1, ny = 1;    // tile columns and rows
  double tile_w = 0, tile_h = 0;
  double halo = 0;  // metres, added on each side of a tile's core box

  int tile_count() const { return nx * ny; }
  // Tile index (row-major, ix + nx * iy) owning the point at (x, y).
  int TileOf(double x, double y) const;

  // A layout of nx x ny tiles (each >= 1) over the bounding box of `points`.
  static TileLayout FromCounts(PointsView points, int nx, int ny, double halo);
  // Tiles of (at most) tile_w x tile_h metres (> 0) over the bounding box.
  static TileLayout FromSize(PointsView points, double tile_w, double tile_h, double halo);
  // About `target_points` (>= 1) points per tile: ceil(n / target) tiles
  // (at most 4096 x 4096) in a grid shaped like the bounding box, so that
  // tiles are roughly square and an even cloud fills them evenly.
  static TileLayout FromTargetPoints(PointsView points, std::size_t target_points, double halo);
};

// The halo that makes tiling exact for hook radius r and tolerance tau:
// 2r(1+tau), widened by 1e-6 relative plus `margin_m`.
double ExactHalo(double r, double tau, double margin_m = 0);

struct TilePoints {
  std::vector<std::uint32_t> global;  // increasing global indices
  std::vector<bool> core;             // core[i]: global[i] is owned here
};

// Working sets of every tile (core + halo), in increasing global index so
// that local index order equals global index order.
std::vector<TilePoints> AssignTilePoints(PointsView points, const TileLayout& layout);

}  // namespace clawplan
