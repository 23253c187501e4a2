#include "clawplan/tiling/tiled_discriminator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <string>
#include <thread>

#include "discriminator/point_validation.h"

namespace clawplan {
namespace {

Status ValidateTiling(const TilingOptions& t) {
  if (!(t.tile_size_m >= 0) || !std::isfinite(t.tile_size_m)) {
    return InvalidArgument("tiling: tile_size_m must be finite and >= 0");
  }
  if (t.target_tile_points == 0 && t.tile_size_m == 0 &&
      (t.tile_count_x < 1 || t.tile_count_y < 1 || t.tile_count_x > 4096 ||
       t.tile_count_y > 4096)) {
    return InvalidArgument("tiling: tile counts must be in [1, 4096]");
  }
  if (!(t.halo_margin_m >= 0) || !std::isfinite(t.halo_margin_m)) {
    return InvalidArgument("tiling: halo_margin_m must be finite and >= 0");
  }
  if (t.concurrent_tiles < 1 || t.concurrent_tiles > 1024) {
    return InvalidArgument("tiling: concurrent_tiles must be in [1, 1024]");
  }
  return Status();
}

bool HasCore(const TilePoints& tile) {
  return std::find(tile.core.begin(), tile.core.end(), true) != tile.core.end();
}

// A tile sees only its halo, not the whole cloud's occupancy grid.
Status OccupancyNotTiled() {
  return InvalidArgument(
      "occupancy_cell_m: the occupancy footprint is not available with tiled discrimination yet");
}

}  // namespace

Result<TilePlan> PlanTiles(PointsView points, const DiscriminatorOptions& options,
                           const TilingOptions& tiling) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateDiscriminatorOptions(options));
  CLAWPLAN_RETURN_IF_ERROR(ValidateTiling(tiling));
  if (options.occupancy_cell_m > 0) return OccupancyNotTiled();
  // FindContacts' own limits, checked here to name the global index.
  CLAWPLAN_RETURN_IF_ERROR(ValidateDiscriminatorPoints(points));
  const double r = options.hook_radius_m, tau = options.tolerance;
  const double halo = tiling.halo_override_m >= 0 ? tiling.halo_override_m
                                                  : ExactHalo(r, tau, tiling.halo_margin_m);
  TilePlan plan;
  if (tiling.target_tile_points > 0) {
    plan.layout = TileLayout::FromTargetPoints(points, tiling.target_tile_points, halo);
  } else if (tiling.tile_size_m > 0) {
    plan.layout = TileLayout::FromSize(points, tiling.tile_size_m, tiling.tile_size_m, halo);
  } else {
    plan.layout = TileLayout::FromCounts(points, tiling.tile_count_x, tiling.tile_count_y, halo);
  }
  plan.tiles = AssignTilePoints(points, plan.layout);
  plan.tile_options = options;
  if (!plan.tile_options.footprint) plan.tile_options.footprint = plan.layout.bounds;
  return plan;
}

Result<ContactSet> FindOwnedContacts(PointsView points, const std::vector<bool>& owned,
                                     const DiscriminatorOptions& options) {
  if (!options.footprint) {
    return InvalidArgument("tile: the whole cloud's footprint must be given");
  }
  if (options.occupancy_cell_m > 0) return OccupancyNotTiled();
  if (owned.size() != points.size()) {
    return InvalidArgument("tile: " + std::to_string(owned.size()) + " ownership flags for " +
                           std::to_string(points.size()) + " points");
  }
  DiscriminatorOptions o = options;
  o.include_boundary = true;  // classified below, on owned contacts only
  o.drag_directions = {Eigen::Vector3d(0, -1, 0)};
  Result<ContactSet> all = FindContacts(points, o);
  if (!all.ok()) return all.status();

  const FootprintRect box = *options.footprint;
  const double margin = options.hook_radius_m * (1 - options.tolerance);  // IsBoundary, verbatim
  auto is_boundary = [&](const Eigen::Vector3d& c) {
    return c.x() < box.x_min + margin || c.x() > box.x_max - margin || c.y() < box.y_min + margin ||
           c.y() > box.y_max - margin;
  };
  ContactSet kept;
  kept.stats = all->stats;
  kept.stats.boundary_contacts = 0;
  for (const Contact& c : all->contacts) {
    if (!owned[c.triangle[0]]) continue;  // another tile's triangle
    if (is_boundary(c.centre)) {
      ++kept.stats.boundary_contacts;
      if (!options.include_boundary) continue;
    }
    if (kept.contacts.empty() || kept.contacts.back().triangle != c.triangle) {
      ++kept.contactable_triangle_count;
    }
    kept.contacts.push_back(c);
  }
  return kept;
}

