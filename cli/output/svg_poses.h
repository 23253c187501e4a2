// The pose layer of the SVG top view (graspability_svg.h): ranked claw
// poses, each hook's path coloured by its answer, the rank labels, and the
// legend of those colours. The element ids and classes are documented in
// graspability_svg.h.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cli/output/drawn_plan.h"
#include "cli/output/graspable_sets.h"
#include "cli/output/svg_plot.h"

namespace clawplan::svg {

// An exact catch: its path and its dot. An exact miss: its path, thin.
inline constexpr Rgb kCatchColour = {31, 79, 255, "blue"};
inline constexpr Rgb kMissColour = {120, 120, 120, "grey"};

// The colour of an estimated hook of P(catch) = p (clamped to [0, 1]): an
// orange-red ramp from light (0) to dark red (1), kProbabilityRampStops
// evenly spaced control points, linear between. Nothing on it is blue, grey
// or on the height ramp.
inline constexpr int kProbabilityRampStops = 6;
Rgb ProbabilityColour(double p);

// A hook to draw, with its pose's rank and its index in DrawnPose::hooks
// (for its tooltip).
struct HookRef {
  const DrawnHook* hook = nullptr;
  int rank = 0;
  std::size_t index = 0;
};

// Appends the hooks' elements, in this order: one white "hook-halo" path
// under the estimated and caught ones, one thin grey "hook-miss" path of the
// exact misses, one "hook-estimated" path per estimated hook (ramp colour,
// with a <title> "pose #R, hook H: estimated P(catch) = 0.42"), one blue
// "hook-catch" path of the exact catches' paths, then their dots ("catch-halo" and
// "catch-dot", zero-length subpaths with round caps). A class whose set is
// empty is left out. `offset` is added to every hook coordinate to give the
// view's coordinates. The caller opens a group with fill="none" and
// stroke-linecap="round".
void AppendHooks(std::string& body, const std::vector<HookRef>& hooks, const PlotView& view,
                 const Eigen::Vector2d& offset);

// Appends <g id="poses"> (one group per pose, worst rank first) and then
// <g id="pose-labels"> (one label per pose, worst first), as documented in
// graspability_svg.h. Pose coordinates are the view's.
void AppendPoses(std::string& body, const std::vector<DrawnPose>& poses, const PlotView& view);

// Appends <g id="pose-legend">: a line per answer kind and the ramp, one
// line every 20 px below y. Returns the y of the last line.
double AppendPoseLegend(std::string& body, double y, std::size_t n_poses);

}  // namespace clawplan::svg
