// Pose planner: recommended claw poses on a scanned patch.
//
// Typical use:
//   ClawModel claw;                       // the paper's claw (claw_model.h)
//   PosePlannerOptions options;           // yaw 0 only, top 5
//   Result<PosePlan> plan = PlanClawPoses(patch.points, claw, options);
//   if (!plan.ok()) ...                   // bad options or data: an error
//   if (plan->poses.empty()) ...          // an answer: plan->summary.reason
//
// Units: metres, radians, newtons, in the coordinates of the points (the
// wall frame: x, y in the wall, y up, z out). Nothing assumes the paper's
// scale; tests run a claw scaled to tens of micrometres.
//
// Method.
//  1. FindContacts once, with ball radius = claw.hook_tip_radius_m
//     (boundary contacts excluded, as in the discriminator's default), then
//     the footprint (options.footprint): with kOccupancy, the default, the
//     contacts within r (1 - tau) of an empty cell of the coverage grid of
//     step 3 are dropped too (spec step 5's occupancy footprint with c =
//     that grid's cell), so no hook catches over a hole.
//  2. For every searched yaw psi and secondary claw c, the wall-frame drag
//     direction R(psi) d_c; EvaluateGrasp(contacts, d, theta_min) gives its
//     graspable triangles (only this angle test repeats per direction and
//     yaw), indexed by HookSweepIndex.
//  3. Poses: centres on the grid x = x_min + i * step, y = y_min + j * step
//     inside position range, yaw = yaw_min + k * yaw_step up to yaw_max.
//     Each hook's path (its rest position, claw frame rotated by psi and
//     moved to the centre, to rest + stroke * d) must lie inside the scanned
//     area: every sample along it (spacing <= half an occupancy cell, ends
//     included) inside the points' x-y bounding box shrunk by the tip radius
//     (the discriminator's boundary rule) and in an occupied cell of an x-y
//     occupancy grid of the points (so holes and the empty corners of a
//     rotated scan do not count). Poses failing this are dropped, or kept and
//     flagged partial_coverage when allow_partial_coverage.
//  4. Every hook is swept (hook_sweep.h); the holding force estimate is in
//     holding_force.h.
//  5. A pose is feasible when the upper and the lower claw each catch at
//     least min_longitudinal_hooks hooks and holding_force_n > weight *
//     safety_factor.
//  6. Ranking, best first, lexicographic: feasible; full coverage; number of
//     secondary claws that catch >= 1 hook; caught hooks; minimum stroke
//     reserve (stroke - travel) over caught hooks; minimum angle margin over
//     caught hooks; then the tie key (yaw index, row j, column i) ascending.
//     Reserve and margin are compared after rounding to 1e-9 m / 1e-9 rad so
//     that rounding noise does not reorder equal poses.
//  7. Non-maximum suppression: walking down the ranking, a pose is kept when
//     its centre is at least nms_min_distance_m (x-y distance, any yaw) from
//     every pose kept so far, until top_k are kept.
// Determinism: all steps above are sequential or merged in a fixed order;
// the same input gives the same poses in the same order for any thread count.
//
// No feasible pose is an answer, not an error: OK with no poses (unless
// return_infeasible) and summary.reason saying why, e.g. "no graspable
// ground for the lower claw within stroke".
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "clawplan/claw/claw_model.h"
#include "clawplan/claw/holding_force.h"
#include "clawplan/claw/hook_sweep.h"
#include "clawplan/discriminator/contact.h"
#include "clawplan/multiscale/catch_model.h"
#include "clawplan/points_view.h"
#include "clawplan/status.h"

