// Evaluation of one claw pose of the planner's search (pose_planner.h,
// steps 3 to 5): hook paths and their coverage, the sweep of every hook,
// the holding force and feasibility.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "claw/multiscale_hooks.h"
#include "claw/pose_coverage.h"
#include "clawplan/claw/claw_model.h"
#include "clawplan/claw/hook_sweep.h"
#include "clawplan/claw/pose_planner.h"

namespace clawplan {

// The search every pose of a plan shares: the grid, the yaws, the grasp
// index per yaw and secondary claw, the claw's hook geometry.
struct PoseSearch {
  explicit PoseSearch(const ClawModel& c) : claw(c) {}
  const ClawModel& claw;
  double step = 0, tol = 0, nms = 0;  // effective grid step, lateral tolerance, NMS distance
  PositionRange range;                // centres: x_min + i * step, y_min + j * step
  std::vector<double> yaws;
  std::size_t nx = 0, ny = 0;
  // [yaw][claw]
  std::vector<std::array<HookSweepIndex, kSecondaryClawCount>> index;
  // Hook rest offsets in the claw frame, per claw.
  std::array<std::vector<Eigen::Vector2d>, kSecondaryClawCount> rest;
  std::array<Eigen::Vector2d, kSecondaryClawCount> drag;  // claw frame, unit
  double reach = 0;  // max |rest| + stroke: every hook path within this of the centre
  // Fine patches and the catch model of a multi-scale plan; null otherwise.
  const MultiScaleSearch* multi = nullptr;

  // The centre of grid column `col`, row `row`.
  Eigen::Vector2d Centre(int col, int row) const {
    return Eigen::Vector2d(range.x_min + col * step, range.y_min + row * step);
  }
};

// Evaluates the pose (yaw index, row, column) of `search` fully into `pose`,
// whose vectors are reused (no allocation once sized): coverage of every
// hook path; unless the pose is partial and options.allow_partial_coverage
// is false (then the pose is left after coverage, infeasible), every
// hook's sweep, the holding estimate, and feasibility with its reason.
void EvaluatePoseInto(const PoseSearch& search, const PoseCoverage& coverage,
                      const PosePlannerOptions& options, int yaw, int row, int col, ClawPose& pose);

// The same into a new pose.
ClawPose EvaluatePose(const PoseSearch& search, const PoseCoverage& coverage,
                      const PosePlannerOptions& options, int yaw, int row, int col);

}  // namespace clawplan
