#include "clawplan/claw/pose_planner.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "claw/pose_coverage.h"
#include "claw/pose_evaluation.h"
#include "claw/pose_ranking.h"
#include "claw/steep_contacts.h"
#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/discriminator/discriminator_options.h"
#include "clawplan/discriminator/occupancy_grid.h"
#include "clawplan/multiscale/row_catch.h"
#include "clawplan/number_text.h"
#include "discriminator/parallel_chunks.h"

namespace clawplan {

namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Option errors quote values with 17 significant digits; the planner's
// descriptions (reasons, limits) with 6.
constexpr int kMessageDigits = 17;
constexpr int kDescriptionDigits = 6;

// Whether any drag direction of the upper [0] and lower [1] claw, at any
// searched yaw, has a graspable triangle.
using GraspableByClaw = std::array<bool, 2>;

// The effective grid step, lateral tolerance and NMS distance (the
// options', or their defaults from the claw), into `search` and `sum`.
void ResolveSearchDefaults(const ClawModel& claw, const PosePlannerOptions& options,
                           PoseSearch& search, PosePlannerSummary& sum) {
  search.step = options.position_step_m > 0 ? options.position_step_m : claw.stroke_m / 8;
  search.tol =
      options.lateral_tolerance_m > 0 ? options.lateral_tolerance_m : claw.hook_tip_radius_m;
  search.nms = options.nms_min_distance_m > 0 ? options.nms_min_distance_m : claw.stroke_m;
  sum.position_step_m = search.step;
  sum.lateral_tolerance_m = search.tol;
  sum.nms_min_distance_m = search.nms;
}

// The centre range (the options', or the points' bounding box), the grid
// size and the yaws into `search`; RESOURCE_EXHAUSTED when the search
// exceeds options.max_poses.
Status LayOutSearchGrid(const PosePlannerOptions& options, const PoseCoverage& coverage,
                        PoseSearch& search, PosePlannerSummary& sum) {
  if (options.position_range) {
    search.range = *options.position_range;
  } else {
    search.range = {coverage.x0(), coverage.x1(), coverage.y0(), coverage.y1()};
  }
  // Grid sizes are counted in doubles and checked against max_poses before
  // any becomes a size_t: a wide range over a tiny step (or a tiny yaw
  // step) counts far beyond 2^64, and converting such a double to size_t
  // is undefined behaviour; the yaws are only listed once the search is
  // known to fit.
  auto count = [](double lo, double hi, double step) {
    return std::floor((hi - lo) / step * (1 + 1e-12) + 1e-9) + 1;
  };
  const double nx = count(search.range.x_min, search.range.x_max, search.step);
  const double ny = count(search.range.y_min, search.range.y_max, search.step);
  const bool yaw_range = options.yaw_max_rad > options.yaw_min_rad;
  const double nyaw =
      yaw_range ? count(options.yaw_min_rad, options.yaw_max_rad, options.yaw_step_rad) : 1;
  const double searched = nx * ny * nyaw;
  if (!(searched <= static_cast<double>(options.max_poses))) {
    return ResourceExhausted("pose search of " + NumberTextDigits(searched, kDescriptionDigits) +
                             " poses exceeds PosePlannerOptions.max_poses (" +
                             std::to_string(options.max_poses) + ")");
  }
  search.nx = static_cast<std::size_t>(nx);
  search.ny = static_cast<std::size_t>(ny);
  if (yaw_range) {
    const std::size_t n = static_cast<std::size_t>(nyaw);
    for (std::size_t k = 0; k < n; ++k) {
      search.yaws.push_back(options.yaw_min_rad + static_cast<double>(k) * options.yaw_step_rad);
    }
  } else {
    search.yaws.push_back(options.yaw_min_rad);
  }
  sum.yaws = static_cast<int>(search.yaws.size());
  sum.poses_searched = static_cast<std::size_t>(searched);
  return Status::Ok();
}

// The claw's hook geometry into `search`: unit drag directions, hook rest
// offsets (claw frame) and the reach of the whole claw.
void SetHookGeometry(const ClawModel& claw, PoseSearch& search) {
  for (int k = 0; k < kSecondaryClawCount; ++k) {
    search.drag[k] = UnitDragDirection(claw.claws[k]);
    for (int h = 0; h < claw.claws[k].hook_count; ++h) {
      search.rest[k].push_back(HookRestInClawFrame(claw.claws[k], h));
      search.reach = std::max(search.reach, search.rest[k].back().norm() + claw.stroke_m);
    }
  }
}

// The grasp tests (pose_planner.h, step 2): once per searched yaw and
// secondary claw, EvaluateGrasp along the rotated drag direction, indexed
// for the sweeps into search.index; their time into sum.grasp_s. CANCELLED
// when options.should_stop says so (polled per yaw).
Status IndexGrasps(PointsView points, const ContactSet& contacts, const PosePlannerOptions& options,
                   PoseSearch& search, PosePlannerSummary& sum, GraspableByClaw& graspable) {
  graspable = {false, false};
  search.index.resize(search.yaws.size());
  const auto filter_start = Clock::now();
  const ContactSet steep = SteepContacts(contacts, search.claw.theta_min_rad);
  sum.grasp_s += Since(filter_start);
  for (std::size_t y = 0; y < search.yaws.size(); ++y) {
    if (options.should_stop && options.should_stop()) return Cancelled("pose planning cancelled");
    const double c = std::cos(search.yaws[y]), s = std::sin(search.yaws[y]);
    for (int k = 0; k < kSecondaryClawCount; ++k) {
      const Eigen::Vector2d dw(c * search.drag[k].x() - s * search.drag[k].y(),
                               s * search.drag[k].x() + c * search.drag[k].y());
      const auto t = Clock::now();
      const DirectionResult g =
          EvaluateGrasp(steep, points.size(), Eigen::Vector3d(dw.x(), dw.y(), 0),
                        search.claw.theta_min_rad, options.num_threads, options.compute_pool);
      sum.grasp_s += Since(t);
      if (k < 2 && !g.graspable_triangles.empty()) graspable[k] = true;
      search.index[y][k] = HookSweepIndex(g, dw, search.tol);
    }
  }
  return Status::Ok();
}

// What the sweep of all poses (or of one chunk of them) found.
struct SweepTally {
  std::vector<PoseCandidate> candidates;  // ranked later
  std::size_t covered = 0, evaluated = 0, feasible = 0;
  bool any_upper = false, any_lower = false, any_both = false;
  double best_holding = -1;  // over poses where both upper and lower catch enough

