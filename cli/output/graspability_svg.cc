#include "cli/output/graspability_svg.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "cli/output/svg_fine_patches.h"
#include "cli/output/svg_plot.h"
#include "cli/output/svg_poses.h"
#include "cli/output/svg_text.h"

namespace clawplan::svg {
namespace {

constexpr double kMinWidth = 200, kMaxWidth = 20000;
constexpr double kMinInsetWidth = 100;

// Removes what a failed write left behind, but only a regular file (never,
// say, /dev/full).
void RemovePartialFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) std::filesystem::remove(path, ec);
}

Status WriteAll(const std::string& path, const std::string& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    const int err = errno;
    return Status(StatusCode::kUnavailable, path + ": cannot create: " + std::strerror(err));
  }
  int err = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) err = errno ? errno : EIO;
  if (std::fclose(f) != 0 && err == 0) err = errno ? errno : EIO;
  if (err != 0) {
    RemovePartialFile(path);
    return Status(StatusCode::kUnavailable, path + ": write failed: " + std::strerror(err));
  }
  return Status();
}

bool IsProbability(double p) { return p >= 0 && p <= 1; }  // false for NaN

// The INVALID_ARGUMENT errors of one pose (see the header).
Status ValidatePose(const DrawnPose& pose, const std::string& name) {
  const std::string what = name + ": pose #" + std::to_string(pose.rank);
  if (!pose.centre.allFinite() || !std::isfinite(pose.yaw_rad)) {
    return InvalidArgument(what + " has a non-finite coordinate or yaw");
  }
  if (!IsProbability(pose.feasible_probability)) {
    return InvalidArgument(what + ": feasible_probability must be in [0, 1] (got " +
                           Short(pose.feasible_probability) + ")");
  }
  for (std::size_t i = 0; i < pose.hooks.size(); ++i) {
    const DrawnHook& h = pose.hooks[i];
    const std::string hook = what + " hook " + std::to_string(i);
    if (!h.rest.allFinite() || !h.end.allFinite()) {
      return InvalidArgument(hook + " has a non-finite coordinate");
    }
    switch (h.kind) {
      case DrawnHook::Kind::kExactCatch:
        if (!h.catch_point.allFinite()) {
          return InvalidArgument(hook + " (exact catch) has a non-finite catch point");
        }
        break;
      case DrawnHook::Kind::kExactMiss:
        break;
      case DrawnHook::Kind::kEstimated:
        if (!IsProbability(h.probability)) {
          return InvalidArgument(hook + " (estimated): probability must be in [0, 1] (got " +
                                 Short(h.probability) + ")");
        }
        break;
      default:
        return InvalidArgument(hook + " has an unknown kind " +
                               std::to_string(static_cast<int>(h.kind)));
    }
  }
  return Status();
}

// The INVALID_ARGUMENT errors of RenderGraspabilitySvg (see the header).
Status ValidateSvgInput(const PointPatch& analysed, const std::vector<DirectionPoints>& directions,
                        const SvgOptions& options, const std::string& name) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateGraspableSets(name, analysed, directions));
  if (!(options.width_px >= kMinWidth && options.width_px <= kMaxWidth)) {
    return InvalidArgument(name + ": width_px must be in [200, 20000] (got " +
                           Short(options.width_px) + ")");
  }
  if (options.max_markers_per_direction == 0) {
    return InvalidArgument(name + ": max_markers_per_direction must be >= 1");
  }
  if (!(options.inset_width_px >= kMinInsetWidth && options.inset_width_px <= kMaxWidth)) {
    return InvalidArgument(name + ": inset_width_px must be in [100, 20000] (got " +
                           Short(options.inset_width_px) + ")");
  }
  for (const DrawnPose& pose : options.poses) CLAWPLAN_RETURN_IF_ERROR(ValidatePose(pose, name));
  for (std::size_t k = 0; k < options.fine_patches.size(); ++k) {
    const DrawnFinePatch& fp = options.fine_patches[k];
    const std::string what = name + ": fine patch " + std::to_string(k) + " '" + fp.name + "'";
    if (fp.patch == nullptr) return InvalidArgument(what + " has no patch (null)");
    CLAWPLAN_RETURN_IF_ERROR(ValidateGraspableSets(what, *fp.patch, fp.graspable));
  }
  return Status();
}

// The background, title, subtitle and the plot's frame.
void AppendTitleAndFrame(std::string& body, const PointPatch& analysed, const SvgOptions& options,
                         const PlotView& view) {
  body += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  const std::string title = options.title.empty() ? "Graspable points" : options.title;
  body += "<text x=\"" + Tenths(kMargin) + "\" y=\"28\" font-size=\"18\" font-weight=\"bold\">" +
          XmlText(title) + "</text>\n";
  std::string subtitle =
      std::to_string(analysed.size()) + " points analysed, top view (x right, y up)";
  if (!analysed.source.empty()) subtitle = analysed.source + ": " + subtitle;
  body += "<text x=\"" + Tenths(kMargin) + "\" y=\"48\" font-size=\"12\" fill=\"#444444\">" +
          XmlText(subtitle) + "</text>\n";
  body += "<rect x=\"" + Tenths(view.left - kFramePad) + "\" y=\"" + Tenths(kPlotTop) +
          "\" width=\"" + Tenths(view.content_w + 2 * kFramePad) + "\" height=\"" +
          Tenths(view.content_h + 2 * kFramePad) +
          "\" fill=\"none\" stroke=\"#888888\" stroke-width=\"0.5\"/>\n";
}

