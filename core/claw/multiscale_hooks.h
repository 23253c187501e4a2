// The fine-patch and catch-model part of a multi-scale plan
// (pose_planner.h, PlanClawPoses(PlanningScene)): what every pose shares,
// and the answer of one hook whose path the claw-scale scan does not catch.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "clawplan/claw/claw_model.h"
#include "clawplan/claw/hook_sweep.h"
#include "clawplan/claw/pose_planner.h"
#include "clawplan/discriminator/occupancy_grid.h"
#include "clawplan/multiscale/band_coverage.h"
#include "clawplan/multiscale/catch_model.h"
#include "clawplan/multiscale/slope_field.h"

namespace clawplan {

struct MultiScaleSearch {
  struct Patch {
    std::string name;
    std::unique_ptr<OccupancyGrid> occupancy;  // the patch's footprint (stable address)
    BandCoverage band;                         // over *occupancy, radius `band` below
    Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();  // x-y box
    // [yaw][claw]: the exact grasp test of the patch along the drag.
    std::vector<std::array<HookSweepIndex, kSecondaryClawCount>> index;
  };
  std::vector<Patch> patches;
  SlopeField slopes;
  CatchModel model;  // directions yaw * kSecondaryClawCount + claw
  // [yaw][claw]: mean pairwise catch correlation of the claw's hook row.
  std::vector<std::array<double, kSecondaryClawCount>> row_correlation;
  double band = 0;  // lateral tolerance + 2 r: a path is in a patch when this band is
};

// Answers hook `hr` of secondary claw `claw` at yaw index `yaw` (its rest
// position and drag `drag` in the wall frame) from the fine patches and the
// model, as pose_planner.h describes; `hr.contact` must hold the claw-scale
// scan's sweep (a catch there is kept as exact, source kScan).
void AnswerHookMultiScale(const MultiScaleSearch& multi, const ClawModel& claw, double tol,
                          int yaw, int claw_index, const Eigen::Vector2d& drag, HookResult& hr);

}  // namespace clawplan
