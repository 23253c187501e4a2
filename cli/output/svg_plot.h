// One plot of a point patch in an SVG top view: the mapping of patch
// coordinates to px (y up), the height dots and the graspable markers, and
// a scale bar. The main plot of graspability_svg.h and each fine-patch
// inset are such plots.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "clawplan/point_patch.h"
#include "cli/output/graspable_sets.h"

namespace clawplan::svg {

inline constexpr double kMargin = 20;    // px around everything
inline constexpr double kFramePad = 10;  // px between a plot's frame and its points
inline constexpr double kPlotTop = 64;   // px: the main plot's frame, below title and subtitle

// The height ramp (viridis-like: dark purple at 0, yellow at 1), t clamped
// to [0, 1]; kHeightRampStops evenly spaced control points, linear between.
inline constexpr int kHeightRampStops = 11;
Rgb HeightColour(double t);

// Where a plot goes: the mapping of coordinates (metres, relative to the
// plotted patch's origin) to px, y up. A patch that is flat in x or y (a
// line of points, one point) still gets a plot of sensible proportions.
struct PlotView {
  double width = 0;               // px, the whole drawing's (main plot)
  double xr_eff = 0, yr_eff = 0;  // metres shown along x and y
  double scale = 0;               // px per metre
  double content_w = 0, content_h = 0;
  double left = 0, top = 0;  // px of (x0, y1)
  double x0 = 0, y1 = 0;     // x at `left`, y at `top`

  double X(double x) const { return left + (x - x0) * scale; }
  double Y(double y) const { return top + (y1 - y) * scale; }  // y up
};

// The view of `box` at the largest scale that keeps it at most area_w wide
// and max_h tall; centred horizontally in [area_left, area_left + area_w],
// its top at area_top. `width` is recorded as the drawing's width.
PlotView FitPlotView(const BoundingBox& box, double width, double area_left, double area_top,
                     double area_w, double max_h);

// Appends "OP x y" for the point (x, y) in px, rounded to 0.1 px.
void AppendPoint(std::string& d, const PlotView& view, char op, double x, double y);

// Which points get a height dot (every `stride`-th; stride 0: none) and the
// sizes of dots and markers that follow from their density.
struct DotLayout {
  std::size_t stride = 0, dots = 0;
  double dot_radius = 0, marker_size = 0;  // px
};
DotLayout MakeDotLayout(std::size_t n, std::size_t max_dots, const PlotView& view);

// Appends <g ATTRIBUTES fill="none" stroke-linecap="round"
// stroke-width="..."> with one <path> of zero-length dots per height bucket
// (64 buckets of the z range of `box`, the patch's bounding box), lowest
// bucket first, each dot of `layout` once.
void AppendHeightDots(std::string& body, std::string_view attributes, const PointPatch& patch,
                      const BoundingBox& box, const PlotView& view, const DotLayout& layout);

// One marker shape: the first corner's offset (px) from the point and the
// rest of the outline, relative and already rounded, so that every marker of
// a direction has exactly the same shape.
struct MarkerShape {
  double first_dx = 0, first_dy = 0;
  std::string relative;  // "l..z"
};

// A triangle of about `size` px pointing along the xy projection of
// `direction`, or a square when that projection is zero.
MarkerShape ShapeFor(const Eigen::Vector3d& direction, double size);

// Appends the "M..l..z" subpath of one marker at (x, y) px.
void AppendMarker(std::string& d, const MarkerShape& shape, double x, double y);

// The outline colour of a marker filled with `fill`: black, or white for a
// black fill.
std::string MarkerStroke(const Rgb& fill);

// How markers are drawn: opaque with an outline, or pale (fill-opacity
// kPaleMarkerOpacity, no outline) under other layers.
inline constexpr double kPaleMarkerOpacity = 0.4;
enum class MarkerLook { kOpaque, kPale };

// The light ground under poses: height dots at opacity kPaleHeightsOpacity,
// pale markers of PaleMarkerSize(size) px (smaller, at least 2 px).
inline constexpr double kPaleHeightsOpacity = 0.55;
double PaleMarkerSize(double size);

// What AppendMarkerPath drew.
struct MarkerSet {
  std::size_t count = 0;   // distinct points
  std::size_t stride = 1;  // every stride-th drawn
  std::size_t drawn = 0;
  MarkerShape shape;
};

// Appends <path ATTRIBUTES fill=... d=...> with one marker per distinct
// point of `set` (every k-th of the sorted distinct indices when there are
// more than `cap` >= 1), in DirectionColour(colour_index). Indices must be
// in range (ValidateGraspableSets).
MarkerSet AppendMarkerPath(std::string& body, std::string_view attributes, const PointPatch& patch,
                           const DirectionPoints& set, std::size_t colour_index, std::size_t cap,
                           const PlotView& view, double size, MarkerLook look);

// Appends a scale bar of about a quarter of the view's width with its left
// end at (x, y) px: <g ATTRIBUTES stroke=...><path .../></g> and its label,
// a <text> of `font_size` px. Returns the bar's length in px.
double AppendScaleBar(std::string& body, std::string_view attributes, double x, double y,
                      const PlotView& view, int font_size);

}  // namespace clawplan::svg