// One legend entry per direction: its marker and its (escaped) line.
struct LegendEntry {
  MarkerShape shape;
  std::string line;
};

// The <g id="graspable"> group: one marker path per direction. Returns the
// legend entries (their markers at `legend_marker_size`).
std::vector<LegendEntry> AppendMarkers(std::string& body, const PointPatch& analysed,
                                       const std::vector<DirectionPoints>& directions,
                                       std::size_t cap, const PlotView& view, double marker_size,
                                       double legend_marker_size, MarkerLook look) {
  std::vector<LegendEntry> legend;
  body += "<g id=\"graspable\" stroke-width=\"0.4\" stroke-linejoin=\"round\">\n";
  for (std::size_t k = 0; k < directions.size(); ++k) {
    const MarkerSet set =
        AppendMarkerPath(body, "id=\"markers-" + std::to_string(k) + "\"", analysed, directions[k],
                         k, cap, view, marker_size, look);
    std::string line = "drag " + FormatDirection(directions[k].direction) + ": " +
                       std::to_string(set.count) + (set.count == 1 ? " point" : " points");
    if (set.stride > 1) {
      line +=
          " (every " + Ordinal(set.stride) + " shown: " + std::to_string(set.drawn) + " markers)";
    }
    legend.push_back({ShapeFor(directions[k].direction, legend_marker_size), XmlText(line)});
  }
  body += "</g>\n";
  return legend;
}

// The colour bar of absolute heights at y (px), or a single swatch for a
// flat patch.
void AppendColourBar(std::string& body, double y, const PointPatch& analysed,
                     const BoundingBox& box) {
  const double zmin = box.min.z(), zmax = box.max.z(), zr = zmax - zmin;
  const double bar_x = kMargin + 80, bar_w = 240;
  body += "<text x=\"" + Tenths(kMargin) + "\" y=\"" + Tenths(y + 10) +
          "\" font-size=\"12\">height z</text>\n";
  const double zabs_min = analysed.origin.z() + zmin, zabs_max = analysed.origin.z() + zmax;
  if (zr > 0) {
    body += "<defs><linearGradient id=\"zramp\" x1=\"0\" x2=\"1\" y1=\"0\" y2=\"0\">";
    for (int i = 0; i < kHeightRampStops; ++i) {
      const double t = static_cast<double>(i) / (kHeightRampStops - 1);
      body += "<stop offset=\"" + Fixed(t, 2) + "\" stop-color=\"" + Hex(HeightColour(t)) + "\"/>";
    }
    body += "</linearGradient></defs>\n";
    body += "<rect x=\"" + Tenths(bar_x) + "\" y=\"" + Tenths(y) + "\" width=\"" + Tenths(bar_w) +
            "\" height=\"12\" fill=\"url(#zramp)\"/>\n";
    body += "<text id=\"z-min\" x=\"" + Tenths(bar_x) + "\" y=\"" + Tenths(y + 26) +
            "\" font-size=\"11\">" + XmlText(Micrometres(zabs_min)) + "</text>\n";
    body += "<text id=\"z-max\" x=\"" + Tenths(bar_x + bar_w) + "\" y=\"" + Tenths(y + 26) +
            "\" font-size=\"11\" text-anchor=\"end\">" + XmlText(Micrometres(zabs_max)) +
            "</text>\n";
  } else {
    body += "<rect x=\"" + Tenths(bar_x) + "\" y=\"" + Tenths(y) +
            "\" width=\"12\" height=\"12\" fill=\"" + Hex(HeightColour(0.5)) + "\"/>\n";
    body += "<text id=\"z-min\" x=\"" + Tenths(bar_x + 20) + "\" y=\"" + Tenths(y + 10) +
            "\" font-size=\"11\">" + XmlText("z = " + Micrometres(zabs_min) + " (flat)") +
            "</text>\n";
  }
}

// The note on how many height dots are drawn, at y (px).
void AppendDotNote(std::string& body, double y, std::size_t n, const DotLayout& layout) {
  std::string note;
  if (layout.stride == 0) {
    note = "height dots: none drawn";
  } else if (layout.stride == 1) {
    note = "height dots: all " + std::to_string(n) + " points";
  } else {
    note = "height dots: every " + Ordinal(layout.stride) + " of " + std::to_string(n) +
           " points (" + std::to_string(layout.dots) + " shown)";
  }
  body += "<text x=\"" + Tenths(kMargin) + "\" y=\"" + Tenths(y) +
          "\" font-size=\"12\" fill=\"#444444\">" + XmlText(note) + "</text>\n";
}

