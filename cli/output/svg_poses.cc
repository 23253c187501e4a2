#include "cli/output/svg_poses.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "cli/output/svg_text.h"

namespace clawplan::svg {
namespace {

// ColorBrewer OrRd, its 6 darkest classes: light orange to dark red.
constexpr std::array<std::array<std::uint8_t, 3>, kProbabilityRampStops> kProbabilityRamp = {{
    {253, 187, 132},
    {252, 141, 89},
    {239, 101, 72},
    {215, 48, 31},
    {179, 0, 0},
    {127, 0, 0},
}};

constexpr double kHaloWidth = 4.5;       // px, white under estimated and caught paths
constexpr double kMissWidth = 1.2;       // px
constexpr double kEstimatedWidth = 2.5;  // px
constexpr double kCatchPathWidth = 1.5;  // px
constexpr double kCatchDot = 7;          // px, diameter
constexpr double kCatchHalo = 10;        // px, diameter
constexpr int kLabelFont = 15;           // px

std::string Stroke(const Rgb& c, double width) {
  return "stroke=\"" + Hex(c) + "\" stroke-width=\"" + Short(width) + "\"";
}

void AppendSegment(std::string& d, const PlotView& view, const Eigen::Vector2d& offset,
                   const DrawnHook& h) {
  AppendPoint(d, view, 'M', h.rest.x() + offset.x(), h.rest.y() + offset.y());
  AppendPoint(d, view, 'L', h.end.x() + offset.x(), h.end.y() + offset.y());
}

std::string Probability(double p) { return Fixed(p, 2); }

// The claw's two axes through its centre, rotated by the yaw; arm: the
// farthest hook rest position, else 5% of the view.
std::string Cross(const DrawnPose& pose, const PlotView& view, double& arm) {
  const double cx = pose.centre.x(), cy = pose.centre.y();
  arm = 0;
  for (const DrawnHook& h : pose.hooks) {
    arm = std::max(arm, std::hypot(h.rest.x() - cx, h.rest.y() - cy));
  }
  if (!(arm > 0)) arm = 0.05 * std::max(view.xr_eff, view.yr_eff);
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  std::string cross;
  AppendPoint(cross, view, 'M', cx - arm * c, cy - arm * s);
  AppendPoint(cross, view, 'L', cx + arm * c, cy + arm * s);
  AppendPoint(cross, view, 'M', cx + arm * s, cy - arm * c);
  AppendPoint(cross, view, 'L', cx - arm * s, cy + arm * c);
  return cross;
}

// One <g id="pose-RANK"> group: cross and hooks.
std::string DrawPose(const DrawnPose& pose, const PlotView& view) {
  double arm = 0;
  const std::string cross = Cross(pose, view, arm);
  const std::string rank = std::to_string(pose.rank);
  std::string out =
      "<g id=\"pose-" + rank + "\" class=\"pose" + (pose.feasible ? "" : " infeasible") + "\">\n";
  out += "<path class=\"claw-cross-halo\" stroke=\"#ffffff\" stroke-width=\"5\" d=\"" + cross +
         "\"/>\n";
  out += std::string("<path class=\"claw-cross\" stroke=\"#000000\" stroke-width=\"2\"") +
         (pose.feasible ? "" : " stroke-dasharray=\"6 3\"") + " d=\"" + cross + "\"/>\n";
  std::vector<HookRef> hooks;
  for (std::size_t i = 0; i < pose.hooks.size(); ++i)
    hooks.push_back({&pose.hooks[i], pose.rank, i});
  AppendHooks(out, hooks, view, Eigen::Vector2d::Zero());
  out += "</g>\n";
  return out;
}

// One <g id="pose-label-RANK" class="pose-label">: tooltip, halo, number.
std::string DrawLabel(const DrawnPose& pose, const PlotView& view) {
  double arm = 0;
  Cross(pose, view, arm);
  const double r = std::max(arm * view.scale * 0.15, 7.0);  // px from the centre
  const std::string rank = std::to_string(pose.rank);
  const std::string at = "x=\"" + Tenths(view.X(pose.centre.x()) + r) + "\" y=\"" +
                         Tenths(view.Y(pose.centre.y()) - r) + "\"";
  std::string tip = "pose #" + rank + ": " + (pose.feasible ? "feasible" : "infeasible") +
                    ", P(feasible) = " + Probability(pose.feasible_probability);
  std::string out = "<g id=\"pose-label-" + rank + "\" class=\"pose-label\"><title>" +
                    XmlText(tip) + "</title>\n";
  out += "<text class=\"pose-label-halo\" " + at +
         " fill=\"#ffffff\" stroke=\"#ffffff\" stroke-width=\"4\" stroke-linejoin=\"round\">#" +
         rank + "</text>\n";
  out += "<text class=\"pose-rank\" " + at + " fill=\"#000000\">#" + rank + "</text>\n";
  out += "</g>\n";
  return out;
}

}  // namespace

Rgb ProbabilityColour(double p) {
  const double t = std::clamp(std::isnan(p) ? 0.0 : p, 0.0, 1.0) * (kProbabilityRamp.size() - 1);
  const std::size_t i =
      std::min<std::size_t>(static_cast<std::size_t>(t), kProbabilityRamp.size() - 2);
  const double f = t - static_cast<double>(i);
  Rgb c;
  std::uint8_t* out[3] = {&c.r, &c.g, &c.b};
  for (int k = 0; k < 3; ++k) {
    *out[k] = static_cast<std::uint8_t>(std::lround(
        kProbabilityRamp[i][k] + f * (kProbabilityRamp[i + 1][k] - kProbabilityRamp[i][k])));
  }
  return c;
}

void AppendHooks(std::string& body, const std::vector<HookRef>& hooks, const PlotView& view,
                 const Eigen::Vector2d& offset) {
  std::string haloed, misses, catches, dots;
  std::string estimated;
  for (const HookRef& ref : hooks) {
    const DrawnHook& h = *ref.hook;
    if (h.kind != DrawnHook::Kind::kExactMiss) AppendSegment(haloed, view, offset, h);
    switch (h.kind) {
      case DrawnHook::Kind::kExactMiss:
        AppendSegment(misses, view, offset, h);
        break;
      case DrawnHook::Kind::kExactCatch:
        AppendSegment(catches, view, offset, h);
        AppendPoint(dots, view, 'M', h.catch_point.x() + offset.x(),
                    h.catch_point.y() + offset.y());
        dots += "h0";
        break;
      case DrawnHook::Kind::kEstimated: {
        std::string d;
        AppendSegment(d, view, offset, h);
        const std::string tip = "pose #" + std::to_string(ref.rank) + ", hook " +
                                std::to_string(ref.index) +
                                ": estimated P(catch) = " + Probability(h.probability);
        estimated += "<path class=\"hook-estimated\" " +
                     Stroke(ProbabilityColour(h.probability), kEstimatedWidth) + " d=\"" + d +
                     "\"><title>" + XmlText(tip) + "</title></path>\n";
        break;
      }
    }
  }
  if (!haloed.empty()) {
    body += "<path class=\"hook-halo\" " + Stroke({255, 255, 255}, kHaloWidth) + " d=\"" + haloed +
            "\"/>\n";
  }
  if (!misses.empty()) {
    body += "<path class=\"hook-miss\" " + Stroke(kMissColour, kMissWidth) + " d=\"" + misses +
            "\"/>\n";
  }
  body += estimated;
  if (!catches.empty()) {
    body += "<path class=\"hook-catch\" " + Stroke(kCatchColour, kCatchPathWidth) + " d=\"" +
            catches + "\"/>\n";
    body += "<path class=\"catch-halo\" " + Stroke({255, 255, 255}, kCatchHalo) + " d=\"" + dots +
            "\"/>\n";
    body +=
        "<path class=\"catch-dot\" " + Stroke(kCatchColour, kCatchDot) + " d=\"" + dots + "\"/>\n";
  }
}

void AppendPoses(std::string& body, const std::vector<DrawnPose>& poses, const PlotView& view) {
  std::vector<const DrawnPose*> order;
  for (const DrawnPose& p : poses) order.push_back(&p);
  std::stable_sort(order.begin(), order.end(),
                   [](const DrawnPose* a, const DrawnPose* b) { return a->rank > b->rank; });
  body += "<g id=\"poses\" fill=\"none\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
  for (const DrawnPose* pose : order) body += DrawPose(*pose, view);
  body += "</g>\n";
  body += "<g id=\"pose-labels\" font-size=\"" + std::to_string(kLabelFont) +
          "\" font-weight=\"bold\">\n";
  for (const DrawnPose* pose : order) body += DrawLabel(*pose, view);
  body += "</g>\n";
}

double AppendPoseLegend(std::string& body, double y, std::size_t n_poses) {
  const double x = kMargin, text_x = kMargin + 44;
  auto text = [&](const std::string& s) {
    return "<text x=\"" + Tenths(text_x) + "\" y=\"" + Tenths(y) + "\">" + XmlText(s) + "</text>\n";
  };
  auto line = [&](double x0, double x1) {
    return "M" + Tenths(x0) + " " + Tenths(y - 4) + "H" + Tenths(x1);
  };
  body += "<g id=\"pose-legend\" font-size=\"12\" stroke-linecap=\"round\">\n";
  y += 20;
  body += "<text id=\"poses-legend\" x=\"" + Tenths(x) + "\" y=\"" + Tenths(y) + "\">" +
          XmlText("claw poses: " + std::to_string(n_poses) +
                  " drawn, #1 = best, drawn on top; graspable markers pale underneath") +
          "</text>\n";
  y += 20;
  const std::string cross = "M" + Tenths(x + 8) + " " + Tenths(y - 4) + "h24M" + Tenths(x + 20) +
                            " " + Tenths(y - 14) + "v20";
  body += "<g class=\"legend-claw-cross\"><path stroke=\"#000000\" stroke-width=\"2\" d=\"" +
          cross + "\"/>" + text("claw cross: the claw's axes at its centre (dashed: infeasible)") +
          "</g>\n";
  y += 20;
  body += "<g class=\"legend-exact-catch\"><path " + Stroke(kCatchColour, kCatchPathWidth) +
          " d=\"" + line(x + 2, x + 26) + "\"/><path " + Stroke(kCatchColour, kCatchDot) +
          " d=\"M" + Tenths(x + 26) + " " + Tenths(y - 4) + "h0\"/>" +
          text("exact catch (scan or fine patch): blue path, dot where the hook catches") +
          "</g>\n";
  y += 20;
  body += "<g class=\"legend-exact-miss\"><path " + Stroke(kMissColour, kMissWidth) + " d=\"" +
          line(x + 2, x + 30) + "\"/>" +
          text("exact miss: thin grey path, no catch in the stroke") + "</g>\n";
  y += 20;
  body += "<g class=\"legend-estimated\">";
  body += "<defs><linearGradient id=\"pramp\" x1=\"0\" x2=\"1\" y1=\"0\" y2=\"0\">";
  for (int i = 0; i < kProbabilityRampStops; ++i) {
    const double t = static_cast<double>(i) / (kProbabilityRampStops - 1);
    body +=
        "<stop offset=\"" + Fixed(t, 2) + "\" stop-color=\"" + Hex(ProbabilityColour(t)) + "\"/>";
  }
  body += "</linearGradient></defs>";
  body += "<rect x=\"" + Tenths(x) + "\" y=\"" + Tenths(y - 10) +
          "\" width=\"32\" height=\"12\" fill=\"url(#pramp)\"/>";
  body += text("estimated (catch model): path coloured by P(catch), light = 0 to dark red = 1");
  body += "</g>\n";
  body += "</g>\n";
  return y;
}

}  // namespace clawplan::svg