  // Adds `other` (candidates appended in order).
  void Merge(SweepTally& other) {
    covered += other.covered;
    evaluated += other.evaluated;
    feasible += other.feasible;
    any_upper |= other.any_upper;
    any_lower |= other.any_lower;
    any_both |= other.any_both;
    best_holding = std::max(best_holding, other.best_holding);
    candidates.insert(candidates.end(), other.candidates.begin(), other.candidates.end());
    other.candidates = {};
  }
};

// Counts the evaluated `pose` into `out` and keeps its candidate when it is
// feasible or options.return_infeasible.
void TallyPose(const ClawPose& pose, const PosePlannerOptions& options, SweepTally& out) {
  if (!pose.partial_coverage) ++out.covered;
  if (pose.partial_coverage && !options.allow_partial_coverage) return;
  ++out.evaluated;
  // P(enough hooks) is 0 or 1 for exact answers, so this is "catches at
  // least min_longitudinal_hooks" there.
  const bool up = pose.claws[0].enough_hooks_probability >= options.min_feasible_probability;
  const bool lo = pose.claws[1].enough_hooks_probability >= options.min_feasible_probability;
  out.any_upper |= up;
  out.any_lower |= lo;
  if (up && lo) {
    out.any_both = true;
    out.best_holding = std::max(out.best_holding, pose.holding.holding_force_n);
  }
  if (pose.feasible) ++out.feasible;
  if (!pose.feasible && !options.return_infeasible) return;
  out.candidates.push_back(CandidateOf(pose));
}

// Evaluates every pose of the search on options.num_threads threads.
// Chunks are (yaw, row) pairs, merged in chunk order; the ranking is a
// total order, so the result does not depend on the thread count.
// CANCELLED when options.should_stop says so.
Result<SweepTally> SweepAllPoses(const PoseSearch& search, const PoseCoverage& coverage,
                                 const PosePlannerOptions& options) {
  const std::size_t chunk_count = search.yaws.size() * search.ny;
  std::vector<SweepTally> chunks(chunk_count);
  const int threads = EffectiveThreads(options.num_threads, chunk_count);
  std::vector<ClawPose> scratch(static_cast<std::size_t>(threads));
  const bool finished = ParallelChunks(chunk_count, threads, options.compute_pool,
                                       options.should_stop, [&](std::size_t chunk, int slot) {
                                         const int y = static_cast<int>(chunk / search.ny);
                                         const int j = static_cast<int>(chunk % search.ny);
                                         ClawPose& pose = scratch[static_cast<std::size_t>(slot)];
                                         for (std::size_t i = 0; i < search.nx; ++i) {
                                           EvaluatePoseInto(search, coverage, options, y, j,
                                                            static_cast<int>(i), pose);
                                           TallyPose(pose, options, chunks[chunk]);
                                         }
                                       });
  if (!finished) return Cancelled("pose planning cancelled");
  SweepTally all;
  for (SweepTally& c : chunks) all.Merge(c);
  return all;
}

// Why no searched pose is feasible (pose_planner.h: an answer, not an
// error), from the sweep's tally and the grasp tests.
std::string NoFeasiblePoseReason(const SweepTally& tally, const GraspableByClaw& graspable,
                                 const ClawModel& claw, const PosePlannerOptions& options) {
  const std::string where = "within stroke";
  if (tally.evaluated == 0) {
    return "no claw pose in the search range has all its hook paths inside the "
           "scanned area";
  }
  if (!tally.any_upper && !tally.any_lower) {
    return (!graspable[0] && !graspable[1])
               ? "no graspable ground for the upper and lower claws (no graspable "
                 "contact for their drag directions)"
               : "no graspable ground for the upper and lower claws " + where;
  }
  if (!tally.any_upper) return "no graspable ground for the upper claw " + where;
  if (!tally.any_lower) return "no graspable ground for the lower claw " + where;
  if (!tally.any_both) {
    return "no pose where both the upper and the lower claw catch at least " +
           std::to_string(options.min_longitudinal_hooks) + " hook(s) " + where;
  }
  return "holding force too low: best " + NumberTextDigits(tally.best_holding, kDescriptionDigits) +
         " N, needed more than " +
         NumberTextDigits(claw.mass_kg * kStandardGravityMps2 * options.safety_factor,
                          kDescriptionDigits) +
         " N (weight x safety factor)";
}

// The centres and yaws searched: position_range, position_step_m, the yaws.
Status ValidateSearchRange(const PosePlannerOptions& o) {
  if (o.position_range) {
    const PositionRange& r = *o.position_range;
    for (double v : {r.x_min, r.x_max, r.y_min, r.y_max}) {
      if (!std::isfinite(v)) {
        return InvalidArgument("PosePlannerOptions.position_range must be finite");
      }
    }
    if (r.x_min > r.x_max) {
      return FieldOutOfRange("PosePlannerOptions.position_range.x_min", "<= x_max",
                             NumberTextDigits(r.x_min, kMessageDigits));
    }
    if (r.y_min > r.y_max) {
      return FieldOutOfRange("PosePlannerOptions.position_range.y_min", "<= y_max",
                             NumberTextDigits(r.y_min, kMessageDigits));
    }
  }
  if (!std::isfinite(o.position_step_m) || o.position_step_m < 0) {
    return FieldOutOfRange("PosePlannerOptions.position_step_m", "finite and >= 0",
                           NumberTextDigits(o.position_step_m, kMessageDigits));
  }
  const double pi = std::numbers::pi;
  if (!(o.yaw_min_rad >= -pi && o.yaw_min_rad <= pi)) {
    return FieldOutOfRange("PosePlannerOptions.yaw_min_rad", "in [-pi, pi]",
                           NumberTextDigits(o.yaw_min_rad, kMessageDigits));
  }
  if (!(o.yaw_max_rad >= o.yaw_min_rad && o.yaw_max_rad <= pi)) {
    return FieldOutOfRange("PosePlannerOptions.yaw_max_rad", "in [yaw_min_rad, pi]",
                           NumberTextDigits(o.yaw_max_rad, kMessageDigits));
  }
  if (o.yaw_max_rad > o.yaw_min_rad && !(std::isfinite(o.yaw_step_rad) && o.yaw_step_rad > 0)) {
    return FieldOutOfRange("PosePlannerOptions.yaw_step_rad", "finite and > 0",
                           NumberTextDigits(o.yaw_step_rad, kMessageDigits));
  }
  return Status::Ok();
}

// The discriminator options of the planner's FindContacts calls.
DiscriminatorOptions PlannerDiscriminator(const ClawModel& claw,
                                          const PosePlannerOptions& options) {
  DiscriminatorOptions d;
  d.hook_radius_m = claw.hook_tip_radius_m;
  d.theta_min_rad = claw.theta_min_rad;
  d.tolerance = options.discriminator_tolerance;
  d.num_threads = options.num_threads;
  d.compute_pool = options.compute_pool;
  d.should_stop = options.should_stop;
  return d;
}

// "fine_patches[i]" and the name, if any, for messages: the field of
// PlanningScene and of the wire's AnalyzeRequest alike.
std::string PatchLabel(const std::vector<FinePatch>& patches, std::size_t i) {
  const std::string index = "fine_patches[" + std::to_string(i) + "]";
  return patches[i].name.empty() ? index : index + " ('" + patches[i].name + "')";
}

// The fine patches' checks that need no discrimination: size, finite
// points, inside the claw-scale scan's box, no two overlapping. Fills each
// patch's box.
Status CheckFinePatches(const std::vector<FinePatch>& patches, const PoseCoverage& coverage,
                        std::vector<MultiScaleSearch::Patch>& out) {
  out.resize(patches.size());
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const PointsView pts = patches[i].points;
    const std::string label = PatchLabel(patches, i);
    if (pts.size() < 3) {
      return InvalidArgument(label + ": points: needs at least 3 points (got " +
                             std::to_string(pts.size()) + ")");
    }
    Eigen::Vector2d lo(pts.x(0), pts.y(0)), hi = lo;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      if (!std::isfinite(pts.x(k)) || !std::isfinite(pts.y(k)) || !std::isfinite(pts.z(k))) {
        return InvalidArgument(label + ": points[" + std::to_string(k) + "] is not finite");
      }
      lo = lo.cwiseMin(Eigen::Vector2d(pts.x(k), pts.y(k)));
      hi = hi.cwiseMax(Eigen::Vector2d(pts.x(k), pts.y(k)));
    }
    if (lo.x() < coverage.x0() || hi.x() > coverage.x1() || lo.y() < coverage.y0() ||
        hi.y() > coverage.y1()) {
      return InvalidArgument(
          label + ": points: x-y box [" + NumberTextDigits(lo.x(), 6) + ", " +
          NumberTextDigits(hi.x(), 6) + "] x [" + NumberTextDigits(lo.y(), 6) + ", " +
          NumberTextDigits(hi.y(), 6) + "] m is not inside the claw-scale scan's [" +
          NumberTextDigits(coverage.x0(), 6) + ", " + NumberTextDigits(coverage.x1(), 6) + "] x [" +
          NumberTextDigits(coverage.y0(), 6) + ", " + NumberTextDigits(coverage.y1(), 6) +
          "] m (same wall frame and origin expected)");
    }
    out[i].name = label;
    out[i].lo = lo;
    out[i].hi = hi;
    for (std::size_t j = 0; j < i; ++j) {
      const bool overlap = lo.x() < out[j].hi.x() && out[j].lo.x() < hi.x() &&
                           lo.y() < out[j].hi.y() && out[j].lo.y() < hi.y();
      if (overlap) {
        return InvalidArgument(label + ": points overlap " + out[j].name +
                               " (fine patches must not overlap)");
      }
    }
  }
  return Status::Ok();
}