// The <g id="legend"> group below y (px), one line per direction. Returns
// the y of the last line.
double AppendLegend(std::string& body, double y, const std::vector<LegendEntry>& legend) {
  body += "<g id=\"legend\" stroke-width=\"0.4\" stroke-linejoin=\"round\">\n";
  for (std::size_t k = 0; k < legend.size(); ++k) {
    y += 20;
    const Rgb colour = DirectionColour(k);
    std::string d;
    AppendMarker(d, legend[k].shape, kMargin + 6, y - 4);
    body += "<path fill=\"" + Hex(colour) + "\" stroke=\"" + MarkerStroke(colour) + "\" d=\"" + d +
            "\"/>\n";
    body += "<text x=\"" + Tenths(kMargin + 20) + "\" y=\"" + Tenths(y) +
            "\" font-size=\"12\" stroke=\"none\">" + legend[k].line + "</text>\n";
  }
  body += "</g>\n";
  return y;
}

// The <svg> element around `body`.
std::string WrapSvg(double width, double height, const std::string& body) {
  std::string svg;
  svg.reserve(body.size() + 256);
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + Tenths(width) + "\" height=\"" +
         Tenths(height) + "\" viewBox=\"0 0 " + Tenths(width) + " " + Tenths(height) +
         "\" font-family=\"sans-serif\">\n";
  svg += body;
  svg += "</svg>\n";
  return svg;
}

// The drawing of valid input (see the header).
std::string Render(const PointPatch& analysed, const std::vector<DirectionPoints>& directions,
                   const SvgOptions& options) {
  const BoundingBox box = ComputeBoundingBox(analysed.points);
  const double width = std::round(options.width_px);
  const PlotView view = FitPlotView(box, width, kMargin + kFramePad, kPlotTop + kFramePad,
                                    width - 2 * (kMargin + kFramePad), 1.5 * width);
  const DotLayout layout = MakeDotLayout(analysed.size(), options.max_dots, view);
  const bool poses = !options.poses.empty();
  const MarkerLook look = poses ? MarkerLook::kPale : MarkerLook::kOpaque;

  std::string body;
  body.reserve(layout.dots * 14 + 4096);
  AppendTitleAndFrame(body, analysed, options, view);
  AppendHeightDots(body,
                   poses ? "id=\"heights\" opacity=\"" + Fixed(kPaleHeightsOpacity, 2) + "\""
                         : std::string("id=\"heights\""),
                   analysed, box, view, layout);
  const double marker_size = poses ? PaleMarkerSize(layout.marker_size) : layout.marker_size;
  const std::vector<LegendEntry> legend =
      AppendMarkers(body, analysed, directions, options.max_markers_per_direction, view,
                    marker_size, layout.marker_size, look);
  if (!options.fine_patches.empty()) {
    AppendFinePatchOutlines(body, options.fine_patches, analysed.origin, view);
  }
  if (poses) AppendPoses(body, options.poses, view);

  // Below the plot: scale bar, colour bar, notes, legends, insets.
  double y = view.top + view.content_h + kFramePad + 26;
  AppendScaleBar(body, "id=\"scale-bar\"", kMargin, y, view, 12);
  y += 22;
  AppendColourBar(body, y, analysed, box);
  y += 46;
  AppendDotNote(body, y, analysed.size(), layout);
  y = AppendLegend(body, y, legend);
  if (poses) y = AppendPoseLegend(body, y, options.poses.size());
  if (!options.fine_patches.empty()) {
    InsetLayout inset;
    inset.drawing_width = width;
    inset.inset_width = options.inset_width_px;
    inset.max_dots = options.max_inset_dots;
    inset.max_markers_per_direction = options.max_markers_per_direction;
    inset.look = look;
    y = AppendFinePatchInsets(body, y, options.fine_patches, options.poses, analysed.origin, inset);
  }
  return WrapSvg(width, std::ceil(y + kMargin), body);
}

}  // namespace
}  // namespace clawplan::svg

namespace clawplan {

Result<std::string> RenderGraspabilitySvg(const PointPatch& analysed,
                                          const std::vector<DirectionPoints>& directions,
                                          const SvgOptions& options, const std::string& name) {
  CLAWPLAN_RETURN_IF_ERROR(svg::ValidateSvgInput(analysed, directions, options, name));
  return svg::Render(analysed, directions, options);
}

Status WriteGraspabilitySvg(const std::string& path, const PointPatch& analysed,
                            const std::vector<DirectionPoints>& directions,
                            const SvgOptions& options) {
  Result<std::string> doc = RenderGraspabilitySvg(analysed, directions, options, path);
  if (!doc.ok()) return doc.status();
  return svg::WriteAll(path, *doc);
}

}  // namespace clawplan
