// The fine patches of the SVG top view (graspability_svg.h): their outlines
// on the main plot and one zoomed inset each, below the legend. The element
// ids and classes are documented in graspability_svg.h.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cli/output/drawn_plan.h"
#include "cli/output/svg_plot.h"

namespace clawplan::svg {

// Appends <g id="fine-patches">: per patch k, its bounding box (absolute
// position; at least 4 px wide and tall) as <rect id="fine-patch-k"
// class="fine-patch-outline"> over a white halo, and its name as <text
// class="fine-patch-label"> above it over a white halo text. `plot_origin`
// is the origin of the coordinates the main view maps. Patches must be
// valid (non-null, non-empty, finite).
void AppendFinePatchOutlines(std::string& body, const std::vector<DrawnFinePatch>& patches,
                             const Eigen::Vector3d& plot_origin, const PlotView& view);

struct InsetLayout {
  double drawing_width = 0;  // px, the whole drawing's
  double inset_width = 0;    // px, each inset's frame (at most the drawing's minus margins)
  std::size_t max_dots = 0;  // height dots per inset (MakeDotLayout)
  std::size_t max_markers_per_direction = 1;
  MarkerLook look = MarkerLook::kOpaque;  // of the graspable markers
};

// Appends <g id="insets">, a heading line below y and the insets in rows,
// left to right. Each inset shows its patch's height dots (coloured over the
// patch's own z range), its graspable markers, the hooks of `poses` whose
// path crosses the patch's bounding box (clipped to the frame), its own
// scale bar and a caption. `poses_origin` is the origin of the poses'
// coordinates. Returns the y below the last row.
double AppendFinePatchInsets(std::string& body, double y,
                             const std::vector<DrawnFinePatch>& patches,
                             const std::vector<DrawnPose>& poses,
                             const Eigen::Vector3d& poses_origin, const InsetLayout& layout);

}  // namespace clawplan::svg
