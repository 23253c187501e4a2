#include "cli/output/graspability_svg.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <system_error>

namespace clawplan {
namespace {

// Removes what a failed write left behind, but only a regular file (never,
// say, /dev/full).
void RemovePartialFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) std::filesystem::remove(path, ec);
}

// Viridis-like ramp: 11 evenly spaced control points, linear in RGB between.
constexpr std::array<std::array<std::uint8_t, 3>, 11> kRamp = {{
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
constexpr double kMargin = 20;    // px around everything
constexpr double kFramePad = 10;  // px between the frame and the points
constexpr double kPlotTop = 64;   // px: below title and subtitle
constexpr double kMinWidth = 200, kMaxWidth = 20000;

Rgb RampColour(double t) {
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

std::string Hex(const Rgb& c) {
  char buf[8];
  std::snprintf(buf, sizeof(buf), "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

// Appends v rounded to 0.1 ("12.3", "12", "-0.5").
void AppendTenths(std::string& out, double v) {
  long long t = std::llround(v * 10.0);
  if (t < 0) {
    out.push_back('-');
    t = -t;
  }
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof(buf), t / 10);
  out.append(buf, r.ptr);
  if (t % 10 != 0) {
    out.push_back('.');
    out.push_back(static_cast<char>('0' + t % 10));
  }
}

std::string Tenths(double v) {
  std::string s;
  AppendTenths(s, v);
  return s;
}

// Fixed-point with `digits` decimals, locale-independent.
std::string Fixed(double v, int digits) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::fixed, digits);
  return std::string(buf, r.ptr);
}

std::string Short(double v) {  // like %g
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 6);
  return std::string(buf, r.ptr);
}

// Escapes text for XML content and attribute values. Control characters
// (not allowed in XML 1.0) become spaces; bytes that are not valid UTF-8 and
// the non-characters U+FFFE / U+FFFF become '?', so that any title or file
// name yields a well-formed document.
std::string XmlText(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      switch (c) {
        case '&':
          out += "&amp;";
          break;
        case '<':
          out += "&lt;";
          break;
        case '>':
          out += "&gt;";
          break;
        case '"':
          out += "&quot;";
          break;
        case '\'':
          out += "&apos;";
          break;
        default:
          out.push_back(c < 0x20 ? ' ' : static_cast<char>(c));
      }
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;  // no overlong forms
      if (c == 0xED) hi = 0x9F;  // no surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;  // <= U+10FFFF
    }
    bool valid = len > 0 && i + len <= s.size();
    for (std::size_t j = 1; valid && j < len; ++j) {
      const auto b = static_cast<unsigned char>(s[i + j]);
      valid = j == 1 ? (b >= lo && b <= hi) : (b >= 0x80 && b <= 0xBF);
    }
    if (valid && len == 3 && c == 0xEF && static_cast<unsigned char>(s[i + 1]) == 0xBF &&
        static_cast<unsigned char>(s[i + 2]) >= 0xBE) {
      valid = false;  // U+FFFE, U+FFFF
    }
    if (valid) {
      out.append(s.substr(i, len));
      i += len;
    } else {
      out.push_back('?');
      ++i;
    }
  }
  return out;
}

std::string Ordinal(std::size_t k) {
  const std::size_t m100 = k % 100, m10 = k % 10;
  const char* suffix = "th";
  if (m100 < 11 || m100 > 13) {
    if (m10 == 1) suffix = "st";
    if (m10 == 2) suffix = "nd";
    if (m10 == 3) suffix = "rd";
  }
  return std::to_string(k) + suffix;
}

// A length of about `target` metres rounded down to 1, 2 or 5 x 10^n.
double NiceLength(double target) {
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  const double m = target / p;
  return (m >= 5 ? 5 : m >= 2 ? 2 : 1) * p;
}

std::string LengthLabel(double metres) {
  if (metres >= 1) return Short(metres) + " m";
  if (metres >= 1e-3) return Short(metres * 1e3) + " mm";
  return Short(metres * 1e6) + " \u00b5m";
}

std::string Micrometres(double metres) { return Fixed(metres * 1e6, 1) + " \u00b5m"; }

// One marker shape: offsets (px) of its three or four corners from the
// first, already rounded, plus the first corner's offset from the point.
struct MarkerShape {
  double first_dx = 0, first_dy = 0;  // from the point to the first corner
  std::string relative;               // "l..z": the rest of the outline
};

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

