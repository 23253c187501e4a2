#include "claw/pose_evaluation.h"

#include <algorithm>
#include <cmath>

#include "clawplan/claw/holding_force.h"
#include "clawplan/multiscale/row_catch.h"
#include "clawplan/number_text.h"

namespace clawplan {
namespace {

// Clears the pose's results and places it: centre, yaw, grid indices.
void StartPose(const PoseSearch& search, int yaw, int row, int col, ClawPose& pose) {
  pose.feasible = false;
  pose.partial_coverage = false;
  pose.claws_catching = 0;
  pose.caught_hooks = 0;
  pose.min_stroke_reserve_m = 0;
  pose.min_angle_margin_rad = 0;
  pose.holding = HoldingEstimate{};
  pose.infeasible_reason.clear();
  pose.feasible_probability = 0;
  pose.estimated_hooks = 0;
  pose.x_m = search.range.x_min + col * search.step;
  pose.y_m = search.range.y_min + row * search.step;
  pose.yaw_rad = search.yaws[yaw];
  pose.column = col;
  pose.row = row;
  pose.yaw_index = yaw;
}

// Resets every secondary claw's result and places its hooks (rest position
// in the wall frame); marks each hook path covered or not, and the pose
// partial when one is not.
void PlaceHooks(const PoseSearch& search, const PoseCoverage& coverage, int yaw, ClawPose& pose) {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  const Eigen::Vector2d centre(pose.x_m, pose.y_m);
  auto rotate = [&](const Eigen::Vector2d& v) {
    return Eigen::Vector2d(c * v.x() - s * v.y(), s * v.x() + c * v.y());
  };
  const bool all_covered = coverage.Square(centre, search.reach);
  for (int k = 0; k < kSecondaryClawCount; ++k) {
    SecondaryClawResult& out = pose.claws[k];
    out.id = static_cast<SecondaryClawId>(k);
    out.drag_wall = search.index[yaw][k].drag();
    out.caught_hooks = 0;
    out.locking_hooks = 0;
    out.holding_force_n = 0;
    out.expected_caught_hooks = 0;
    out.enough_hooks_probability = 0;
    out.any_hook_probability = 0;
    out.hooks.resize(search.rest[k].size());
    for (std::size_t h = 0; h < search.rest[k].size(); ++h) {
      HookResult& hr = out.hooks[h];
      hr = HookResult{};
      hr.hook = static_cast<int>(h);
      hr.rest_xy = centre + rotate(search.rest[k][h]);
      hr.path_covered =
          all_covered ||
          coverage.Segment(hr.rest_xy, hr.rest_xy + search.claw.stroke_m * out.drag_wall);
      if (!hr.path_covered) pose.partial_coverage = true;
    }
  }
}

// Counts the exact catch `hr` into its claw's caught and locking hooks and
// the pose's minimum reserve and margin (`first` until the first catch).
void CountExactCatch(const HookResult& hr, bool& first, SecondaryClawResult& out,
                     ClawPose& pose) {
  ++out.caught_hooks;
  if (hr.self_locking) ++out.locking_hooks;
  if (first) {
    pose.min_stroke_reserve_m = hr.stroke_reserve_m;
    pose.min_angle_margin_rad = hr.angle_margin_rad;
    first = false;
  } else {
    pose.min_stroke_reserve_m = std::min(pose.min_stroke_reserve_m, hr.stroke_reserve_m);
    pose.min_angle_margin_rad = std::min(pose.min_angle_margin_rad, hr.angle_margin_rad);
  }
}

// Sweeps every hook of the placed pose: catches, reserves, margins,
// self-locking, the per-claw and pose counts and the minimum reserve and
// margin over all caught hooks. Returns the catch counts per claw.
std::array<ClawCatchCount, kSecondaryClawCount> SweepHooks(const PoseSearch& search, int yaw,
                                                           ClawPose& pose) {
  const ClawModel& claw = search.claw;
  std::array<ClawCatchCount, kSecondaryClawCount> counts;
  bool first_reserve = true;
  for (int k = 0; k < kSecondaryClawCount; ++k) {
    SecondaryClawResult& out = pose.claws[k];
    const HookSweepIndex& index = search.index[yaw][k];
    for (HookResult& hr : out.hooks) {
      hr.contact = index.Sweep(hr.rest_xy, claw.stroke_m, search.tol);
      if (!hr.contact.caught) continue;
      hr.stroke_reserve_m = claw.stroke_m - hr.contact.travel_m;
      hr.angle_margin_rad = AngleMargin(hr.contact.theta_rad, claw.theta_min_rad);
      hr.self_locking = IsSelfLocking(hr.contact.theta_rad, claw.friction_coefficient,
                                      claw.grasp_force_angle_rad);
      CountExactCatch(hr, first_reserve, out, pose);
    }
    counts[k] = {out.caught_hooks, out.locking_hooks, out.drag_wall};
    for (HookResult& hr : out.hooks) {
      hr.catch_probability = hr.catch_probability_low = hr.catch_probability_high =
          hr.contact.caught ? 1 : 0;
      hr.locking_share = hr.self_locking ? 1 : 0;
    }
    out.expected_caught_hooks = out.caught_hooks;
    out.any_hook_probability = out.caught_hooks > 0 ? 1 : 0;
    pose.caught_hooks += out.caught_hooks;
    if (out.caught_hooks > 0) ++pose.claws_catching;
  }
  return counts;
}

// Feasibility of the swept pose (pose_planner.h, step 5), or the reason it
// is not feasible.
void JudgeFeasibility(const PosePlannerOptions& options, ClawPose& pose) {
  const int need = options.min_longitudinal_hooks;
  const int upper = pose.claws[0].caught_hooks, lower = pose.claws[1].caught_hooks;
  const double required = pose.holding.weight_n * options.safety_factor;
  if (upper < need && lower < need) {
    pose.infeasible_reason = "neither the upper nor the lower claw catches enough hooks";
  } else if (upper < need) {
    pose.infeasible_reason = "the upper claw catches too few hooks";
  } else if (lower < need) {
    pose.infeasible_reason = "the lower claw catches too few hooks";
  } else if (!(pose.holding.holding_force_n > required)) {
    pose.infeasible_reason = "holding force " + NumberTextDigits(pose.holding.holding_force_n, 6) +
                             " N does not exceed weight x safety factor " +
                             NumberTextDigits(required, 6) + " N";
  } else {
    pose.feasible = true;
  }
  pose.feasible_probability = pose.feasible ? 1 : 0;
  for (SecondaryClawResult& c : pose.claws) {
    c.enough_hooks_probability = c.caught_hooks >= need ? 1 : 0;
  }
}

// Multi-scale: every hook answered from the claw-scale scan, the fine
// patches and the catch model; exact counts, expectations and
// probabilities per claw; the expected holding force; P(feasible) and
// feasibility (pose_planner.h, PlanClawPoses(PlanningScene)).
void SweepHooksMultiScale(const PoseSearch& search, const PosePlannerOptions& options, int yaw,
                          ClawPose& pose) {
  const ClawModel& claw = search.claw;
  const MultiScaleSearch& multi = *search.multi;
  const int need = options.min_longitudinal_hooks;
  std::array<double, kSecondaryClawCount> expected_force{}, locking_share{};
  std::array<Eigen::Vector2d, kSecondaryClawCount> drags;
  thread_local std::vector<double> p;
  bool first_reserve = true;
  for (int k = 0; k < kSecondaryClawCount; ++k) {
    SecondaryClawResult& out = pose.claws[k];
    drags[k] = out.drag_wall;
    const HookSweepIndex& index = search.index[yaw][k];
    p.clear();
    double sum_p = 0, sum_lock = 0;
    for (HookResult& hr : out.hooks) {
      hr.contact = index.Sweep(hr.rest_xy, claw.stroke_m, search.tol);
      AnswerHookMultiScale(multi, claw, search.tol, yaw, k, out.drag_wall, hr);
      p.push_back(hr.catch_probability);
      sum_p += hr.catch_probability;
      sum_lock += hr.catch_probability * hr.locking_share;
      if (hr.source == CatchSource::kModel) ++pose.estimated_hooks;
      if (!hr.contact.caught || hr.source == CatchSource::kModel) continue;
      CountExactCatch(hr, first_reserve, out, pose);
    }
    const double rho = multi.row_correlation[static_cast<std::size_t>(yaw)][k];
    out.expected_caught_hooks = sum_p;
    out.any_hook_probability = ProbabilityAtLeast(p, rho, 1);
    out.enough_hooks_probability = ProbabilityAtLeast(p, rho, need);
    locking_share[k] = sum_p > 0 ? sum_lock / sum_p : 0;
    expected_force[k] = claw.driving_force_n * out.any_hook_probability * locking_share[k];
    pose.caught_hooks += out.caught_hooks;
    if (out.caught_hooks > 0) ++pose.claws_catching;
  }
  pose.holding = HoldingFromClawForces(claw, expected_force, drags);
  for (int k = 0; k < kSecondaryClawCount; ++k) pose.claws[k].holding_force_n = expected_force[k];

  // Holding force given that the upper and the lower claw catch enough.
  std::array<double, kSecondaryClawCount> given = expected_force;
  given[0] = claw.driving_force_n * locking_share[0];
  given[1] = claw.driving_force_n * locking_share[1];
  const HoldingEstimate both = HoldingFromClawForces(claw, given, drags);
  const double required = both.weight_n * options.safety_factor;
  const bool strong = both.holding_force_n > required;
  const double up = pose.claws[0].enough_hooks_probability;
  const double lo = pose.claws[1].enough_hooks_probability;
  pose.feasible_probability = strong ? up * lo : 0;
  pose.feasible = pose.feasible_probability >= options.min_feasible_probability;
  if (pose.feasible) return;
  if (!strong && up > 0 && lo > 0) {
    pose.infeasible_reason = "holding force " + NumberTextDigits(both.holding_force_n, 6) +
                             " N (with the upper and lower claws catching) does not exceed "
                             "weight x safety factor " +
                             NumberTextDigits(required, 6) + " N";
  } else {
    pose.infeasible_reason = "P(feasible) " + NumberTextDigits(pose.feasible_probability, 3) +
                             " is below " + NumberTextDigits(options.min_feasible_probability, 3) +
                             " (P(enough hooks): upper " + NumberTextDigits(up, 3) + ", lower " +
                             NumberTextDigits(lo, 3) + ")";
  }
}

}  // namespace

void EvaluatePoseInto(const PoseSearch& search, const PoseCoverage& coverage,
                      const PosePlannerOptions& options, int yaw, int row, int col,
                      ClawPose& pose) {
  StartPose(search, yaw, row, col, pose);
  PlaceHooks(search, coverage, yaw, pose);
  if (pose.partial_coverage && !options.allow_partial_coverage) return;
  if (search.multi != nullptr) {
    SweepHooksMultiScale(search, options, yaw, pose);
    return;
  }
  const std::array<ClawCatchCount, kSecondaryClawCount> counts = SweepHooks(search, yaw, pose);
  pose.holding = EstimateHolding(search.claw, counts);
  for (int k = 0; k < kSecondaryClawCount; ++k) {
    pose.claws[k].holding_force_n = pose.holding.claw_force_n[k];
  }
  JudgeFeasibility(options, pose);
}

ClawPose EvaluatePose(const PoseSearch& search, const PoseCoverage& coverage,
                      const PosePlannerOptions& options, int yaw, int row, int col) {
  ClawPose pose;
  EvaluatePoseInto(search, coverage, options, yaw, row, col, pose);
  return pose;
}

}  // namespace clawplan
