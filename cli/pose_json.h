// The JSON of one planned claw pose, as `grasp_client plan --json` writes
// each entry of "poses": the pose (centre, yaw, feasibility, holding), and
// per secondary claw its figures and every hook (rest, coverage, catch).
// Built from the planner's own ClawPose (clawplan/claw/pose_planner.h);
// lengths in metres, angles in degrees. Its own small library
// (clawplan_pose_json: core + nlohmann_json) so that any tool holding a
// ClawPose can write the same document.
#pragma once

#include <nlohmann/json.hpp>

#include "clawplan/claw/pose_planner.h"

namespace clawplan::cli {

// Per secondary claw: the largest travel and the smallest angle margin over
// its caught hooks (0 when none), as the ranking and the JSON report them.
struct ClawFigures {
  double max_travel_m = 0, min_margin_rad = 0;
};
ClawFigures ClawFiguresOf(const SecondaryClawResult& claw);

// The pose's document, "rank" = `rank` (1 = best).
nlohmann::json PlannedPoseJson(const ClawPose& pose, int rank);

}  // namespace clawplan::cli