namespace clawplan {

class ComputePool;  // clawplan/compute/compute_pool.h

struct PositionRange {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // metres, inclusive
};

// nms_min_distance_m for "no minimum distance between reported poses":
// positive (0 means the default, stroke_m) and below any real distance.
inline constexpr double kNoMinimumSeparation = 1e-300;

enum class PlannerFootprint { kOccupancy = 0, kBoundingBox = 1 };
const char* PlannerFootprintName(PlannerFootprint footprint);  // "occupancy", "bounding_box"

struct PosePlannerOptions {
  // Claw centres searched; default: the x-y bounding box of the points.
  std::optional<PositionRange> position_range;
  // Grid step of the centres (metres, > 0); 0 (default) = stroke_m / 8.
  double position_step_m = 0;
  // Yaws searched: yaw_min_rad + k * yaw_step_rad <= yaw_max_rad (radians,
  // within [-pi, pi], min <= max; step > 0, used only when max > min).
  // Default yaw 0 only: the upper claw must face up the wall.
  double yaw_min_rad = 0;
  double yaw_max_rad = 0;
  double yaw_step_rad = 0.08726646259971647;  // 5 degrees
  // Lateral tolerance of a hook's path (metres, >= 0); 0 (default) = the
  // hook tip radius. (A value 0 cannot be asked for; use a tiny one.)
  double lateral_tolerance_m = 0;
  // Hooks the upper and the lower claw must each catch (>= 1). ASSUMPTION: 1.
  int min_longitudinal_hooks = 1;
  // Holding force must exceed weight * safety_factor (>= 1, finite).
  // ASSUMPTION: 2.
  double safety_factor = 2.0;
  // Keep poses whose hook paths leave the scanned area, flagged.
  bool allow_partial_coverage = false;
  // Occupancy cell of the coverage test and of the occupancy footprint
  // (metres, >= 0); 0 (default) = twice the mean point spacing
  // sqrt(bounding-box area / points), coarsened when the grid would exceed
  // ~2^24 cells. The cell used is reported in the summary.
  double coverage_cell_m = 0;
  // Footprint of the claw-scale scan's contacts (spec step 5): kOccupancy
  // (default) also drops contacts within r (1 - tau) of an empty cell of the
  // same occupancy grid as the coverage test (holes, ragged edges: no hook
  // catches over missing data); kBoundingBox is the bounding-box rule alone
  // (the answers of the planner before the occupancy footprint, bit for
  // bit). Fine patches always use the occupancy footprint.
  PlannerFootprint footprint = PlannerFootprint::kOccupancy;
  // Poses returned (>= 1) and their minimum centre distance (metres, >= 0);
  // nms_min_distance_m 0 (default) = stroke_m; a negative value is invalid.
  // kNoMinimumSeparation keeps poses at any distance (what the API's and
  // the CLI's "min separation 0" mean).
  int top_k = 5;
  double nms_min_distance_m = 0;
  // Also return the best infeasible poses (after every feasible one).
  bool return_infeasible = false;
  // Multi-scale plans (PlanningScene with fine patches): a pose is feasible
  // when P(feasible) >= this (in (0, 1]); exact answers have P 0 or 1.
  double min_feasible_probability = 0.5;
  // Occupancy cell of the fine patches' footprint (metres, >= 0); 0
  // (default) = twice each patch's mean point spacing.
  double fine_patch_cell_m = 0;
  // Slope bins of the catch model (catch_model.h): step and range, radians.
  double catch_model_slope_step_rad = 0.04363323129985824;  // 2.5 degrees
  double catch_model_max_slope_rad = 1.0471975511965976;    // 60 degrees
  // Limit on searched poses (centres x yaws), >= 1; more is RESOURCE_EXHAUSTED.
  std::size_t max_poses = 20'000'000;
  // Discriminator threads (0 = the usable cores) and relative tolerance.
  int num_threads = 0;
  // Not owned; when set, extra threads are borrowed from it (see
  // DiscriminatorOptions::compute_pool).
  ComputePool* compute_pool = nullptr;
  double discriminator_tolerance = 1e-9;
  // Polled between stages and yaws; true stops with CANCELLED.
  std::function<bool()> should_stop;
};

// OK, or INVALID_ARGUMENT naming the bad field (see each field above).
Status ValidatePosePlannerOptions(const PosePlannerOptions& options);

// Where a hook's answer comes from.
enum class CatchSource {
  kScan = 0,       // exact: the claw-scale scan (single-cloud plans: always)
  kFinePatch = 1,  // exact: a fine patch holds the path up to the catch (or all of it)
  kModel = 2,      // estimated: the catch model for the path outside the fine patches
};
const char* CatchSourceName(CatchSource source);  // "scan", "fine_patch", "model"

struct HookResult {
  int hook = 0;                                       // index in the row
  Eigen::Vector2d rest_xy = Eigen::Vector2d::Zero();  // wall frame, metres
  bool path_covered = true;
  // Exact catch (source kScan or kFinePatch): caught?, where, travel, theta.
  // For kModel, contact.caught is false unless a fine patch further along
  // the path catches for sure (then travel is where, an upper bound).
  HookCatch contact;
  double stroke_reserve_m = 0;  // stroke - travel (0 if not caught)
  double angle_margin_rad = 0;  // (pi/2 - theta) - theta_min (0 if not caught)
  bool self_locking = false;    // Eq. 1 (false if not caught)
  CatchSource source = CatchSource::kScan;
  int fine_patch = -1;  // index into PlanningScene.fine_patches, kFinePatch (or the sure catch)
  // P(catch within stroke): 1 or 0 for exact answers; for kModel, with its
  // 95 % interval, the share of those catches expected to self-lock, and
  // the travel the model was applied over (metres).
  double catch_probability = 0;
  double catch_probability_low = 0, catch_probability_high = 0;
  double locking_share = 0;
  double model_travel_m = 0;
  bool extrapolated = false;  // a macro slope beyond the model's bins
};

struct SecondaryClawResult {
  SecondaryClawId id = SecondaryClawId::kUpper;
  Eigen::Vector2d drag_wall = Eigen::Vector2d::Zero();  // unit, wall frame
  std::vector<HookResult> hooks;
  int caught_hooks = 0;        // exact catches
  int locking_hooks = 0;
  double holding_force_n = 0;  // H_c of holding_force.h (expected, multi-scale)
  // Sum of the hooks' P(catch), and P(at least min_longitudinal_hooks catch)
  // (row_catch.h); integers and 0 / 1 for exact answers.
  double expected_caught_hooks = 0;
  double enough_hooks_probability = 0;
  double any_hook_probability = 0;  // P(at least one catches)
};

struct ClawPose {
  double x_m = 0, y_m = 0, yaw_rad = 0;    // claw centre and yaw, wall frame
  int column = 0, row = 0, yaw_index = 0;  // grid indices (the tie key)
  bool feasible = false;
  bool partial_coverage = false;
  int claws_catching = 0;
  int caught_hooks = 0;
  double min_stroke_reserve_m = 0;  // over caught hooks; 0 if none
  double min_angle_margin_rad = 0;  // over caught hooks; 0 if none
  HoldingEstimate holding;  // expected, for multi-scale plans
  std::array<SecondaryClawResult, kSecondaryClawCount> claws;
  std::string infeasible_reason;  // empty when feasible
  // P(feasible): upper and lower claws each catch enough hooks and the
  // holding force given that exceeds weight x safety factor (0 or 1 for
  // exact answers); hooks answered by the catch model.
  double feasible_probability = 0;
  int estimated_hooks = 0;
};

struct PosePlannerSummary {
  std::size_t contacts = 0;          // of the claw-scale scan, after the footprint
  PlannerFootprint footprint = PlannerFootprint::kOccupancy;
  double occupancy_cell_m = 0;       // the coverage and footprint cell used
  std::size_t footprint_dropped_contacts = 0;  // by the occupancy footprint
  std::size_t poses_searched = 0;   // grid centres x yaws
  std::size_t poses_covered = 0;    // full coverage
  std::size_t poses_evaluated = 0;  // swept (covered, or partial when allowed)
  std::size_t feasible_poses = 0;
  int yaws = 0;
  double position_step_m = 0, lateral_tolerance_m = 0, nms_min_distance_m = 0;
  // Multi-scale plans: fine patches, their contacts, the catch model.
  std::size_t fine_patches = 0;
  std::size_t fine_patch_points = 0;
  std::size_t fine_patch_contacts = 0;
  double fine_patch_cell_m = 0;  // occupancy cell used (largest over patches)
  CatchModelSummary catch_model;
  double fine_patches_s = 0;  // FindContacts and grasp tests on the patches
  double catch_model_s = 0;
  double contacts_s = 0;  // FindContacts (0 when contacts were given)
  double grasp_s = 0;     // all EvaluateGrasp calls
  double sweep_s = 0;     // index building, coverage, sweeps, ranking
  double total_s = 0;
  // Why no feasible pose exists; empty when there is one.
  std::string reason;
};

struct PosePlan {
  std::vector<ClawPose> poses;  // best first
  PosePlannerSummary summary;
};

// The planner above. Errors (as values): INVALID_ARGUMENT for a bad claw or
// bad options (field named) or bad points (as FindContacts), RESOURCE_EXHAUSTED
// beyond max_poses, CANCELLED when should_stop says so.
Result<PosePlan> PlanClawPoses(PointsView points, const ClawModel& claw,
                               const PosePlannerOptions& options);

// Same, reusing `contacts` found on `points` by FindContacts with
// hook_radius_m == claw.hook_tip_radius_m (a precondition not checked).
Result<PosePlan> PlanClawPosesWithContacts(PointsView points, const ContactSet& contacts,
                                           const ClawModel& claw,
                                           const PosePlannerOptions& options);

// A fine patch: micrometre-spaced points of a small area (a laser
// profiler's few mm^2 under an arm), in the coordinates of the claw-scale
// scan (same wall frame, same origin).
struct FinePatch {
  std::string name;  // names the patch in messages
  PointsView points;
};

// What a multi-scale plan plans on: one claw-scale scan (any spacing) and
// zero or more fine patches inside it.
struct PlanningScene {
  PointsView claw_scale;
  std::vector<FinePatch> fine_patches;
  // Contacts already found on claw_scale (as PlanClawPosesWithContacts),
  // or null to find them.
  const ContactSet* claw_scale_contacts = nullptr;
};

// The multi-scale planner (docs/multiscale.md). Without fine patches it is
// PlanClawPoses / PlanClawPosesWithContacts on claw_scale, bit for bit.
// With fine patches:
//  - each patch is discriminated once (FindContacts, occupancy footprint of
//    cell fine_patch_cell_m); the part of a hook path whose band (lateral
//    tolerance + 2 r on either side) lies in a patch is swept exactly on it;
//    a hook that catches there before leaving any patch, or whose whole path
//    lies in patches, is exact (kFinePatch);
//  - the rest of every path is answered by the catch model learned from all
//    patches (catch_model.h) along the claw-scale surface's slope
//    (slope_field.h): P(catch) = 1 - exp(-sum lambda(slope) ds) (kModel);
//    a catch on the claw-scale scan itself stays exact (kScan);
//  - per secondary claw P(enough hooks) (row_catch.h), and per pose
//    P(feasible) = P(upper enough) P(lower enough) [H | both > W x SF],
//    where H | both uses the expected locking share of each claw; poses rank
//    by P(feasible), coverage, expected claws catching, expected caught
//    hooks, reserve, margin, expected holding force, tie key.
// Errors: as PlanClawPoses, and INVALID_ARGUMENT naming the patch for a
// patch with fewer than 3 points or non-finite ones, outside the claw-scale
// scan's bounding box, overlapping another patch, or with no two points
// within 2 r (too coarse for the tip radius).
Result<PosePlan> PlanClawPoses(const PlanningScene& scene, const ClawModel& claw,
                               const PosePlannerOptions& options);

}  // namespace clawplan