std::string MarkerStroke(const Rgb& fill) {
  return fill.r == 0 && fill.g == 0 && fill.b == 0 ? "#ffffff" : "#000000";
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

// Where the plot goes: the mapping of point coordinates (metres, relative
// to the patch's origin) to px, y up. A patch that is flat in x or y (a line
// of points, one point) still gets a plot of sensible proportions.
struct PlotView {
  double width = 0;               // px, the drawing's
  double xr_eff = 0, yr_eff = 0;  // metres shown along x and y
  double scale = 0;               // px per metre
  double content_w = 0, content_h = 0;
  double left = 0, top = 0;  // px of (x0, y1)
  double x0 = 0, y1 = 0;     // relative x at `left`, relative y at `top`

  double X(double x) const { return left + (x - x0) * scale; }
  double Y(double y) const { return top + (y1 - y) * scale; }  // y up
};

PlotView MakePlotView(const BoundingBox& box, double width) {
  PlotView v;
  v.width = width;
  const double xr = box.max.x() - box.min.x(), yr = box.max.y() - box.min.y();
  v.xr_eff = std::max(xr, 0.05 * yr);
  v.yr_eff = std::max(yr, 0.05 * xr);
  if (!(v.xr_eff > 0) || !(v.yr_eff > 0)) v.xr_eff = v.yr_eff = 1e-3;
  const double plot_w = width - 2 * (kMargin + kFramePad);
  v.scale = std::min(plot_w / v.xr_eff, 1.5 * width / v.yr_eff);
  v.content_w = v.xr_eff * v.scale;
  v.content_h = v.yr_eff * v.scale;
  v.left = kMargin + kFramePad + (plot_w - v.content_w) / 2;
  v.top = kPlotTop + kFramePad;
  v.x0 = box.min.x() - (v.xr_eff - xr) / 2;
  v.y1 = box.max.y() + (v.yr_eff - yr) / 2;
  return v;
}

// Appends "OP x y" for the point (x, y) in px.
void AppendPoint(std::string& d, const PlotView& view, char op, double x, double y) {
  d.push_back(op);
  AppendTenths(d, view.X(x));
  d.push_back(' ');
  AppendTenths(d, view.Y(y));
}

// One <g id="pose-RANK"> group (see the header).
std::string DrawPose(const DrawnPose& pose, const PlotView& view) {
  const double cx = pose.centre.x(), cy = pose.centre.y();
  // Arm length: the farthest hook rest position, else 5% of the view.
  double arm = 0;
  for (const auto& path : pose.hook_paths) {
    arm = std::max(arm, std::hypot(path.first.x() - cx, path.first.y() - cy));
  }
  if (!(arm > 0)) arm = 0.05 * std::max(view.xr_eff, view.yr_eff);
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  std::string cross;
  AppendPoint(cross, view, 'M', cx - arm * c, cy - arm * s);
  AppendPoint(cross, view, 'L', cx + arm * c, cy + arm * s);
  AppendPoint(cross, view, 'M', cx + arm * s, cy - arm * c);
  AppendPoint(cross, view, 'L', cx - arm * s, cy + arm * c);
  std::string hooks;
  for (const auto& [a, b] : pose.hook_paths) {
    AppendPoint(hooks, view, 'M', a.x(), a.y());
    AppendPoint(hooks, view, 'L', b.x(), b.y());
  }
  std::string catches;
  for (const Eigen::Vector3d& q : pose.catches) {
    AppendPoint(catches, view, 'M', q.x(), q.y());
    catches += "h0";
  }
  const std::string rank = std::to_string(pose.rank);
  std::string out = "<g id=\"pose-" + rank + "\" class=\"pose\">\n";
  out += "<path stroke=\"#ffffff\" stroke-width=\"4\" d=\"" + cross + "\"/>\n";
  out +=
      "<path class=\"claw-cross\" stroke=\"#000000\" stroke-width=\"1.5\" d=\"" + cross + "\"/>\n";
  if (!hooks.empty()) {
    out += "<path class=\"hook-paths\" stroke=\"#1f50ff\" stroke-width=\"1.2\" d=\"" + hooks +
           "\"/>\n";
  }
  if (!catches.empty()) {
    out += "<path stroke=\"#000000\" stroke-width=\"6\" d=\"" + catches + "\"/>\n";
    out +=
        "<path class=\"catches\" stroke=\"#00ff00\" stroke-width=\"4\" d=\"" + catches + "\"/>\n";
  }
  const double label_r = std::max(arm * view.scale * 0.25, 6.0);  // px
  out += "<text class=\"pose-label\" x=\"" + Tenths(view.X(cx) + label_r) + "\" y=\"" +
         Tenths(view.Y(cy) - label_r) +
         "\" font-size=\"12\" font-weight=\"bold\" fill=\"#000000\" stroke=\"#ffffff\" "
         "stroke-width=\"0.6\">#" +
         rank + "</text>\n";
  out += "</g>\n";
  return out;
}

// The <g id="poses"> group (see the header), worst rank first so that the
// best is drawn on top.
std::string DrawPoses(const std::vector<DrawnPose>& poses, const PlotView& view) {
  std::vector<const DrawnPose*> order;
  for (const DrawnPose& p : poses) order.push_back(&p);
  std::stable_sort(order.begin(), order.end(),
                   [](const DrawnPose* a, const DrawnPose* b) { return a->rank > b->rank; });
  std::string out = "<g id=\"poses\" fill=\"none\" stroke-linecap=\"round\">\n";
  for (const DrawnPose* pose : order) out += DrawPose(*pose, view);
  out += "</g>\n";
  return out;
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
  for (const DrawnPose& pose : options.poses) {
    bool finite = pose.centre.allFinite() && std::isfinite(pose.yaw_rad);
    for (const auto& [a, b] : pose.hook_paths) finite = finite && a.allFinite() && b.allFinite();
    for (const Eigen::Vector3d& c : pose.catches) finite = finite && c.allFinite();
    if (!finite) {
      return InvalidArgument(name + ": pose #" + std::to_string(pose.rank) +
                             " has a non-finite coordinate or yaw");
    }
  }
  return Status();
}

// Which points get a height dot (every `stride`-th; stride 0: none) and the
// sizes of dots and markers that follow from their density.
struct DotLayout {
  std::size_t stride = 0, dots = 0;
  double dot_radius = 0, marker_size = 0;  // px
};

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

// The <g id="heights"> group: one path of dots per height bucket.
void AppendHeightDots(std::string& body, const PointPatch& analysed, const BoundingBox& box,
                      const PlotView& view, const DotLayout& layout) {
  const double zmin = box.min.z(), zr = box.max.z() - zmin;
  std::vector<std::string> buckets(kHeightBuckets);
  for (std::size_t i = 0; layout.stride > 0 && i < analysed.size(); i += layout.stride) {
    const Eigen::Vector3d& p = analysed.points[i];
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
  body += "<g id=\"heights\" fill=\"none\" stroke-linecap=\"round\" stroke-width=\"" +
          Fixed(2 * layout.dot_radius, 2) + "\">\n";
  for (int b = 0; b < kHeightBuckets; ++b) {
    if (buckets[b].empty()) continue;
    const Rgb c = RampColour((b + 0.5) / kHeightBuckets);
    body += "<path stroke=\"" + Hex(c) + "\" d=\"" + buckets[b] + "\"/>\n";
    std::string().swap(buckets[b]);
  }
  body += "</g>\n";
}

// One legend entry per direction: its marker and its (escaped) line.
struct LegendEntry {
  MarkerShape shape;
  std::string line;
};

// The <g id="graspable"> group: one marker path per direction. Returns the
// legend entries.
std::vector<LegendEntry> AppendMarkers(std::string& body, const PointPatch& analysed,
                                       const std::vector<DirectionPoints>& directions,
                                       std::size_t cap, const PlotView& view, double marker_size) {
  std::vector<LegendEntry> legend;
  body += "<g id=\"graspable\" stroke-width=\"0.4\" stroke-linejoin=\"round\">\n";
  for (std::size_t k = 0; k < directions.size(); ++k) {
    std::vector<std::uint32_t> idx = directions[k].point_indices;
    std::sort(idx.begin(), idx.end());
    idx.erase(std::unique(idx.begin(), idx.end()), idx.end());
    const std::size_t count = idx.size();
    const std::size_t stride = count > cap ? (count + cap - 1) / cap : 1;
    const MarkerShape shape = ShapeFor(directions[k].direction, marker_size);
    const Rgb colour = DirectionColour(k);
    std::string d;
    d.reserve((count / stride + 1) * 32);
    std::size_t drawn = 0;
    for (std::size_t j = 0; j < count; j += stride, ++drawn) {
      const Eigen::Vector3d& p = analysed.points[idx[j]];
      AppendMarker(d, shape, view.X(p.x()), view.Y(p.y()));
    }
    body += "<path id=\"markers-" + std::to_string(k) + "\" fill=\"" + Hex(colour) +
            "\" stroke=\"" + MarkerStroke(colour) + "\" d=\"" + d + "\"/>\n";
    std::string line = "drag " + FormatDirection(directions[k].direction) + ": " +
                       std::to_string(count) + (count == 1 ? " point" : " points");
    if (stride > 1) {
      line += " (every " + Ordinal(stride) + " shown: " + std::to_string(drawn) + " markers)";
    }
    legend.push_back({shape, XmlText(line)});
  }
  body += "</g>\n";
  return legend;
}

// The scale bar at height y (px), about a quarter of the view's width.
void AppendScaleBar(std::string& body, double y, const PlotView& view) {
  const double len = NiceLength(0.25 * view.xr_eff);
  const double px = len * view.scale;
  body += "<g id=\"scale-bar\" stroke=\"#000000\" stroke-width=\"1.5\"><path d=\"M" +
          Tenths(kMargin) + " " + Tenths(y - 4) + "v4h" + Tenths(px) +
          "v-4\" fill=\"none\"/></g>\n";
  body += "<text x=\"" + Tenths(kMargin + px + 8) + "\" y=\"" + Tenths(y + 1) +
          "\" font-size=\"12\">" + XmlText(LengthLabel(len)) + "</text>\n";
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
    for (std::size_t i = 0; i < kRamp.size(); ++i) {
      const double t = static_cast<double>(i) / (kRamp.size() - 1);
      body += "<stop offset=\"" + Fixed(t, 2) + "\" stop-color=\"" + Hex(RampColour(t)) + "\"/>";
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
            "\" width=\"12\" height=\"12\" fill=\"" + Hex(RampColour(0.5)) + "\"/>\n";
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

// The <g id="legend"> group below y (px), one line per direction, then the
// poses' line when there are poses. Returns the y of the last line.
double AppendLegend(std::string& body, double y, const std::vector<LegendEntry>& legend,
                    std::size_t n_poses) {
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
  if (n_poses > 0) {
    y += 20;
    body += "<text id=\"poses-legend\" x=\"" + Tenths(kMargin) + "\" y=\"" + Tenths(y) +
            "\" font-size=\"12\">" +
            XmlText("claw poses: " + std::to_string(n_poses) + " drawn (cross: claw axes, " +
                    "blue: hook paths, green dots: catches)") +
            "</text>\n";
  }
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

}  // namespace

Result<std::string> RenderGraspabilitySvg(const PointPatch& analysed,
                                          const std::vector<DirectionPoints>& directions,
                                          const SvgOptions& options, const std::string& name) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateSvgInput(analysed, directions, options, name));
  const BoundingBox box = ComputeBoundingBox(analysed.points);
  const PlotView view = MakePlotView(box, std::round(options.width_px));
  const DotLayout layout = MakeDotLayout(analysed.size(), options.max_dots, view);

  std::string body;
  body.reserve(layout.dots * 14 + 4096);
  AppendTitleAndFrame(body, analysed, options, view);
  AppendHeightDots(body, analysed, box, view, layout);
  const std::vector<LegendEntry> legend = AppendMarkers(
      body, analysed, directions, options.max_markers_per_direction, view, layout.marker_size);
  if (!options.poses.empty()) body += DrawPoses(options.poses, view);

  // Below the plot: scale bar, colour bar, notes, legend.
  double y = view.top + view.content_h + kFramePad + 26;
  AppendScaleBar(body, y, view);
  y += 22;
  AppendColourBar(body, y, analysed, box);
  y += 46;
  AppendDotNote(body, y, analysed.size(), layout);
  y = AppendLegend(body, y, legend, options.poses.size());
  return WrapSvg(view.width, std::ceil(y + kMargin), body);
}

Status WriteGraspabilitySvg(const std::string& path, const PointPatch& analysed,
                            const std::vector<DirectionPoints>& directions,
                            const SvgOptions& options) {
  Result<std::string> svg = RenderGraspabilitySvg(analysed, directions, options, path);
  if (!svg.ok()) return svg.status();
  return WriteAll(path, *svg);
}

}  // namespace clawplan