// Everything a multi-scale plan shares (pose_planner.h): the patches'
// contacts, footprints and exact grasp indexes, the claw-scale slope field,
// the catch model and the rows' catch correlation.
Status BuildMultiScale(PointsView claw_scale, const std::vector<FinePatch>& patches,
                       const ClawModel& claw, const PosePlannerOptions& options,
                       const PoseCoverage& coverage, const PoseSearch& search,
                       MultiScaleSearch& multi, PosePlannerSummary& sum) {
  CLAWPLAN_RETURN_IF_ERROR(CheckFinePatches(patches, coverage, multi.patches));
  const auto patches_start = Clock::now();
  std::vector<ContactSet> contacts(patches.size());
  std::vector<FinePatchSample> samples(patches.size());
  sum.fine_patches = patches.size();
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const PointsView pts = patches[i].points;
    MultiScaleSearch::Patch& patch = multi.patches[i];
    const double area = (patch.hi.x() - patch.lo.x()) * (patch.hi.y() - patch.lo.y());
    const double cell = options.fine_patch_cell_m > 0
                            ? options.fine_patch_cell_m
                            : 2 * std::sqrt(area / static_cast<double>(pts.size()));
    if (!(cell > 0)) {
      return InvalidArgument(patch.name + ": points: span no x-y area");
    }
    Result<OccupancyGrid> grid = OccupancyGrid::Build(pts, cell);
    if (!grid.ok()) return InvalidArgument(patch.name + ": " + grid.status().message());
    patch.occupancy = std::make_unique<OccupancyGrid>(std::move(*grid));
    patch.band = BandCoverage(*patch.occupancy, search.tol + 2 * claw.hook_tip_radius_m);
    DiscriminatorOptions d = PlannerDiscriminator(claw, options);
    d.occupancy_cell_m = cell;
    Result<ContactSet> found = FindContacts(pts, d);
    if (!found.ok()) {
      if (found.status().code() == StatusCode::kCancelled) return found.status();
      return Status(found.status().code(), patch.name + ": " + found.status().message());
    }
    if (found->stats.neighbour_pairs == 0) {
      return InvalidArgument(patch.name + ": points: no two points lie within 2 r = " +
                             MicrometreText(2 * claw.hook_tip_radius_m) +
                             " of each other (spacing too coarse for the hook tip radius)");
    }
    contacts[i] = std::move(*found);
    samples[i] = {patch.name, pts, &contacts[i], patch.occupancy.get()};
    sum.fine_patch_points += pts.size();
    sum.fine_patch_contacts += contacts[i].contacts.size();
    sum.fine_patch_cell_m = std::max(sum.fine_patch_cell_m, cell);
  }

  Result<SlopeField> slopes = SlopeField::Build(claw_scale);
  if (!slopes.ok()) return InvalidArgument("claw-scale scan: " + slopes.status().message());
  multi.slopes = std::move(*slopes);

  std::vector<Eigen::Vector2d> drags;
  for (std::size_t y = 0; y < search.yaws.size(); ++y) {
    for (int k = 0; k < kSecondaryClawCount; ++k) drags.push_back(search.index[y][k].drag());
  }
  // The patches' exact grasp tests, per yaw and claw.
  for (std::size_t i = 0; i < patches.size(); ++i) {
    MultiScaleSearch::Patch& patch = multi.patches[i];
    patch.index.resize(search.yaws.size());
    const ContactSet steep = SteepContacts(contacts[i], claw.theta_min_rad);
    for (std::size_t y = 0; y < search.yaws.size(); ++y) {
      if (options.should_stop && options.should_stop()) return Cancelled("pose planning cancelled");
      for (int k = 0; k < kSecondaryClawCount; ++k) {
        const Eigen::Vector2d& dw = search.index[y][k].drag();
        const DirectionResult g =
            EvaluateGrasp(steep, patches[i].points.size(), Eigen::Vector3d(dw.x(), dw.y(), 0),
                          claw.theta_min_rad, options.num_threads, options.compute_pool);
        patch.index[y][k] = HookSweepIndex(g, dw, search.tol);
      }
    }
  }
  sum.fine_patches_s = Since(patches_start);

  const auto model_start = Clock::now();
  CatchModelOptions m;
  m.hook_tip_radius_m = claw.hook_tip_radius_m;
  m.theta_min_rad = claw.theta_min_rad;
  m.lateral_tolerance_m = search.tol;
  m.friction_coefficient = claw.friction_coefficient;
  m.grasp_force_angle_rad = claw.grasp_force_angle_rad;
  m.slope_step_rad = options.catch_model_slope_step_rad;
  m.max_slope_rad = options.catch_model_max_slope_rad;
  m.num_threads = options.num_threads;
  m.compute_pool = options.compute_pool;
  m.should_stop = options.should_stop;
  Result<CatchModel> model = CatchModel::Build(samples, multi.slopes, drags, m);
  if (!model.ok()) return model.status();
  if (model->summary().targets == 0 && model->summary().targets_without_slope > 0) {
    return InvalidArgument(
        "fine patches: the claw-scale scan has no surface under any of their "
        "contacts (same wall frame and origin expected)");
  }
  multi.model = std::move(*model);
  multi.row_correlation.resize(search.yaws.size());
  for (std::size_t y = 0; y < search.yaws.size(); ++y) {
    for (int k = 0; k < kSecondaryClawCount; ++k) {
      const std::size_t dir = y * kSecondaryClawCount + static_cast<std::size_t>(k);
      multi.row_correlation[y][k] = MeanPairCorrelation(
          claw.claws[k].hook_count, claw.claws[k].hook_spacing_m,
          [&](double offset) { return multi.model.LateralCorrelation(dir, offset); });
    }
  }
  multi.band = search.tol + 2 * claw.hook_tip_radius_m;
  sum.catch_model = multi.model.summary();
  sum.catch_model_s = Since(model_start);
  return Status::Ok();
}

