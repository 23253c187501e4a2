#include "claw/pose_evaluation.h"

#include <algorithm>
#include <cmath>

#include "clawplan/claw/holding_force.h"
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
      ++out.caught_hooks;
      if (hr.self_locking) ++out.locking_hooks;
      if (first_reserve) {
        pose.min_stroke_reserve_m = hr.stroke_reserve_m;
        pose.min_angle_margin_rad = hr.angle_margin_rad;
        first_reserve = false;
      } else {
        pose.min_stroke_reserve_m = std::min(pose.min_stroke_reserve_m, hr.stroke_reserve_m);
        pose.min_angle_margin_rad = std::min(pose.min_angle_margin_rad, hr.angle_margin_rad);
      }
    }
    counts[k] = {out.caught_hooks, out.locking_hooks, out.drag_wall};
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
}

}  // namespace

void EvaluatePoseInto(const PoseSearch& search, const PoseCoverage& coverage,
                      const PosePlannerOptions& options, int yaw, int row, int col,
                      ClawPose& pose) {
  StartPose(search, yaw, row, col, pose);
  PlaceHooks(search, coverage, yaw, pose);
  if (pose.partial_coverage && !options.allow_partial_coverage) return;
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
