// Tests of WriteGraspabilitySvg / RenderGraspabilitySvg: the document is
// well-formed XML (checked by a small strict parser below), carries the
// legend texts, one marker per graspable point, a flipped y axis, a
// deterministic subsample of the height dots, and reports errors as values.
#include "cli/output/graspability_svg.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/temp_dir.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;
using test_support::ReadFile;
using test_support::TempDir;

// ---------------------------------------------------------------------------
// A minimal strict XML parser: enough to prove the document is well-formed
// (one root, balanced and properly nested tags, quoted attributes without
// duplicates, only the five predefined entities or character references, no
// stray '<' or '&') and to give tests the elements, their attributes and
// their text.

struct Element {
  std::string name;
  std::map<std::string, std::string> attrs;  // entity-decoded
  std::string text;                          // direct character data, decoded
  int depth = 0;
};

struct ParsedXml {
  std::string error;              // empty when well-formed
  std::vector<Element> elements;  // in document order

  std::vector<const Element*> Named(const std::string& name) const {
    std::vector<const Element*> out;
    for (const Element& e : elements) {
      if (e.name == name) out.push_back(&e);
    }
    return out;
  }
  const Element* WithId(const std::string& id) const {
    for (const Element& e : elements) {
      auto it = e.attrs.find("id");
      if (it != e.attrs.end() && it->second == id) return &e;
    }
    return nullptr;
  }
  std::vector<std::string> Texts() const {
    std::vector<std::string> out;
    for (const Element* e : Named("text")) out.push_back(e->text);
    return out;
  }
};

bool IsNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' ||
         c == '.';
}

// Decodes entity and character references; false on a malformed one.
bool Decode(const std::string& raw, std::string& out) {
  out.clear();
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] == '<') return false;
    if (raw[i] != '&') {
      out.push_back(raw[i]);
      continue;
    }
    const std::size_t semi = raw.find(';', i);
    if (semi == std::string::npos) return false;
    const std::string ent = raw.substr(i + 1, semi - i - 1);
    if (ent == "amp")
      out += '&';
    else if (ent == "lt")
      out += '<';
    else if (ent == "gt")
      out += '>';
    else if (ent == "quot")
      out += '"';
    else if (ent == "apos")
      out += '\'';
    else if (ent.size() > 1 && ent[0] == '#' &&
             std::all_of(ent.begin() + 1, ent.end(), [](char c) { return std::isdigit(c); }))
      out += '?';  // a character reference: fine, value irrelevant here
    else
      return false;
    i = semi;
  }
  return true;
}

