// Fine patches of a multi-scale plan on their way to the planner.
//
// A robot sends one claw-scale scan and zero or more fine patches
// (µm-spaced scans of a few mm^2) of the same wall, all in one frame. The
// claw-scale scan goes through the analysis pipeline (analysis.h: wall
// frame, crop, resample); the fine patches go through the same wall frame
// only (they are not cropped or resampled: they are the data that resolves
// the hook tips), and are then expressed relative to the analysed cloud's
// origin, so that the planner (PlanClawPoses(PlanningScene),
// claw/pose_planner.h) compares their points with the analysed cloud's
// directly.
#pragma once

#include <string>
#include <vector>

#include "clawplan/claw/pose_planner.h"
#include "clawplan/pipeline/analysis.h"
#include "clawplan/point_patch.h"
#include "clawplan/status.h"

namespace clawplan {

struct NamedFinePatch {
  std::string name;  // may be empty; messages say "fine_patches[i] ('name')"
  PointPatch patch;  // absolute = origin + point, in the claw-scale scan's input frame
};

// Applies report.wall_frame (when the analysis estimated one) to every
// patch, then moves each patch's origin to report.analysed.origin (absolute
// positions are kept, up to rounding). INVALID_ARGUMENT naming the patch
// when its origin or points are not finite.
Status PlaceFinePatches(const AnalysisReport& report, std::vector<NamedFinePatch>& patches);

// The planning scene of the analysed cloud and `patches` (views: both must
// outlive the scene), with the analysis's contacts when `reuse_contacts`.
PlanningScene MakePlanningScene(const AnalysisReport& report,
                                const std::vector<NamedFinePatch>& patches, bool reuse_contacts);

}  // namespace clawplan
