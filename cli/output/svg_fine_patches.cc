#include "cli/output/svg_fine_patches.h"

#include <algorithm>
#include <cmath>

#include "cli/output/svg_poses.h"
#include "cli/output/svg_text.h"

namespace clawplan::svg {
namespace {

constexpr double kMinOutlinePx = 4;
constexpr double kInsetGap = 20;     // px between insets
constexpr double kInsetTitle = 22;   // px from an inset's top to its frame
constexpr double kInsetFooter = 62;  // px below the frame: scale bar and caption

// Whether the segment a-b meets the closed box [lo, hi] (Liang-Barsky).
bool SegmentMeetsBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                     const Eigen::Vector2d& hi) {
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// White halo text, then the text itself, both with `cls` ("-halo" added).
std::string HaloText(const std::string& cls, double x, double y, const std::string& s,
                     const std::string& extra) {
  const std::string at = "x=\"" + Tenths(x) + "\" y=\"" + Tenths(y) + "\" " + extra;
  return "<text class=\"" + cls + "-halo\" " + at +
         " fill=\"#ffffff\" stroke=\"#ffffff\" stroke-width=\"3\" stroke-linejoin=\"round\">" +
         XmlText(s) + "</text>\n<text class=\"" + cls + "\" " + at + " fill=\"#000000\">" +
         XmlText(s) + "</text>\n";
}

std::string Rect(double x, double y, double w, double h) {
  return "x=\"" + Tenths(x) + "\" y=\"" + Tenths(y) + "\" width=\"" + Tenths(w) + "\" height=\"" +
         Tenths(h) + "\"";
}

// Height of the inset of `patch` at `inset_width` px: title, frame, footer.
struct InsetGeometry {
  BoundingBox box;
  double frame_h = 0;
  double height = 0;
};

InsetGeometry MeasureInset(const PointPatch& patch, double inset_width) {
  InsetGeometry g;
  g.box = ComputeBoundingBox(patch.points);
  const PlotView probe =
      FitPlotView(g.box, 0, 0, 0, inset_width - 2 * kFramePad, 1.2 * inset_width - 2 * kFramePad);
  g.frame_h = probe.content_h + 2 * kFramePad;
  g.height = kInsetTitle + g.frame_h + kInsetFooter;
  return g;
}

// One <g id="inset-k" class="fine-patch-inset"> with its top-left at (x, y).
void AppendInset(std::string& body, std::size_t k, double x, double y, const DrawnFinePatch& fp,
                 const InsetGeometry& g, const std::vector<DrawnPose>& poses,
                 const Eigen::Vector3d& poses_origin, const InsetLayout& layout) {
  const PointPatch& patch = *fp.patch;
  const std::string id = std::to_string(k);
  const double w = layout.inset_width;
  const double frame_top = y + kInsetTitle;
  const PlotView view =
      FitPlotView(g.box, layout.drawing_width, x + kFramePad, frame_top + kFramePad,
                  w - 2 * kFramePad, g.frame_h - 2 * kFramePad);
  body += "<g id=\"inset-" + id + "\" class=\"fine-patch-inset\">\n";
  body += "<text class=\"inset-title\" x=\"" + Tenths(x) + "\" y=\"" + Tenths(y + 14) +
          "\" font-size=\"12\" font-weight=\"bold\">" + XmlText(fp.name) + "</text>\n";
  const std::string frame = Rect(x, frame_top, w, g.frame_h);
  body += "<clipPath id=\"inset-clip-" + id + "\"><rect " + frame + "/></clipPath>\n";
  body += "<g clip-path=\"url(#inset-clip-" + id + ")\">\n";
  const DotLayout dots = MakeDotLayout(patch.size(), layout.max_dots, view);
  const bool pale = layout.look == MarkerLook::kPale;
  AppendHeightDots(body,
                   pale
                       ? "class=\"inset-heights\" opacity=\"" + Fixed(kPaleHeightsOpacity, 2) + "\""
                       : std::string("class=\"inset-heights\""),
                   patch, g.box, view, dots);
  body += "<g class=\"inset-graspable\" stroke-width=\"0.4\" stroke-linejoin=\"round\">\n";
  const double marker = pale ? PaleMarkerSize(dots.marker_size) : dots.marker_size;
  for (std::size_t j = 0; j < fp.graspable.size(); ++j) {
    AppendMarkerPath(body, "class=\"inset-markers-" + std::to_string(j) + "\"", patch,
                     fp.graspable[j], j, layout.max_markers_per_direction, view, marker,
                     layout.look);
  }
  body += "</g>\n";
  // Hooks crossing the patch, in the patch's coordinates; worst pose first.
  const Eigen::Vector2d offset = (poses_origin - patch.origin).head<2>();
  const Eigen::Vector2d lo = g.box.min.head<2>(), hi = g.box.max.head<2>();
  std::vector<const DrawnPose*> order;
  for (const DrawnPose& p : poses) order.push_back(&p);
  std::stable_sort(order.begin(), order.end(),
                   [](const DrawnPose* a, const DrawnPose* b) { return a->rank > b->rank; });
  std::vector<HookRef> crossing;
  for (const DrawnPose* pose : order) {
    for (std::size_t i = 0; i < pose->hooks.size(); ++i) {
      const DrawnHook& h = pose->hooks[i];
      if (SegmentMeetsBox(h.rest.head<2>() + offset, h.end.head<2>() + offset, lo, hi)) {
        crossing.push_back({&h, pose->rank, i});
      }
    }
  }
  if (!crossing.empty()) {
    body += "<g class=\"inset-hooks\" fill=\"none\" stroke-linecap=\"round\">\n";
    AppendHooks(body, crossing, view, offset);
    body += "</g>\n";
  }
  body += "</g>\n";
  body += "<rect class=\"inset-frame\" " + frame +
          " fill=\"none\" stroke=\"#000000\" stroke-width=\"1\" stroke-dasharray=\"4 2\"/>\n";
  const double bottom = frame_top + g.frame_h;
  AppendScaleBar(body, "class=\"inset-scale-bar\"", x, bottom + 20, view, 11);
  const std::string count = std::to_string(patch.size()) + " points, " +
                            std::to_string(crossing.size()) +
                            (crossing.size() == 1 ? " hook crosses" : " hooks cross");
  const std::string z = "colour: z " + Micrometres(patch.origin.z() + g.box.min.z()) + " to " +
                        Micrometres(patch.origin.z() + g.box.max.z());
  body += "<text class=\"inset-caption\" x=\"" + Tenths(x) + "\" y=\"" + Tenths(bottom + 40) +
          "\" font-size=\"11\" fill=\"#444444\">" + XmlText(count) + "</text>\n";
  body += "<text class=\"inset-caption\" x=\"" + Tenths(x) + "\" y=\"" + Tenths(bottom + 54) +
          "\" font-size=\"11\" fill=\"#444444\">" + XmlText(z) + "</text>\n";
  body += "</g>\n";
}

}  // namespace

void AppendFinePatchOutlines(std::string& body, const std::vector<DrawnFinePatch>& patches,
                             const Eigen::Vector3d& plot_origin, const PlotView& view) {
  body += "<g id=\"fine-patches\" font-size=\"11\">\n";
  for (std::size_t k = 0; k < patches.size(); ++k) {
    const DrawnFinePatch& fp = patches[k];
    const BoundingBox box = ComputeBoundingBox(fp.patch->points);
    const Eigen::Vector3d shift = fp.patch->origin - plot_origin;
    double x0 = view.X(box.min.x() + shift.x()), x1 = view.X(box.max.x() + shift.x());
    double y0 = view.Y(box.max.y() + shift.y()), y1 = view.Y(box.min.y() + shift.y());
    if (x1 - x0 < kMinOutlinePx) {
      const double c = (x0 + x1) / 2;
      x0 = c - kMinOutlinePx / 2;
      x1 = c + kMinOutlinePx / 2;
    }
    if (y1 - y0 < kMinOutlinePx) {
      const double c = (y0 + y1) / 2;
      y0 = c - kMinOutlinePx / 2;
      y1 = c + kMinOutlinePx / 2;
    }
    const std::string rect = Rect(x0, y0, x1 - x0, y1 - y0);
    body += "<rect class=\"fine-patch-halo\" " + rect +
            " fill=\"none\" stroke=\"#ffffff\" stroke-width=\"3\"/>\n";
    body += "<rect id=\"fine-patch-" + std::to_string(k) + "\" class=\"fine-patch-outline\" " +
            rect + " fill=\"none\" stroke=\"#000000\" stroke-width=\"1.2\" " +
            "stroke-dasharray=\"4 2\"/>\n";
    body += HaloText("fine-patch-label", x0, y0 - 4, fp.name, "");
  }
  body += "</g>\n";
}

double AppendFinePatchInsets(std::string& body, double y,
                             const std::vector<DrawnFinePatch>& patches,
                             const std::vector<DrawnPose>& poses,
                             const Eigen::Vector3d& poses_origin, const InsetLayout& layout) {
  const double avail = layout.drawing_width - 2 * kMargin;
  InsetLayout l = layout;
  l.inset_width = std::min(layout.inset_width, avail);
  const auto per_row = std::max<std::size_t>(
      1, static_cast<std::size_t>((avail + kInsetGap) / (l.inset_width + kInsetGap)));
  body += "<g id=\"insets\">\n";
  y += 28;
  body += "<text id=\"insets-heading\" x=\"" + Tenths(kMargin) + "\" y=\"" + Tenths(y) +
          "\" font-size=\"13\" font-weight=\"bold\">" +
          XmlText("Fine patches, zoomed (each at its own scale)") + "</text>\n";
  y += 10;
  for (std::size_t row = 0; row * per_row < patches.size(); ++row) {
    double row_h = 0;
    for (std::size_t k = row * per_row; k < std::min(patches.size(), (row + 1) * per_row); ++k) {
      const InsetGeometry g = MeasureInset(*patches[k].patch, l.inset_width);
      const double x =
          kMargin + static_cast<double>(k - row * per_row) * (l.inset_width + kInsetGap);
      AppendInset(body, k, x, y, patches[k], g, poses, poses_origin, l);
      row_h = std::max(row_h, g.height);
    }
    y += row_h + 8;
  }
  body += "</g>\n";
  return y;
}

}  // namespace clawplan::svg
