// Top-view SVG of an analysed patch and its graspable points, in the style
// of Figs. 12-14 of Xu et al. (2020).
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
// Coordinates are absolute (origin + point); the view is the bounding box of
// the points' x and y.
//
// Structure (stable, for tools and tests): the file starts with "<svg"; the
// height dots are <path> elements (one per colour bucket, each dot a
// zero-length "M x yh0" subpath with round caps) inside <g id="heights">;
// the markers of direction k are one <path id="markers-k">, one "M" subpath
// per marker. Coordinates are rounded to 0.1 px.
//
// Claw poses (optional, SvgOptions::poses, e.g. from the pose planner) are
// drawn over the markers inside <g id="poses">, one <g id="pose-RANK"
// class="pose"> each, drawn worst first so that rank 1 lies on top. A pose
// group holds: <path class="claw-cross"> (the claw's two axes through its
// centre, rotated by the yaw), <path class="hook-paths"> (one "M..L.."
// segment per hook, rest to end of stroke), <path class="catches"> (one green
// dot per catch point, a zero-length subpath with round caps, over a black
// halo path) and <text
// class="pose-label"> ("#RANK"). A legend line "claw poses: N drawn" follows
// the direction legend. Without poses the output is exactly as before.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "clawplan/point_patch.h"
#include "clawplan/status.h"
#include "cli/output/graspable_sets.h"

namespace clawplan {

// One claw pose to draw. Coordinates are those of the patch's points
// (relative to its origin, metres); z is ignored.
struct DrawnPose {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // claw centre
  double yaw_rad = 0;  // counter-clockwise; yaw 0 draws the axes along x and y
  // Each hook's path: rest position, end of stroke.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> hook_paths;
  // Where hooks caught.
  std::vector<Eigen::Vector3d> catches;
  // The label ("#rank"); also the group's id ("pose-rank"), so keep ranks
  // distinct.
  int rank = 1;
};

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
  // of its (sorted, de-duplicated) points and the legend says so.
  std::size_t max_markers_per_direction = 100000;
  // Claw poses drawn over the markers (see above); every coordinate and yaw
  // must be finite. Empty by default.
  std::vector<DrawnPose> poses;
};

// Writes the top view of `analysed` with the graspable points of each entry
// of `directions` to `path` (replacing an existing file). Duplicate indices
// within a direction count and draw once. Any number of directions; colours
// cycle after kDirectionColourCount.
//
// Errors (messages start with `path`): INVALID_ARGUMENT for an empty patch,
// a non-finite point, origin or direction, an index out of range (naming the
// direction, the position and the index), options out of range or a pose
// with a non-finite coordinate or yaw (naming the pose's rank);
// UNAVAILABLE when the file cannot be created or written completely (a
// partly written file is removed). Nothing is written on INVALID_ARGUMENT.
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