// The planner on validated inputs: single-cloud when `patches` is empty.
Result<PosePlan> Plan(PointsView points, const ContactSet& contacts,
                      const std::vector<FinePatch>& patches, const ClawModel& claw,
                      const PosePlannerOptions& options) {
  const auto start = Clock::now();
  PosePlan result;
  PosePlannerSummary& sum = result.summary;

  PoseSearch search(claw);
  ResolveSearchDefaults(claw, options, search, sum);
  const PoseCoverage coverage(points, options.coverage_cell_m, claw.hook_tip_radius_m);
  sum.footprint = options.footprint;
  sum.occupancy_cell_m = coverage.valid() ? coverage.cell() : 0;
  // The occupancy footprint on the coverage grid: the contacts of the
  // bounding-box rule minus those near an empty cell (what FindContacts
  // with occupancy_cell_m = that cell keeps, contact for contact).
  ContactSet kept_contacts;
  const ContactSet* used = &contacts;
  if (options.footprint == PlannerFootprint::kOccupancy && coverage.valid() &&
      !contacts.contacts.empty()) {
    Result<OccupancyGrid> grid = OccupancyGrid::Build(points, coverage.cell());
    if (!grid.ok()) return grid.status();
    const double margin = claw.hook_tip_radius_m * (1 - options.discriminator_tolerance);
    kept_contacts.stats = contacts.stats;
    for (const Contact& c : contacts.contacts) {
      if (grid->NearEmptyCell(c.centre.x(), c.centre.y(), margin)) {
        ++sum.footprint_dropped_contacts;
      } else {
        kept_contacts.contacts.push_back(c);
      }
    }
    if (sum.footprint_dropped_contacts > 0) used = &kept_contacts;
  }
  sum.contacts = used->contacts.size();
  CLAWPLAN_RETURN_IF_ERROR(LayOutSearchGrid(options, coverage, search, sum));
  SetHookGeometry(claw, search);
  GraspableByClaw graspable;
  CLAWPLAN_RETURN_IF_ERROR(IndexGrasps(points, *used, options, search, sum, graspable));
  MultiScaleSearch multi;
  if (!patches.empty()) {
    CLAWPLAN_RETURN_IF_ERROR(
        BuildMultiScale(points, patches, claw, options, coverage, search, multi, sum));
    search.multi = &multi;
    graspable = {true, true};  // the model may catch where the scan has nothing
  }

  const auto sweep_start = Clock::now();
  Result<SweepTally> tally = SweepAllPoses(search, coverage, options);
  if (!tally.ok()) return tally.status();
  sum.poses_covered = tally->covered;
  sum.poses_evaluated = tally->evaluated;
  sum.feasible_poses = tally->feasible;
  RankCandidates(tally->candidates);
  const std::vector<PoseCandidate> kept =
      SuppressNonMaxima(tally->candidates, options.top_k, search.nms,
                        [&](const PoseCandidate& c) { return search.Centre(c.col, c.row); });
  for (const PoseCandidate& c : kept) {
    result.poses.push_back(EvaluatePose(search, coverage, options, c.yaw, c.row, c.col));
  }
  if (sum.feasible_poses == 0) sum.reason = NoFeasiblePoseReason(*tally, graspable, claw, options);
  sum.sweep_s = Since(sweep_start);
  sum.total_s = Since(start);
  return result;
}

}  // namespace

