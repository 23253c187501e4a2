// Top-view SVG of an analysed patch and its graspable points, in the style
// of Figs. 12-14 of Xu et al. (2020), optionally with a claw plan on top:
// ranked claw poses, each hook's answer, and the fine patches it used.
//
// The drawing (x to the right, y UP: the SVG y axis is flipped) shows:
//  * every analysed point as a small dot coloured by its height z on a
//    viridis-like ramp (dark purple = lowest, yellow = highest); dots are
//    drawn lowest first, so higher points lie on top as seen from above;
//  * per drag direction, every graspable point as a filled triangle pointing
//    along the drag direction's xy projection (a square when that projection
//    is zero, e.g. drag (0,0,-1)), in DirectionColour(k) (graspable_sets.h)
//    with a thin outline;
//  * a title, a scale bar (µm, mm or m), a horizontal colour bar with the
//    absolute z range in µm, a note on how many height dots are drawn, and a
//    legend line per direction: "drag (0,-1,0): 123 points".
// The view is the bounding box of the points' x and y. Without poses and
// fine patches nothing else is drawn.
//
// With claw poses (SvgOptions::poses, e.g. from the pose planner) the
// graspable ground becomes a light layer and the poses read on top:
//  * the height dots are drawn at opacity 0.55, the markers smaller, pale
//    (fill-opacity 0.4) and without outline;
//  * each pose: its claw cross (the two axes through the centre, rotated by
//    the yaw; dashed for an infeasible pose) and each hook's path (rest to
//    end of stroke) coloured by its answer: an exact catch is a blue path
//    with a solid blue dot at the catch point, an exact miss a thin grey
//    path, an estimated hook a thicker path on a light-orange (P(catch) 0)
//    to dark-red (1) ramp with "P(catch) = 0.42" in its tooltip;
//  * poses are drawn worst rank first, so that #1 lies on top, and then all
//    rank labels ("#1", bold, white halo; tooltip "pose #1: feasible,
//    P(feasible) = 0.83") over every pose;
//  * a legend of these colours below the direction legend.
// With fine patches (SvgOptions::fine_patches): each patch's bounding box is
// outlined (dashed, at least 4 px) on the main plot with its name, and below
// the legend an inset per patch shows it zoomed: its own height dots
// (coloured over its own z range), its graspable markers (both light as above
// when there are poses), the hooks whose path crosses its bounding box (as
// above, clipped to the inset), its scale bar and a caption.
// Positions: the analysed patch, the poses and the hooks use coordinates
// relative to the analysed patch's origin, each fine patch relative to its
// own; everything is placed by its absolute position (origin + point).
//
// Structure (stable, for tools and tests): the file starts with "<svg";
// coordinates are rounded to 0.1 px; in document order:
//  <g id="heights">      one <path> per colour bucket, each dot a zero-length
//                        "M x yh0" subpath with round caps (opacity="0.55"
//                        on the group with poses);
//  <g id="graspable">    <path id="markers-k"> per direction k, one "M"
//                        subpath per marker (with poses: fill-opacity="0.40"
//                        stroke="none");
//  <g id="fine-patches"> per fine patch k: <rect class="fine-patch-halo">,
//                        <rect id="fine-patch-k" class="fine-patch-outline">,
//                        <text class="fine-patch-label-halo"> and <text
//                        class="fine-patch-label"> (its name);
//  <g id="poses">        per pose, worst first: <g id="pose-RANK" class="pose">
//                        (class "pose infeasible" when not feasible) holding
//                        <path class="claw-cross-halo">, <path
//                        class="claw-cross">, then its hooks: <path
//                        class="hook-halo"> (under the estimated and caught
//                        paths), <path class="hook-miss"> (the exact misses),
//                        <path class="hook-estimated"
//                        stroke="ramp colour"><title>...</title></path> per
//                        estimated hook, <path class="hook-catch"> (the exact
//                        catches' paths), <path class="catch-halo"> and <path
//                        class="catch-dot"> (one "M x yh0" dot per catch); a
//                        path whose set is empty is left out;
//  <g id="pose-labels">  per pose, worst first: <g id="pose-label-RANK"
//                        class="pose-label"> with <title>, <text
//                        class="pose-label-halo"> and <text class="pose-rank">
//                        ("#RANK");
//  the scale bar (<g id="scale-bar">), colour bar (<text id="z-min">,
//  <text id="z-max">), dot note and <g id="legend"> (one marker and line per
//  direction);
//  <g id="pose-legend">  with poses: <text id="poses-legend"> ("claw poses:
//                        N drawn, ..."), then <g class="legend-claw-cross">,
//                        <g class="legend-exact-catch">, <g
//                        class="legend-exact-miss">, <g class="legend-estimated">
//                        (the ramp as <linearGradient id="pramp">);
//  <g id="insets">       with fine patches: <text id="insets-heading">, then per
//                        patch k <g id="inset-k" class="fine-patch-inset">:
//                        <text class="inset-title"> (its name), <clipPath
//                        id="inset-clip-k">, a clipped group of <g
//                        class="inset-heights">, <g class="inset-graspable">
//                        (<path class="inset-markers-j"> per set j) and <g
//                        class="inset-hooks"> (hook elements as above, when a
//                        hook crosses), <rect class="inset-frame">, <g
//                        class="inset-scale-bar"> with its label, and two <text
//                        class="inset-caption">.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "clawplan/point_patch.h"
#include "clawplan/status.h"
#include "cli/output/drawn_plan.h"
#include "cli/output/graspable_sets.h"

