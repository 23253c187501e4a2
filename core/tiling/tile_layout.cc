#include "clawplan/tiling/tile_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace clawplan {
namespace {

FootprintRect BoundingBox(PointsView points) {
  FootprintRect b;
  if (points.empty()) return b;
  b = {points.x(0), points.x(0), points.y(0), points.y(0)};
  for (std::size_t i = 1; i < points.size(); ++i) {
    b.x_min = std::min(b.x_min, points.x(i));
    b.x_max = std::max(b.x_max, points.x(i));
    b.y_min = std::min(b.y_min, points.y(i));
    b.y_max = std::max(b.y_max, points.y(i));
  }
  return b;
}

int Cell(double v, double lo, double w, int n) {
  if (!(w > 0) || n <= 1) return 0;
  const double f = std::floor((v - lo) / w);
  if (!(f >= 0)) return 0;
  if (f >= n - 1) return n - 1;
  return static_cast<int>(f);
}

}  // namespace

int TileLayout::TileOf(double x, double y) const {
  return Cell(x, bounds.x_min, tile_w, nx) + nx * Cell(y, bounds.y_min, tile_h, ny);
}

TileLayout TileLayout::FromCounts(PointsView points, int nx, int ny, double halo) {
  TileLayout t;
  t.bounds = BoundingBox(points);
  t.nx = std::max(1, nx);
  t.ny = std::max(1, ny);
  t.tile_w = (t.bounds.x_max - t.bounds.x_min) / t.nx;
  t.tile_h = (t.bounds.y_max - t.bounds.y_min) / t.ny;
  t.halo = halo;
  return t;
}

TileLayout TileLayout::FromSize(PointsView points, double tile_w, double tile_h, double halo) {
  const FootprintRect b = BoundingBox(points);
  auto count = [](double extent, double w) {
    if (!(w > 0) || !(extent > 0)) return 1;
    const double n = std::ceil(extent / w);
    return static_cast<int>(std::clamp(n, 1.0, 4096.0));
  };
  return FromCounts(points, count(b.x_max - b.x_min, tile_w), count(b.y_max - b.y_min, tile_h),
                    halo);
}

TileLayout TileLayout::FromTargetPoints(PointsView points, std::size_t target_points, double halo) {
  const FootprintRect b = BoundingBox(points);
  const double tiles = std::ceil(static_cast<double>(points.size()) /
                                 static_cast<double>(std::max<std::size_t>(1, target_points)));
  const double w = b.x_max - b.x_min, h = b.y_max - b.y_min;
  double nx = 1, ny = 1;
  if (tiles > 1) {
    if (!(h > 0)) {
      nx = tiles;
    } else if (!(w > 0)) {
      ny = tiles;
    } else {
      nx = std::max(1.0, std::round(std::sqrt(tiles * w / h)));
      ny = std::max(1.0, std::ceil(tiles / nx));
    }
  }
  return FromCounts(points, static_cast<int>(std::min(nx, 4096.0)),
                    static_cast<int>(std::min(ny, 4096.0)), halo);
}

double ExactHalo(double r, double tau, double margin_m) {
  return 2 * r * (1 + tau) * (1 + 1e-6) + margin_m;
}

std::vector<TilePoints> AssignTilePoints(PointsView points, const TileLayout& layout) {
  const int nt = layout.tile_count();
  std::vector<int> owner(points.size());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<FootprintRect> core(nt, FootprintRect{kInf, -kInf, kInf, -kInf});
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int t = layout.TileOf(points.x(i), points.y(i));
    owner[i] = t;
    FootprintRect& c = core[t];
    c.x_min = std::min(c.x_min, points.x(i));
    c.x_max = std::max(c.x_max, points.x(i));
    c.y_min = std::min(c.y_min, points.y(i));
    c.y_max = std::max(c.y_max, points.y(i));
  }
  std::vector<TilePoints> tiles(nt);
  const double h = layout.halo;
  // Candidate tiles of a point: the ones whose regular cell is within the
  // halo, widened by one cell for rounding, then checked exactly against
  // the core boxes.
  const int reach_x = layout.tile_w > 0 ? static_cast<int>(std::ceil(h / layout.tile_w)) + 1 : 0;
  const int reach_y = layout.tile_h > 0 ? static_cast<int>(std::ceil(h / layout.tile_h)) + 1 : 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = points.x(i), y = points.y(i);
    const int ix = owner[i] % layout.nx, iy = owner[i] / layout.nx;
    for (int ty = std::max(0, iy - reach_y); ty <= std::min(layout.ny - 1, iy + reach_y); ++ty) {
      for (int tx = std::max(0, ix - reach_x); tx <= std::min(layout.nx - 1, ix + reach_x); ++tx) {
        const int t = tx + layout.nx * ty;
        const FootprintRect& c = core[t];
        const bool is_core = t == owner[i];
        if (is_core ||
            (x >= c.x_min - h && x <= c.x_max + h && y >= c.y_min - h && y <= c.y_max + h)) {
          tiles[t].global.push_back(static_cast<std::uint32_t>(i));
          tiles[t].core.push_back(is_core);
        }
      }
    }
  }
  return tiles;
}

}  // namespace clawplan