Status ValidatePosePlannerOptions(const PosePlannerOptions& o) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateSearchRange(o));
  if (!std::isfinite(o.lateral_tolerance_m) || o.lateral_tolerance_m < 0) {
    return FieldOutOfRange("PosePlannerOptions.lateral_tolerance_m", "finite and >= 0",
                           NumberTextDigits(o.lateral_tolerance_m, kMessageDigits));
  }
  if (o.min_longitudinal_hooks < 1) {
    return FieldOutOfRange("PosePlannerOptions.min_longitudinal_hooks", ">= 1",
                           NumberTextDigits(o.min_longitudinal_hooks, kMessageDigits));
  }
  if (!(std::isfinite(o.safety_factor) && o.safety_factor >= 1)) {
    return FieldOutOfRange("PosePlannerOptions.safety_factor", "finite and >= 1",
                           NumberTextDigits(o.safety_factor, kMessageDigits));
  }
  if (!std::isfinite(o.coverage_cell_m) || o.coverage_cell_m < 0) {
    return FieldOutOfRange("PosePlannerOptions.coverage_cell_m", "finite and >= 0",
                           NumberTextDigits(o.coverage_cell_m, kMessageDigits));
  }
  if (o.top_k < 1) {
    return FieldOutOfRange("PosePlannerOptions.top_k", ">= 1",
                           NumberTextDigits(o.top_k, kMessageDigits));
  }
  if (!std::isfinite(o.nms_min_distance_m) || o.nms_min_distance_m < 0) {
    return FieldOutOfRange("PosePlannerOptions.nms_min_distance_m", "finite and >= 0",
                           NumberTextDigits(o.nms_min_distance_m, kMessageDigits));
  }
  if (o.max_poses < 1) {
    return FieldOutOfRange("PosePlannerOptions.max_poses", ">= 1",
                           NumberTextDigits(0, kMessageDigits));
  }
  if (o.num_threads < 0) {
    return FieldOutOfRange("PosePlannerOptions.num_threads", ">= 0",
                           NumberTextDigits(o.num_threads, kMessageDigits));
  }
  if (!(o.min_feasible_probability > 0 && o.min_feasible_probability <= 1)) {
    return FieldOutOfRange("PosePlannerOptions.min_feasible_probability", "in (0, 1]",
                           NumberTextDigits(o.min_feasible_probability, kMessageDigits));
  }
  if (!std::isfinite(o.fine_patch_cell_m) || o.fine_patch_cell_m < 0) {
    return FieldOutOfRange("PosePlannerOptions.fine_patch_cell_m", "finite and >= 0",
                           NumberTextDigits(o.fine_patch_cell_m, kMessageDigits));
  }
  if (!(o.catch_model_max_slope_rad > 0 &&
        o.catch_model_max_slope_rad <= 80 * std::numbers::pi / 180)) {
    return FieldOutOfRange("PosePlannerOptions.catch_model_max_slope_rad", "in (0, 80 degrees]",
                           NumberTextDigits(o.catch_model_max_slope_rad, kMessageDigits));
  }
  if (!(std::isfinite(o.catch_model_slope_step_rad) && o.catch_model_slope_step_rad > 0 &&
        o.catch_model_slope_step_rad <= o.catch_model_max_slope_rad)) {
    return FieldOutOfRange("PosePlannerOptions.catch_model_slope_step_rad",
                           "in (0, catch_model_max_slope_rad]",
                           NumberTextDigits(o.catch_model_slope_step_rad, kMessageDigits));
  }
  if (!(o.discriminator_tolerance >= 0 && o.discriminator_tolerance <= 1e-3)) {
    return FieldOutOfRange("PosePlannerOptions.discriminator_tolerance", "in [0, 1e-3]",
                           NumberTextDigits(o.discriminator_tolerance, kMessageDigits));
  }
  return Status::Ok();
}

