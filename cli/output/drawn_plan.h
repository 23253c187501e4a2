// What the SVG top view (graspability_svg.h) draws of a claw plan: ranked
// claw poses with each hook's path and answer, and the fine patches the plan
// used. Plain data; the writer checks it (see WriteGraspabilitySvg).
//
// Coordinates: a pose's and its hooks' are those of the analysed patch's
// points (metres, relative to the analysed patch's origin); a fine patch's
// points are relative to its own origin like any PointPatch (absolute =
// origin + point). The writer places both by their absolute position.
// z is ignored everywhere.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "clawplan/point_patch.h"
#include "cli/output/graspable_sets.h"

namespace clawplan {

// One hook of a drawn pose: its path and what the planner answers for it.
struct DrawnHook {
  enum class Kind {
    kExactCatch,  // caught for sure, found on a scan or fine patch: a dot at catch_point
    kExactMiss,   // no catch within the stroke, exactly
    kEstimated,   // the catch model's answer: P(catch) = probability
  };
  Eigen::Vector3d rest = Eigen::Vector3d::Zero();  // rest position
  Eigen::Vector3d end = Eigen::Vector3d::Zero();   // end of stroke
  Kind kind = Kind::kExactMiss;
  Eigen::Vector3d catch_point = Eigen::Vector3d::Zero();  // kExactCatch: where it caught
  double probability = 0;                                 // kEstimated: P(catch), in [0, 1]
};

// One claw pose to draw.
struct DrawnPose {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // claw centre
  double yaw_rad = 0;  // counter-clockwise; yaw 0 draws the axes along x and y
  std::vector<DrawnHook> hooks;
  // The label ("#rank", 1 = best); also the group's id ("pose-rank"), so
  // keep ranks distinct.
  int rank = 1;
  // Shown in the label's tooltip; an infeasible pose's cross is dashed.
  bool feasible = true;
  double feasible_probability = 1;  // P(feasible), in [0, 1]
};

// A fine patch to outline on the main plot and to show zoomed in an inset.
struct DrawnFinePatch {
  std::string name;                   // labels the outline and the inset
  const PointPatch* patch = nullptr;  // not owned; non-empty, finite
  // Its graspable points per drag direction (indices into *patch); set k is
  // drawn in the colour of direction k of the main plot.
  std::vector<DirectionPoints> graspable;
};

}  // namespace clawplan