namespace clawplan {

struct SvgOptions {
  // Drawn at the top; empty draws "Graspable points". Escaped for XML.
  std::string title;
  // Width of the drawing in px, in [200, 20000]. The height follows from the
  // patch's aspect ratio (the plot is at most 1.5 x width_px tall).
  double width_px = 900;
  // At most this many height dots: a larger patch draws every k-th point
  // (k = ceil(size / max_dots), indices 0, k, 2k, ...) and says so. 0 draws
  // no height dots.
  std::size_t max_dots = 200000;
  // At most this many markers per direction: a larger set draws every k-th
  // of its (sorted, de-duplicated) points and the legend says so. Also the
  // cap of each fine patch's sets in its inset.
  std::size_t max_markers_per_direction = 100000;
  // Claw poses drawn over the markers (see above); every coordinate and yaw
  // must be finite, every probability in [0, 1]. Empty by default.
  std::vector<DrawnPose> poses;
  // Fine patches outlined and shown in insets (see above). Empty by default.
  std::vector<DrawnFinePatch> fine_patches;
  // Width of each inset's frame in px, in [100, 20000] (at most the
  // drawing's width minus its margins is used).
  double inset_width_px = 280;
  // At most this many height dots per inset (as max_dots).
  std::size_t max_inset_dots = 40000;
};

// Writes the top view of `analysed` with the graspable points of each entry
// of `directions` to `path` (replacing an existing file). Duplicate indices
// within a direction count and draw once. Any number of directions; colours
// cycle after kDirectionColourCount.
//
// Errors (messages start with `path`): INVALID_ARGUMENT for an empty patch,
// a non-finite point, origin or direction, an index out of range (naming the
// direction, the position and the index), options out of range, a pose with
// a non-finite coordinate or yaw, a hook with a non-finite point, an unknown
// kind or a probability outside [0, 1] (naming the pose's rank and the
// hook), or a bad fine patch: null, empty, a non-finite point or origin, a
// set with a non-finite direction or an index out of range (naming the fine
// patch's position and name); UNAVAILABLE when the file cannot be created or
// written completely (a partly written file is removed). Nothing is written
// on INVALID_ARGUMENT.
Status WriteGraspabilitySvg(const std::string& path, const PointPatch& analysed,
                            const std::vector<DirectionPoints>& directions,
                            const SvgOptions& options = {});

// The same drawing as a string (what WriteGraspabilitySvg writes), for
// callers that send it elsewhere. Same INVALID_ARGUMENT errors; `name` is
// used in messages instead of the path.
Result<std::string> RenderGraspabilitySvg(const PointPatch& analysed,
                                          const std::vector<DirectionPoints>& directions,
                                          const SvgOptions& options = {},
                                          const std::string& name = "svg");

}  // namespace clawplan