Result<PosePlan> PlanClawPoses(PointsView points, const ClawModel& claw,
                               const PosePlannerOptions& options) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateClawModel(claw));
  CLAWPLAN_RETURN_IF_ERROR(ValidatePosePlannerOptions(options));
  const auto start = Clock::now();
  Result<ContactSet> contacts = FindContacts(points, PlannerDiscriminator(claw, options));
  if (!contacts.ok()) return contacts.status();
  const double contacts_s = Since(start);
  Result<PosePlan> plan = PlanClawPosesWithContacts(points, *contacts, claw, options);
  if (plan.ok()) {
    plan->summary.contacts_s = contacts_s;
    plan->summary.total_s = Since(start);
  }
  return plan;
}

Result<PosePlan> PlanClawPosesWithContacts(PointsView points, const ContactSet& contacts,
                                           const ClawModel& claw,
                                           const PosePlannerOptions& options) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateClawModel(claw));
  CLAWPLAN_RETURN_IF_ERROR(ValidatePosePlannerOptions(options));
  return Plan(points, contacts, {}, claw, options);
}

const char* PlannerFootprintName(PlannerFootprint footprint) {
  return footprint == PlannerFootprint::kBoundingBox ? "bounding_box" : "occupancy";
}

const char* CatchSourceName(CatchSource source) {
  switch (source) {
    case CatchSource::kScan:
      return "scan";
    case CatchSource::kFinePatch:
      return "fine_patch";
    case CatchSource::kModel:
      return "model";
  }
  return "unknown";
}

