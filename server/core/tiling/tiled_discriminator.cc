#include "core/tiling/tiled_discriminator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace clawplan {
namespace {

Status ValidateTiling(const TilingOptions& t) {
  if (!(t.tile_size_m >= 0) || !std::isfinite(t.tile_size_m)) {
    return InvalidArgument("tiling: tile_size_m must be finite and >= 0");
  }
  if (t.tile_size_m == 0 && (t.tile_count_x < 1 || t.tile_count_y < 1 ||
                             t.tile_count_x > 4096 || t.tile_count_y > 4096)) {
    return InvalidArgument("tiling: tile counts must be in [1, 4096]");
  }
  if (!(t.halo_margin_m >= 0) || !std::isfinite(t.halo_margin_m)) {
    return InvalidArgument("tiling: halo_margin_m must be finite and >= 0");
  }
  return Status();
}

}  // namespace

Result<ContactSet> FindContactsTiled(PointsView points, const DiscriminatorOptions& options,
                                     const TilingOptions& tiling, TiledStats* stats) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateDiscriminatorOptions(options));
  CLAWPLAN_RETURN_IF_ERROR(ValidateTiling(tiling));
  if (points.size() >= 0xffffffffu) {
    return InvalidArgument("too many points: " + std::to_string(points.size()) +
                           " (at most 4294967294)");
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      return InvalidArgument("point " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
  ContactSet merged;
  merged.stats.points = points.size();
  if (points.size() < 3) {
    if (stats) *stats = TiledStats{};
    return merged;
  }

  const double r = options.hook_radius_m, tau = options.tolerance;
  const double halo = tiling.halo_override_m >= 0 ? tiling.halo_override_m
                                                   : ExactHalo(r, tau, tiling.halo_margin_m);
  const TileLayout layout =
      tiling.tile_size_m > 0
          ? TileLayout::FromSize(points, tiling.tile_size_m, tiling.tile_size_m, halo)
          : TileLayout::FromCounts(points, tiling.tile_count_x, tiling.tile_count_y, halo);
  const std::vector<TilePoints> tiles = AssignTilePoints(points, layout);

  // The footprint of every tile's run: the caller's, or the global box.
  DiscriminatorOptions tile_options = options;
  tile_options.footprint = options.footprint ? *options.footprint : layout.bounds;
  tile_options.include_boundary = true;  // classified below, on owned contacts
  tile_options.drag_directions = {Eigen::Vector3d(0, -1, 0)};
  const FootprintRect box = *tile_options.footprint;
  const double margin = r * (1 - tau);  // the finder's IsBoundary, verbatim
  auto is_boundary = [&](const Eigen::Vector3d& o) {
    return o.x() < box.x_min + margin || o.x() > box.x_max - margin ||
           o.y() < box.y_min + margin || o.y() > box.y_max - margin;
  };

  TiledStats ts;
  ts.tiles = layout.tile_count();
  ts.halo_m = halo;
  const int nt = layout.tile_count();
  for (int t = 0; t < nt; ++t) {
    const TilePoints& tile = tiles[t];
    if (std::find(tile.core.begin(), tile.core.end(), true) == tile.core.end()) continue;
    ++ts.tiles_run;
    ts.tile_points += tile.global.size();
    std::vector<Eigen::Vector3d> local(tile.global.size());
    for (std::size_t i = 0; i < local.size(); ++i) local[i] = points[tile.global[i]];
    if (options.on_progress) {
      tile_options.on_progress = [&, t](double f) {
        options.on_progress((t + f) / static_cast<double>(nt));
      };
    }
    Result<ContactSet> part = FindContacts(local, tile_options);
    if (!part.ok()) return part.status();
    const ContactSet& cs = *part;
    merged.stats.neighbour_pairs += cs.stats.neighbour_pairs;
    merged.stats.surviving_edges += cs.stats.surviving_edges;
    merged.stats.candidate_triangles += cs.stats.candidate_triangles;
    merged.stats.neighbours_s += cs.stats.neighbours_s;
    merged.stats.triangles_s += cs.stats.triangles_s;
    merged.stats.threads = cs.stats.threads;
    for (const Contact& c : cs.contacts) {
      if (!tile.core[c.triangle[0]]) continue;  // owned by another tile
      if (is_boundary(c.centre)) {
        ++merged.stats.boundary_contacts;
        if (!options.include_boundary) continue;
      }
      merged.contacts.push_back(Contact{
          {tile.global[c.triangle[0]], tile.global[c.triangle[1]], tile.global[c.triangle[2]]},
          c.centre,
          c.normal});
    }
  }
  // Sort by global triangle; stable, so a triangle's two contacts keep the
  // finder's order (+m first): both come from the same (owning) tile.
  std::stable_sort(merged.contacts.begin(), merged.contacts.end(),
                   [](const Contact& x, const Contact& y) { return x.triangle < y.triangle; });
  for (std::size_t i = 0; i < merged.contacts.size(); ++i) {
    if (i == 0 || merged.contacts[i].triangle != merged.contacts[i - 1].triangle) {
      ++merged.contactable_triangle_count;
    }
  }
  if (options.on_progress) options.on_progress(1.0);
  if (stats) *stats = ts;
  return merged;
}

Result<DiscriminatorResult> DiscriminateTiled(PointsView points,
                                              const DiscriminatorOptions& options,
                                              const TilingOptions& tiling,
                                              TiledStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  Result<ContactSet> contacts = FindContactsTiled(points, options, tiling, stats);
  if (!contacts.ok()) return contacts.status();
  Result<DiscriminatorResult> result =
      EvaluateAllDirections(std::move(contacts).value(), points.size(), options);
  if (!result.ok()) return result;
  result->summary.total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace clawplan