ContactSet MergeOwnedContacts(const TilePlan& plan, std::vector<ContactSet> owned,
                              std::size_t point_count) {
  ContactSet merged;
  merged.stats.points = point_count;
  std::size_t total = 0;
  for (const ContactSet& cs : owned) total += cs.contacts.size();
  merged.contacts.reserve(total);
  for (std::size_t t = 0; t < owned.size() && t < plan.tiles.size(); ++t) {
    const TilePoints& tile = plan.tiles[t];
    ContactSet& cs = owned[t];
    merged.stats.neighbour_pairs += cs.stats.neighbour_pairs;
    merged.stats.surviving_edges += cs.stats.surviving_edges;
    merged.stats.candidate_triangles += cs.stats.candidate_triangles;
    merged.stats.boundary_contacts += cs.stats.boundary_contacts;
    merged.stats.neighbours_s += cs.stats.neighbours_s;
    merged.stats.triangles_s += cs.stats.triangles_s;
    merged.stats.threads = std::max(merged.stats.threads, cs.stats.threads);
    for (const Contact& c : cs.contacts) {
      merged.contacts.push_back(Contact{
          {tile.global[c.triangle[0]], tile.global[c.triangle[1]], tile.global[c.triangle[2]]},
          c.centre,
          c.normal});
    }
    // Contacts dominate the memory of a large cloud (56 bytes each): free
    // the tile's copy as soon as it is merged.
    std::vector<Contact>().swap(cs.contacts);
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
  return merged;
}

Result<ContactSet> FindContactsTiled(PointsView points, const DiscriminatorOptions& options,
                                     const TilingOptions& tiling, TiledStats* stats) {
  Result<TilePlan> planned = PlanTiles(points, options, tiling);
  if (!planned.ok()) return planned.status();
  const TilePlan& plan = *planned;
  if (points.size() < 3) {
    if (stats) *stats = TiledStats{};
    ContactSet none;
    none.stats.points = points.size();
    return none;
  }

  TiledStats ts;
  ts.tiles = plan.layout.tile_count();
  ts.halo_m = plan.layout.halo;
  const std::vector<int> run = TilesToRun(plan);
  for (int t : run) ts.tile_points += plan.tiles[t].global.size();
  ts.tiles_run = static_cast<int>(run.size());

  // With a compute pool the tiles run one after another, each on the
  // threads the pool lends (its budget, not concurrent_tiles, bounds them).
  const int workers = options.compute_pool != nullptr
                          ? 1
                          : std::min<int>(tiling.concurrent_tiles, static_cast<int>(run.size()));
  DiscriminatorOptions tile_options = plan.tile_options;
  tile_options.on_progress = nullptr;
  if (workers > 1) tile_options.num_threads = 1;

  // One tile at a time reports progress inside the tile; several report
  // a tile's end.
  auto work = [&](std::size_t k, int t) {
    const TilePoints& tile = plan.tiles[t];
    std::vector<Eigen::Vector3d> local(tile.global.size());
    for (std::size_t i = 0; i < local.size(); ++i) local[i] = points[tile.global[i]];
    DiscriminatorOptions o = tile_options;
    if (options.on_progress && workers <= 1) {
      o.on_progress = [&, k](double f) {
        options.on_progress((static_cast<double>(k) + f) / static_cast<double>(run.size()));
      };
    }
    return FindOwnedContacts(local, tile.core, o);
  };
  std::function<void(std::size_t)> on_tile_done;
  if (options.on_progress && workers > 1) {
    on_tile_done = [&](std::size_t finished) {
      options.on_progress(static_cast<double>(finished) / static_cast<double>(run.size()));
    };
  }
  Result<ContactSet> merged = RunTiles(plan, run, workers, work, points.size(), on_tile_done);
  if (!merged.ok()) return merged.status();
  if (options.on_progress) options.on_progress(1.0);
  if (stats) *stats = ts;
  return merged;
}

std::vector<int> TilesToRun(const TilePlan& plan) {
  std::vector<int> run;
  for (int t = 0; t < static_cast<int>(plan.tiles.size()); ++t) {
    if (HasCore(plan.tiles[t])) run.push_back(t);
  }
  return run;
}

Result<ContactSet> RunTiles(const TilePlan& plan, const std::vector<int>& run, int workers,
                            const TileWork& work, std::size_t point_count,
                            const std::function<void(std::size_t finished)>& on_tile_done) {
  std::vector<ContactSet> owned(plan.tiles.size());
  std::vector<Status> errors(plan.tiles.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::size_t finished = 0;
  std::mutex done_mutex;
  // A tile once taken is always run: every tile before the first failed
  // one was taken before it, so the earliest error is always known.
  auto worker = [&] {
    while (!failed) {
      const std::size_t k = next++;
      if (k >= run.size()) break;
      const int t = run[k];
      Result<ContactSet> part = work(k, t);
      if (part.ok()) {
        owned[t] = std::move(part).value();
      } else {
        errors[t] = part.status();
        failed = true;
      }
      if (on_tile_done) {
        std::lock_guard<std::mutex> lock(done_mutex);
        on_tile_done(++finished);
      }
    }
  };
  const int threads_wanted = std::min<int>(workers, static_cast<int>(run.size()));
  if (threads_wanted <= 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (int w = 0; w < threads_wanted; ++w) threads.emplace_back(worker);
    for (std::thread& th : threads) th.join();
  }
  for (int t : run) {
    if (!errors[t].ok()) return errors[t];
  }
  return MergeOwnedContacts(plan, std::move(owned), point_count);
}

Result<DiscriminatorResult> DiscriminateTiled(PointsView points,
                                              const DiscriminatorOptions& options,
                                              const TilingOptions& tiling, TiledStats* stats) {
  return DiscriminateWith(
      [&](PointsView p, const DiscriminatorOptions& o) {
        return FindContactsTiled(p, o, tiling, stats);
      },
      points, options);
}

}  // namespace clawplan