ParsedXml ParseXml(const std::string& doc) {
  ParsedXml r;
  std::vector<std::size_t> stack;  // indices into r.elements
  int roots = 0;
  std::size_t i = 0;
  auto fail = [&](const std::string& what) {
    r.error = what + " at byte " + std::to_string(i);
    return r;
  };
  while (i < doc.size()) {
    const std::size_t lt = doc.find('<', i);
    const std::string text = doc.substr(i, (lt == std::string::npos ? doc.size() : lt) - i);
    std::string decoded;
    if (!Decode(text, decoded)) return fail("bad character data");
    if (stack.empty()) {
      if (decoded.find_first_not_of(" \t\r\n") != std::string::npos) {
        return fail("text outside the root element");
      }
    } else {
      r.elements[stack.back()].text += decoded;
    }
    if (lt == std::string::npos) break;
    i = lt;
    if (doc.compare(i, 4, "<!--") == 0) {
      const std::size_t end = doc.find("-->", i + 4);
      if (end == std::string::npos) return fail("unterminated comment");
      i = end + 3;
      continue;
    }
    if (doc.compare(i, 2, "</") == 0) {
      std::size_t j = i + 2;
      while (j < doc.size() && IsNameChar(doc[j])) ++j;
      const std::string name = doc.substr(i + 2, j - i - 2);
      while (j < doc.size() && std::isspace(static_cast<unsigned char>(doc[j]))) ++j;
      if (j >= doc.size() || doc[j] != '>') return fail("bad closing tag");
      if (stack.empty() || r.elements[stack.back()].name != name) {
        return fail("closing tag </" + name + "> does not match");
      }
      stack.pop_back();
      i = j + 1;
      continue;
    }
    // Start tag.
    std::size_t j = i + 1;
    while (j < doc.size() && IsNameChar(doc[j])) ++j;
    Element e;
    e.name = doc.substr(i + 1, j - i - 1);
    if (e.name.empty() || !std::isalpha(static_cast<unsigned char>(e.name[0]))) {
      return fail("bad element name");
    }
    e.depth = static_cast<int>(stack.size());
    bool self_closing = false;
    for (;;) {
      const std::size_t before = j;
      while (j < doc.size() && std::isspace(static_cast<unsigned char>(doc[j]))) ++j;
      if (j >= doc.size()) return fail("unterminated tag");
      if (doc[j] == '>') {
        ++j;
        break;
      }
      if (doc.compare(j, 2, "/>") == 0) {
        self_closing = true;
        j += 2;
        break;
      }
      if (j == before) return fail("no space before attribute");
      std::size_t k = j;
      while (k < doc.size() && IsNameChar(doc[k])) ++k;
      const std::string attr = doc.substr(j, k - j);
      if (attr.empty() || k + 1 >= doc.size() || doc[k] != '=' ||
          (doc[k + 1] != '"' && doc[k + 1] != '\'')) {
        return fail("bad attribute");
      }
      const char quote = doc[k + 1];
      const std::size_t close = doc.find(quote, k + 2);
      if (close == std::string::npos) return fail("unterminated attribute");
      std::string value;
      if (!Decode(doc.substr(k + 2, close - k - 2), value)) return fail("bad attribute value");
      if (!e.attrs.emplace(attr, value).second) return fail("duplicate attribute " + attr);
      j = close + 1;
    }
    if (stack.empty()) {
      if (++roots > 1) return fail("second root element");
    }
    r.elements.push_back(std::move(e));
    if (!self_closing) stack.push_back(r.elements.size() - 1);
    i = j;
  }
  if (!stack.empty()) {
    i = doc.size();
    return fail("unclosed <" + r.elements[stack.back()].name + ">");
  }
  if (roots != 1) return fail("no root element");
  return r;
}

// Points of a path's "M x y" subpaths, in order.
std::vector<std::pair<double, double>> MoveTos(const std::string& d) {
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = d.find('M'); i != std::string::npos; i = d.find('M', i + 1)) {
    std::istringstream in(d.substr(i + 1, 40));
    double x = 0, y = 0;
    in >> x >> y;
    out.emplace_back(x, y);
  }
  return out;
}

std::size_t CountMarkers(const ParsedXml& xml, std::size_t k) {
  const Element* e = xml.WithId("markers-" + std::to_string(k));
  if (e == nullptr) return static_cast<std::size_t>(-1);
  return MoveTos(e->attrs.at("d")).size();
}

// The <path> elements inside <g id="heights">, in order.
std::vector<const Element*> HeightPaths(const ParsedXml& xml) {
  std::vector<const Element*> out;
  bool inside = false;
  int depth = 0;
  for (const Element& e : xml.elements) {
    if (inside && e.depth <= depth) inside = false;
    if (e.attrs.count("id") && e.attrs.at("id") == "heights") {
      inside = true;
      depth = e.depth;
      continue;
    }
    if (inside && e.name == "path") out.push_back(&e);
  }
  return out;
}

std::size_t CountDots(const ParsedXml& xml) {
  std::size_t n = 0;
  for (const Element* e : HeightPaths(xml)) n += MoveTos(e->attrs.at("d")).size();
  return n;
}