Result<PosePlan> PlanClawPoses(const PlanningScene& scene, const ClawModel& claw,
                               const PosePlannerOptions& options) {
  if (scene.fine_patches.empty()) {
    if (scene.claw_scale_contacts != nullptr) {
      return PlanClawPosesWithContacts(scene.claw_scale, *scene.claw_scale_contacts, claw, options);
    }
    return PlanClawPoses(scene.claw_scale, claw, options);
  }
  CLAWPLAN_RETURN_IF_ERROR(ValidateClawModel(claw));
  CLAWPLAN_RETURN_IF_ERROR(ValidatePosePlannerOptions(options));
  const auto start = Clock::now();
  ContactSet found;
  const ContactSet* contacts = scene.claw_scale_contacts;
  double contacts_s = 0;
  if (contacts == nullptr) {
    Result<ContactSet> r = FindContacts(scene.claw_scale, PlannerDiscriminator(claw, options));
    if (!r.ok()) return r.status();
    found = std::move(*r);
    contacts = &found;
    contacts_s = Since(start);
  }
  Result<PosePlan> plan = Plan(scene.claw_scale, *contacts, scene.fine_patches, claw, options);
  if (plan.ok()) {
    plan->summary.contacts_s = contacts_s;
    plan->summary.total_s = Since(start);
  }
  return plan;
}

}  // namespace clawplan
