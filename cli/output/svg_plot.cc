#include "cli/output/svg_plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "cli/output/svg_text.h"

namespace clawplan::svg {
namespace {

constexpr std::array<std::array<std::uint8_t, 3>, kHeightRampStops> kRamp = {{
    {68, 1, 84},
    {72, 36, 117},
    {65, 68, 135},
    {53, 95, 141},
    {42, 120, 142},
    {33, 145, 140},
    {34, 168, 132},
    {68, 191, 112},
    {122, 209, 81},
    {189, 223, 38},
    {253, 231, 37},
}};

constexpr int kHeightBuckets = 64;

}  // namespace

Rgb HeightColour(double t) {
  t = std::clamp(t, 0.0, 1.0) * (kRamp.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(t), kRamp.size() - 2);
  const double f = t - static_cast<double>(i);
  Rgb c;
  std::uint8_t* out[3] = {&c.r, &c.g, &c.b};
  for (int k = 0; k < 3; ++k) {
    *out[k] =
        static_cast<std::uint8_t>(std::lround(kRamp[i][k] + f * (kRamp[i + 1][k] - kRamp[i][k])));
  }
  return c;
}

PlotView FitPlotView(const BoundingBox& box, double width, double area_left, double area_top,
                     double area_w, double max_h) {
  PlotView v;
  v.width = width;
  const double xr = box.max.x() - box.min.x(), yr = box.max.y() - box.min.y();
  v.xr_eff = std::max(xr, 0.05 * yr);
  v.yr_eff = std::max(yr, 0.05 * xr);
  if (!(v.xr_eff > 0) || !(v.yr_eff > 0)) v.xr_eff = v.yr_eff = 1e-3;
  v.scale = std::min(area_w / v.xr_eff, max_h / v.yr_eff);
  v.content_w = v.xr_eff * v.scale;
  v.content_h = v.yr_eff * v.scale;
  v.left = area_left + (area_w - v.content_w) / 2;
  v.top = area_top;
  v.x0 = box.min.x() - (v.xr_eff - xr) / 2;
  v.y1 = box.max.y() + (v.yr_eff - yr) / 2;
  return v;
}

void AppendPoint(std::string& d, const PlotView& view, char op, double x, double y) {
  d.push_back(op);
  AppendTenths(d, view.X(x));
  d.push_back(' ');
  AppendTenths(d, view.Y(y));
}

DotLayout MakeDotLayout(std::size_t n, std::size_t max_dots, const PlotView& view) {
  DotLayout l;
  if (max_dots > 0) {
    l.stride = n > max_dots ? (n + max_dots - 1) / max_dots : 1;
    l.dots = (n + l.stride - 1) / l.stride;
  }
  // Typical distance between drawn dots, px.
  const double spacing =
      view.scale *
      std::sqrt(view.xr_eff * view.yr_eff / static_cast<double>(std::max<std::size_t>(l.dots, 1)));
  l.dot_radius = std::clamp(0.6 * spacing, 0.3, 4.0);
  l.marker_size = std::clamp(1.2 * spacing, 2.5, 8.0);
  return l;
}

void AppendHeightDots(std::string& body, std::string_view attributes, const PointPatch& patch,
                      const BoundingBox& box, const PlotView& view, const DotLayout& layout) {
  const double zmin = box.min.z(), zr = box.max.z() - zmin;
  std::vector<std::string> buckets(kHeightBuckets);
  for (std::size_t i = 0; layout.stride > 0 && i < patch.size(); i += layout.stride) {
    const Eigen::Vector3d& p = patch.points[i];
    const int b = zr > 0 ? std::min(kHeightBuckets - 1,
                                    static_cast<int>((p.z() - zmin) / zr * kHeightBuckets))
                         : kHeightBuckets / 2;
    std::string& d = buckets[b];
    d.push_back('M');
    AppendTenths(d, view.X(p.x()));
    d.push_back(' ');
    AppendTenths(d, view.Y(p.y()));
    d += "h0";
  }
  body += "<g ";
  body += attributes;
  body += " fill=\"none\" stroke-linecap=\"round\" stroke-width=\"" +
          Fixed(2 * layout.dot_radius, 2) + "\">\n";
  for (int b = 0; b < kHeightBuckets; ++b) {
    if (buckets[b].empty()) continue;
    const Rgb c = HeightColour((b + 0.5) / kHeightBuckets);
    body += "<path stroke=\"" + Hex(c) + "\" d=\"" + buckets[b] + "\"/>\n";
    std::string().swap(buckets[b]);
  }
  body += "</g>\n";
}

MarkerShape ShapeFor(const Eigen::Vector3d& direction, double size) {
  MarkerShape shape;
  const double ux = direction.x(), uy = -direction.y();  // SVG y points down
  const double norm = std::hypot(ux, uy);
  std::vector<std::pair<double, double>> corners;
  if (norm < 1e-9) {
    const double h = 0.8 * size;  // a square
    corners = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  } else {
    // A triangle pointing along the drag direction, centred on the point.
    const double ax = ux / norm, ay = uy / norm;  // along
    const double px = -ay, py = ax;               // across
    corners = {{ax * size, ay * size},
               {-0.5 * size * ax + 0.8 * size * px, -0.5 * size * ay + 0.8 * size * py},
               {-0.5 * size * ax - 0.8 * size * px, -0.5 * size * ay - 0.8 * size * py}};
  }
  // Round every corner to 0.1 px, then express the outline relatively, so
  // every marker of a direction has exactly the same shape.
  for (auto& [x, y] : corners) {
    x = std::round(x * 10) / 10;
    y = std::round(y * 10) / 10;
  }
  shape.first_dx = corners[0].first;
  shape.first_dy = corners[0].second;
  shape.relative = "l";
  for (std::size_t i = 1; i < corners.size(); ++i) {
    if (i > 1) shape.relative.push_back(' ');
    AppendTenths(shape.relative, corners[i].first - corners[i - 1].first);
    shape.relative.push_back(' ');
    AppendTenths(shape.relative, corners[i].second - corners[i - 1].second);
  }
  shape.relative.push_back('z');
  return shape;
}

void AppendMarker(std::string& d, const MarkerShape& shape, double x, double y) {
  d.push_back('M');
  AppendTenths(d, x + shape.first_dx);
  d.push_back(' ');
  AppendTenths(d, y + shape.first_dy);
  d += shape.relative;
}

double PaleMarkerSize(double size) { return std::max(0.7 * size, 2.0); }

std::string MarkerStroke(const Rgb& fill) {
  return fill.r == 0 && fill.g == 0 && fill.b == 0 ? "#ffffff" : "#000000";
}

MarkerSet AppendMarkerPath(std::string& body, std::string_view attributes, const PointPatch& patch,
                           const DirectionPoints& set, std::size_t colour_index, std::size_t cap,
                           const PlotView& view, double size, MarkerLook look) {
  MarkerSet out;
  std::vector<std::uint32_t> idx = set.point_indices;
  std::sort(idx.begin(), idx.end());
  idx.erase(std::unique(idx.begin(), idx.end()), idx.end());
  out.count = idx.size();
  out.stride = out.count > cap ? (out.count + cap - 1) / cap : 1;
  out.shape = ShapeFor(set.direction, size);
  std::string d;
  d.reserve((out.count / out.stride + 1) * 32);
  for (std::size_t j = 0; j < out.count; j += out.stride, ++out.drawn) {
    const Eigen::Vector3d& p = patch.points[idx[j]];
    AppendMarker(d, out.shape, view.X(p.x()), view.Y(p.y()));
  }
  const Rgb colour = DirectionColour(colour_index);
  body += "<path ";
  body += attributes;
  body += " fill=\"" + Hex(colour) + "\"";
  if (look == MarkerLook::kPale) {
    body += " fill-opacity=\"" + Fixed(kPaleMarkerOpacity, 2) + "\" stroke=\"none\"";
  } else {
    body += " stroke=\"" + MarkerStroke(colour) + "\"";
  }
  body += " d=\"" + d + "\"/>\n";
  return out;
}

double AppendScaleBar(std::string& body, std::string_view attributes, double x, double y,
                      const PlotView& view, int font_size) {
  const double len = NiceLength(0.25 * view.xr_eff);
  const double px = len * view.scale;
  body += "<g ";
  body += attributes;
  body += " stroke=\"#000000\" stroke-width=\"1.5\"><path d=\"M" + Tenths(x) + " " + Tenths(y - 4) +
          "v4h" + Tenths(px) + "v-4\" fill=\"none\"/></g>\n";
  body += "<text x=\"" + Tenths(x + px + 8) + "\" y=\"" + Tenths(y + 1) + "\" font-size=\"" +
          std::to_string(font_size) + "\">" + XmlText(LengthLabel(len)) + "</text>\n";
  return px;
}

}  // namespace clawplan::svg