bool HasText(const ParsedXml& xml, const std::string& text) {
  const auto texts = xml.Texts();
  return std::find(texts.begin(), texts.end(), text) != texts.end();
}

// ---------------------------------------------------------------------------

// nx x ny grid at `spacing` metres, z = 10 µm * (col + row), origin offset.
PointPatch Grid(std::size_t nx, std::size_t ny, double spacing = 1e-3) {
  PointPatch p;
  p.origin = Eigen::Vector3d(0.1, 0.2, 0.003);
  p.source = "grid.xyz";
  for (std::size_t r = 0; r < ny; ++r) {
    for (std::size_t c = 0; c < nx; ++c) {
      p.points.emplace_back(c * spacing, r * spacing, 1e-5 * static_cast<double>(c + r));
    }
  }
  p.width = nx;
  p.height = ny;
  return p;
}

std::vector<std::uint32_t> Range(std::uint32_t n) {
  std::vector<std::uint32_t> v(n);
  for (std::uint32_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

TEST(GraspabilitySvgTest, WellFormedWithLegendMarkersAndHeights) {
  TempDir tmp;
  const PointPatch patch = Grid(6, 5);
  const std::vector<DirectionPoints> dirs = {
      {Eigen::Vector3d(0, -1, 0), {0, 7, 29}},
      {Eigen::Vector3d(1, 0, 0), {4, 3}},
      {Eigen::Vector3d(0, 0, -1), {}},
  };
  SvgOptions options;
  options.title = "Test wall";
  const std::string path = tmp.File("out.svg");
  const Status st = WriteGraspabilitySvg(path, patch, dirs, options);
  ASSERT_TRUE(st.ok()) << st.ToString();
  const std::string doc = ReadFile(path);
  ASSERT_EQ(doc.rfind("<svg", 0), 0u) << doc.substr(0, 80);
  const ParsedXml xml = ParseXml(doc);
  ASSERT_EQ(xml.error, "");
  EXPECT_EQ(xml.elements.front().name, "svg");
  EXPECT_EQ(xml.elements.front().attrs.at("xmlns"), "http://www.w3.org/2000/svg");

  EXPECT_TRUE(HasText(xml, "Test wall"));
  EXPECT_TRUE(HasText(xml, "drag (0,-1,0): 3 points"));
  EXPECT_TRUE(HasText(xml, "drag (1,0,0): 2 points"));
  EXPECT_TRUE(HasText(xml, "drag (0,0,-1): 0 points"));
  EXPECT_TRUE(HasText(xml, "height dots: all 30 points"));
  // Absolute z: origin 3 mm, relative z 0 .. 90 µm.
  ASSERT_NE(xml.WithId("z-min"), nullptr);
  ASSERT_NE(xml.WithId("z-max"), nullptr);
  EXPECT_EQ(xml.WithId("z-min")->text, "3000.0 \u00b5m");
  EXPECT_EQ(xml.WithId("z-max")->text, "3090.0 \u00b5m");
  // The grid is 5 mm wide: a 1 mm scale bar.
  EXPECT_TRUE(HasText(xml, "1 mm"));

  EXPECT_EQ(CountMarkers(xml, 0), 3u);
  EXPECT_EQ(CountMarkers(xml, 1), 2u);
  EXPECT_EQ(CountMarkers(xml, 2), 0u);
  EXPECT_EQ(xml.WithId("markers-3"), nullptr);
  EXPECT_EQ(xml.WithId("markers-0")->attrs.at("fill"), "#e41a1c");
  EXPECT_EQ(xml.WithId("markers-1")->attrs.at("fill"), "#ffffff");
  EXPECT_EQ(xml.WithId("markers-2")->attrs.at("fill"), "#000000");
  EXPECT_EQ(CountDots(xml), 30u);

  // Heights: the lowest and highest points fall in different colour
  // buckets, drawn lowest first with the ramp's end colours.
  std::vector<std::string> strokes;
  for (const Element* e : HeightPaths(xml)) strokes.push_back(e->attrs.at("stroke"));
  ASSERT_GE(strokes.size(), 2u);
  EXPECT_NE(strokes.front(), strokes.back());
  // The colour bar runs from the ramp's dark purple to its yellow.
  const auto stops = xml.Named("stop");
  ASSERT_GE(stops.size(), 2u);
  EXPECT_EQ(stops.front()->attrs.at("stop-color"), "#440154");
  EXPECT_EQ(stops.back()->attrs.at("stop-color"), "#fde725");

  // The file is exactly what RenderGraspabilitySvg returns.
  Result<std::string> rendered = RenderGraspabilitySvg(patch, dirs, options);
  ASSERT_TRUE(rendered.ok()) << rendered.status().ToString();
  EXPECT_EQ(*rendered, doc);
}

TEST(GraspabilitySvgTest, YAxisPointsUpAndAspectIsKept) {
  PointPatch patch;
  patch.origin = Eigen::Vector3d(5, 7, 0);
  patch.points = {{0, 0, 0}, {0, 1e-3, 0}, {1e-3, 0, 0}, {2e-3, 2e-3, 0}};
  const std::vector<DirectionPoints> dirs = {{Eigen::Vector3d(0, -1, 0), {0, 1, 2}}};
  Result<std::string> doc = RenderGraspabilitySvg(patch, dirs);
  ASSERT_TRUE(doc.ok()) << doc.status().ToString();
  const ParsedXml xml = ParseXml(*doc);
  ASSERT_EQ(xml.error, "");

  // Markers: same shape for every point, so their first corners compare like
  // the points. Point 1 (larger y) is drawn higher up, i.e. smaller SVG y.
  const auto m = MoveTos(xml.WithId("markers-0")->attrs.at("d"));
  ASSERT_EQ(m.size(), 3u);
  EXPECT_LT(m[1].second, m[0].second);
  EXPECT_DOUBLE_EQ(m[1].first, m[0].first);
  EXPECT_GT(m[2].first, m[0].first);
  EXPECT_DOUBLE_EQ(m[2].second, m[0].second);
  // 1 mm is the same number of px along x and y (within the 0.1 px rounding).
  EXPECT_NEAR(m[2].first - m[0].first, m[0].second - m[1].second, 0.21);

  // Height dots (all one bucket, in point order) agree.
  std::vector<std::pair<double, double>> dots;
  for (const Element* e : HeightPaths(xml)) {
    const auto d = MoveTos(e->attrs.at("d"));
    dots.insert(dots.end(), d.begin(), d.end());
  }
  ASSERT_EQ(dots.size(), 4u);
  EXPECT_LT(dots[1].second, dots[0].second);
  EXPECT_LT(dots[3].second, dots[1].second);
  EXPECT_GT(dots[3].first, dots[2].first);
  // Flat patch: the colour bar says so.
  ASSERT_NE(xml.WithId("z-min"), nullptr);
  EXPECT_EQ(xml.WithId("z-min")->text, "z = 0.0 \u00b5m (flat)");
}

TEST(GraspabilitySvgTest, SubsamplesHeightDotsButKeepsEveryMarker) {
  const PointPatch patch = Grid(40, 25, 4e-6);  // 1000 points
  const std::vector<DirectionPoints> dirs = {
      {Eigen::Vector3d(0, -1, 0), Range(300)},
      {Eigen::Vector3d(-1, 0, 0), {999}},
  };
  SvgOptions options;
  options.max_dots = 100;
  Result<std::string> doc = RenderGraspabilitySvg(patch, dirs, options);
  ASSERT_TRUE(doc.ok()) << doc.status().ToString();
  ParsedXml xml = ParseXml(*doc);
  ASSERT_EQ(xml.error, "");
  EXPECT_EQ(CountDots(xml), 100u);
  EXPECT_TRUE(HasText(xml, "height dots: every 10th of 1000 points (100 shown)"));
  EXPECT_EQ(CountMarkers(xml, 0), 300u);
  EXPECT_EQ(CountMarkers(xml, 1), 1u);
  EXPECT_TRUE(HasText(xml, "drag (0,-1,0): 300 points"));
  EXPECT_TRUE(HasText(xml, "drag (-1,0,0): 1 point"));
  // 4 µm grid, 156 µm wide: the scale bar is in µm.
  EXPECT_TRUE(HasText(xml, "20 \u00b5m"));

  // ceil(1000 / 300) = 4: every 4th point, 250 dots, never more than asked.
  options.max_dots = 300;
  doc = RenderGraspabilitySvg(patch, dirs, options);
  ASSERT_TRUE(doc.ok());
  xml = ParseXml(*doc);
  ASSERT_EQ(xml.error, "");
  EXPECT_EQ(CountDots(xml), 250u);
  EXPECT_TRUE(HasText(xml, "height dots: every 4th of 1000 points (250 shown)"));
  EXPECT_EQ(CountMarkers(xml, 0), 300u);

  options.max_dots = 0;
  doc = RenderGraspabilitySvg(patch, dirs, options);
  ASSERT_TRUE(doc.ok());
  xml = ParseXml(*doc);
  ASSERT_EQ(xml.error, "");
  EXPECT_EQ(CountDots(xml), 0u);
  EXPECT_EQ(CountMarkers(xml, 0), 300u);
}

TEST(GraspabilitySvgTest, CapsMarkersPerDirectionAndSaysSo) {
  const PointPatch patch = Grid(40, 25, 4e-6);
  std::vector<std::uint32_t> idx = Range(300);
  idx.insert(idx.end(), {5, 5, 17});  // duplicates count once
  const std::vector<DirectionPoints> dirs = {{Eigen::Vector3d(0, -1, 0), idx}};
  SvgOptions options;
  options.max_markers_per_direction = 50;
  Result<std::string> doc = RenderGraspabilitySvg(patch, dirs, options);
  ASSERT_TRUE(doc.ok()) << doc.status().ToString();
  const ParsedXml xml = ParseXml(*doc);
  ASSERT_EQ(xml.error, "");
  EXPECT_EQ(CountMarkers(xml, 0), 50u);
  EXPECT_TRUE(HasText(xml, "drag (0,-1,0): 300 points (every 6th shown: 50 markers)"));
}

TEST(GraspabilitySvgTest, LargeCloudDefaultsKeepTheFileSmall) {
  const PointPatch patch = Grid(500, 500, 4e-6);  // 250,000 points > 200,000
  const std::vector<DirectionPoints> dirs = {{Eigen::Vector3d(0, -1, 0), Range(20000)},
                                             {Eigen::Vector3d(0, 1, 0), {249999}}};
  Result<std::string> doc = RenderGraspabilitySvg(patch, dirs);
  ASSERT_TRUE(doc.ok()) << doc.status().ToString();
  EXPECT_LT(doc->size(), 4u << 20);
  const ParsedXml xml = ParseXml(*doc);
  ASSERT_EQ(xml.error, "");
  EXPECT_EQ(CountDots(xml), 125000u);
  EXPECT_TRUE(HasText(xml, "height dots: every 2nd of 250000 points (125000 shown)"));
  EXPECT_EQ(CountMarkers(xml, 0), 20000u);
  EXPECT_EQ(CountMarkers(xml, 1), 1u);
}

TEST(GraspabilitySvgTest, EscapesTitleAndSource) {
  PointPatch patch = Grid(3, 3);
  patch.source = std::string("we<ird>&\"name\x01\xff\xc3\xa9.xyz");
  SvgOptions options;
  options.title = "Wall <A> & 'B'";
  Result<std::string> doc = RenderGraspabilitySvg(patch, {}, options);
  ASSERT_TRUE(doc.ok()) << doc.status().ToString();
  const ParsedXml xml = ParseXml(*doc);
  ASSERT_EQ(xml.error, "");
  EXPECT_TRUE(HasText(xml, "Wall <A> & 'B'"));
  EXPECT_TRUE(
      HasText(xml, "we<ird>&\"name ?\xc3\xa9.xyz: 9 points analysed, top view (x right, y up)"));
  EXPECT_EQ(doc->find("\xff"), std::string::npos);
}

TEST(GraspabilitySvgTest, MinimalParserRejectsBrokenDocuments) {
  // The checker itself must be able to fail.
  EXPECT_NE(ParseXml("<svg><g></svg>").error, "");
  EXPECT_NE(ParseXml("<svg><text>a < b</text></svg>").error, "");
  EXPECT_NE(ParseXml("<svg a=\"1\" a=\"2\"/>").error, "");
  EXPECT_NE(ParseXml("<svg>&bogus;</svg>").error, "");
  EXPECT_NE(ParseXml("<svg/><svg/>").error, "");
  EXPECT_NE(ParseXml("<svg x=1/>").error, "");
  EXPECT_EQ(ParseXml("<svg a=\"&amp;\"><g/><text>x &lt; y</text></svg>").error, "");
}

TEST(GraspabilitySvgTest, Errors) {
  TempDir tmp;
  const PointPatch patch = Grid(3, 3);
  const std::string path = tmp.File("e.svg");

  Status st = WriteGraspabilitySvg(path, PointPatch{}, {});
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(st.message(), HasSubstr(path));
  EXPECT_THAT(st.message(), HasSubstr("empty"));
  EXPECT_FALSE(std::filesystem::exists(path));

  st = WriteGraspabilitySvg(path, patch, {{Eigen::Vector3d(0, -1, 0), {2, 57}}});
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(st.message(), HasSubstr("point_indices[1] = 57"));
  EXPECT_THAT(st.message(), HasSubstr("9 points"));
  EXPECT_FALSE(std::filesystem::exists(path));

  st = WriteGraspabilitySvg(path, patch,
                            {{Eigen::Vector3d(0, -1, 0), {}}, {Eigen::Vector3d(1, 0, 0), {9}}});
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(st.message(), HasSubstr("direction 1"));

  PointPatch bad = patch;
  bad.points[4].y() = std::numeric_limits<double>::quiet_NaN();
  st = WriteGraspabilitySvg(path, bad, {});
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(st.message(), HasSubstr("point 4"));

  st = WriteGraspabilitySvg(path, patch,
                            {{Eigen::Vector3d(std::numeric_limits<double>::infinity(), 0, 0), {}}});
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);

  SvgOptions narrow;
  narrow.width_px = 10;
  st = WriteGraspabilitySvg(path, patch, {}, narrow);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(st.message(), HasSubstr("width_px"));
  SvgOptions no_markers;
  no_markers.max_markers_per_direction = 0;
  EXPECT_EQ(WriteGraspabilitySvg(path, patch, {}, no_markers).code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(std::filesystem::exists(path));

  const std::string unreachable = tmp.File("no/such/dir/e.svg");
  st = WriteGraspabilitySvg(unreachable, patch, {});
  EXPECT_EQ(st.code(), StatusCode::kUnavailable);
  EXPECT_THAT(st.message(), HasSubstr(unreachable));

  // A directory in the way: cannot be created either.
  st = WriteGraspabilitySvg(tmp.File(""), patch, {});
  EXPECT_EQ(st.code(), StatusCode::kUnavailable);

  // And the good case replaces an existing file.
  { std::ofstream(path) << "old content that is long enough to notice"; }
  ASSERT_TRUE(WriteGraspabilitySvg(path, patch, {}).ok());
  EXPECT_EQ(ReadFile(path).rfind("<svg", 0), 0u);
}

}  // namespace
}  // namespace clawplan
