// Tests of WriteGraspabilitySvg / RenderGraspabilitySvg: the document is
// well-formed XML (checked by a small strict parser below), carries the
// legend texts, one marker per graspable point, a flipped y axis, a
// deterministic subsample of the height dots, and reports errors as values.
#include "cli/output/graspability_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

using test_support::ReadFile;
using test_support::TempDir;
using ::testing::HasSubstr;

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

// Whether the element's class list holds `cls`.
bool HasClass(const Element& e, const std::string& cls) {
  auto it = e.attrs.find("class");
  if (it == e.attrs.end()) return false;
  std::istringstream in(it->second);
  for (std::string word; in >> word;) {
    if (word == cls) return true;
  }
  return false;
}

// Position in document order of the element with this id, -1 if none.
long IndexOfId(const ParsedXml& xml, const std::string& id) {
  for (std::size_t i = 0; i < xml.elements.size(); ++i) {
    auto it = xml.elements[i].attrs.find("id");
    if (it != xml.elements[i].attrs.end() && it->second == id) return static_cast<long>(i);
  }
  return -1;
}

// The elements inside the element with this id (empty if none), in order.
std::vector<const Element*> Inside(const ParsedXml& xml, const std::string& id) {
  std::vector<const Element*> out;
  const long at = IndexOfId(xml, id);
  if (at < 0) return out;
  const int depth = xml.elements[at].depth;
  for (std::size_t i = at + 1; i < xml.elements.size() && xml.elements[i].depth > depth; ++i) {
    out.push_back(&xml.elements[i]);
  }
  return out;
}

// Those of `elements` with class `cls`.
std::vector<const Element*> WithClass(const std::vector<const Element*>& elements,
                                      const std::string& cls) {
  std::vector<const Element*> out;
  for (const Element* e : elements) {
    if (HasClass(*e, cls)) out.push_back(e);
  }
  return out;
}

// The <title> right after `e` in document order (its first child), or "".
std::string TitleOf(const ParsedXml& xml, const Element* e) {
  const std::size_t i = static_cast<std::size_t>(e - xml.elements.data());
  if (i + 1 < xml.elements.size() && xml.elements[i + 1].name == "title" &&
      xml.elements[i + 1].depth == e->depth + 1) {
    return xml.elements[i + 1].text;
  }
  return "";
}

// Sum of |offsets| of the first marker's relative outline ("M x yl a b c dz"):
// a measure of its size.
double FirstMarkerExtent(const std::string& d) {
  const std::size_t l = d.find('l'), z = d.find('z');
  if (l == std::string::npos || z == std::string::npos || z < l) return -1;
  std::istringstream in(d.substr(l + 1, z - l - 1));
  double sum = 0;
  for (double v; in >> v;) sum += std::abs(v);
  return sum;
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
  EXPECT_TRUE(HasText(xml,
                      "we<ird>&\"name ?\xc3\xa9.xyz: 9 points analysed, "
                      "top view (x right, y up)"));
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

// ---------------------------------------------------------------------------
// Claw poses and fine patches.

using Kind = DrawnHook::Kind;

// A hook from rest to end; an exact catch catches half-way.
DrawnHook Hook(Kind kind, const Eigen::Vector3d& rest, const Eigen::Vector3d& end,
               double probability = 0) {
  DrawnHook h;
  h.rest = rest;
  h.end = end;
  h.kind = kind;
  h.catch_point = (rest + end) / 2;
  h.probability = probability;
  return h;
}

// The two ends of a one-segment path "Mx yLx y".
std::pair<std::pair<double, double>, std::pair<double, double>> Segment(const std::string& d) {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  EXPECT_EQ(std::sscanf(d.c_str(), "M%lf %lfL%lf %lf", &x0, &y0, &x1, &y1), 4) << d;
  return {{x0, y0}, {x1, y1}};
}

// Relative luminance-like brightness of "#rrggbb".
double Brightness(const std::string& hex) {
  const unsigned long v = std::stoul(hex.substr(1), nullptr, 16);
  return 0.299 * ((v >> 16) & 255) + 0.587 * ((v >> 8) & 255) + 0.114 * (v & 255);
}

TEST(GraspabilitySvgTest, PosesLieOverPaleMarkers) {
  const PointPatch patch = Grid(20, 20);  // 19 mm square
  const std::vector<DirectionPoints> dirs = {{Eigen::Vector3d(0, -1, 0), Range(40)},
                                             {Eigen::Vector3d(1, 0, 0), {5}}};
  Result<std::string> plain_doc = RenderGraspabilitySvg(patch, dirs);
  ASSERT_TRUE(plain_doc.ok()) << plain_doc.status().ToString();
  const ParsedXml plain = ParseXml(*plain_doc);
  ASSERT_EQ(plain.error, "");

  SvgOptions options;
  DrawnPose best;
  best.centre = {9e-3, 9e-3, 0};
  best.rank = 1;
  best.feasible_probability = 0.83;
  best.hooks = {Hook(Kind::kExactCatch, {9e-3, 14e-3, 0}, {9e-3, 11e-3, 0})};
  DrawnPose second;
  second.centre = {4e-3, 4e-3, 0};
  second.rank = 2;
  second.feasible = false;
  second.feasible_probability = 0.2;
  options.poses = {best, second};
  Result<std::string> doc = RenderGraspabilitySvg(patch, dirs, options);
  ASSERT_TRUE(doc.ok()) << doc.status().ToString();
  const ParsedXml xml = ParseXml(*doc);
  ASSERT_EQ(xml.error, "");

  // Without poses: opaque outlined markers, full-opacity heights, no pose
  // layer.
  const Element* opaque = plain.WithId("markers-0");
  ASSERT_NE(opaque, nullptr);
  EXPECT_EQ(opaque->attrs.count("fill-opacity"), 0u);
  EXPECT_EQ(opaque->attrs.at("stroke"), "#000000");
  EXPECT_EQ(plain.WithId("heights")->attrs.count("opacity"), 0u);
  for (const char* id :
       {"poses", "pose-labels", "pose-legend", "poses-legend", "fine-patches", "insets"}) {
    EXPECT_EQ(plain.WithId(id), nullptr) << id;
  }

  // With poses: the markers are pale, smaller and without outline, all still
  // there; the heights are lighter.
  const Element* pale = xml.WithId("markers-0");
  ASSERT_NE(pale, nullptr);
  EXPECT_EQ(pale->attrs.at("fill-opacity"), "0.40");
  EXPECT_EQ(pale->attrs.at("stroke"), "none");
  EXPECT_EQ(pale->attrs.at("fill"), opaque->attrs.at("fill"));
  EXPECT_LT(FirstMarkerExtent(pale->attrs.at("d")), FirstMarkerExtent(opaque->attrs.at("d")));
  EXPECT_EQ(CountMarkers(xml, 0), 40u);
  EXPECT_EQ(CountMarkers(xml, 1), 1u);
  EXPECT_EQ(xml.WithId("heights")->attrs.at("opacity"), "0.55");
  EXPECT_EQ(CountDots(xml), 400u);

  // Layers: heights, markers, poses (worst first), then every label (worst
  // first).
  EXPECT_LT(IndexOfId(xml, "heights"), IndexOfId(xml, "graspable"));
  EXPECT_LT(IndexOfId(xml, "markers-1"), IndexOfId(xml, "poses"));
  EXPECT_LT(IndexOfId(xml, "pose-2"), IndexOfId(xml, "pose-1"));
  EXPECT_LT(IndexOfId(xml, "pose-1"), IndexOfId(xml, "pose-labels"));
  EXPECT_LT(IndexOfId(xml, "pose-label-2"), IndexOfId(xml, "pose-label-1"));

  // Labels: the number over a white halo, P(feasible) in the tooltip.
  const auto label = Inside(xml, "pose-label-1");
  const auto halo = WithClass(label, "pose-label-halo"), rank = WithClass(label, "pose-rank");
  ASSERT_EQ(halo.size(), 1u);
  ASSERT_EQ(rank.size(), 1u);
  EXPECT_LT(halo[0], rank[0]);
  EXPECT_EQ(halo[0]->attrs.at("stroke"), "#ffffff");
  EXPECT_EQ(rank[0]->text, "#1");
  EXPECT_EQ(halo[0]->text, "#1");
  EXPECT_EQ(TitleOf(xml, xml.WithId("pose-label-1")), "pose #1: feasible, P(feasible) = 0.83");
  EXPECT_EQ(TitleOf(xml, xml.WithId("pose-label-2")), "pose #2: infeasible, P(feasible) = 0.20");

  // The infeasible pose's cross is dashed; the cross is centred on the claw.
  EXPECT_TRUE(HasClass(*xml.WithId("pose-2"), "infeasible"));
  EXPECT_FALSE(HasClass(*xml.WithId("pose-1"), "infeasible"));
  const auto cross1 = WithClass(Inside(xml, "pose-1"), "claw-cross");
  const auto cross2 = WithClass(Inside(xml, "pose-2"), "claw-cross");
  ASSERT_EQ(cross1.size(), 1u);
  ASSERT_EQ(cross2.size(), 1u);
  EXPECT_EQ(cross1[0]->attrs.count("stroke-dasharray"), 0u);
  EXPECT_EQ(cross2[0]->attrs.count("stroke-dasharray"), 1u);
  // Pose 1's second axis (yaw 0: vertical) ends at its hook's rest, 5 mm up.
  const std::string& d = cross1[0]->attrs.at("d");
  ASSERT_EQ(MoveTos(d).size(), 2u);
  const auto vertical = Segment(d.substr(d.find('M', 1)));
  const auto catch_path = WithClass(Inside(xml, "pose-1"), "hook-catch");
  ASSERT_EQ(catch_path.size(), 1u);
  const auto hook = Segment(catch_path[0]->attrs.at("d"));
  EXPECT_NEAR(vertical.second.first, hook.first.first, 0.11);
  EXPECT_NEAR(vertical.second.second, hook.first.second, 0.11);
  EXPECT_NEAR(vertical.second.second - vertical.first.second, -2 * 5e-3 * 840 / 19e-3, 0.2);

  const Element* legend = xml.WithId("poses-legend");
  ASSERT_NE(legend, nullptr);
  EXPECT_EQ(legend->text.rfind("claw poses: 2 drawn", 0), 0u) << legend->text;
}

TEST(GraspabilitySvgTest, EveryHookKindIsDrawnWithItsClass) {
  const PointPatch patch = Grid(20, 20);
  SvgOptions options;
  DrawnPose pose;
  pose.centre = {9e-3, 9e-3, 0};
  pose.hooks = {Hook(Kind::kExactCatch, {9e-3, 15e-3, 0}, {9e-3, 11e-3, 0}),
                Hook(Kind::kExactMiss, {9e-3, 3e-3, 0}, {9e-3, 7e-3, 0}),
                Hook(Kind::kEstimated, {3e-3, 9e-3, 0}, {7e-3, 9e-3, 0}, 0.25),
                Hook(Kind::kEstimated, {15e-3, 9e-3, 0}, {11e-3, 9e-3, 0}, 0.9)};
  options.poses = {pose};
  Result<std::string> doc = RenderGraspabilitySvg(patch, {}, options);
  ASSERT_TRUE(doc.ok()) << doc.status().ToString();
  const ParsedXml xml = ParseXml(*doc);
  ASSERT_EQ(xml.error, "");
  const auto in = Inside(xml, "pose-1");

  // Exact catch: its path and a dot half-way along it, over a halo.
  const auto catches = WithClass(in, "hook-catch");
  const auto dots = WithClass(in, "catch-dot");
  const auto dot_halos = WithClass(in, "catch-halo");
  ASSERT_EQ(catches.size(), 1u);
  ASSERT_EQ(dots.size(), 1u);
  ASSERT_EQ(dot_halos.size(), 1u);
  EXPECT_LT(dot_halos[0], dots[0]);
  const auto [rest, end] = Segment(catches[0]->attrs.at("d"));
  const auto dot = MoveTos(dots[0]->attrs.at("d"));
  ASSERT_EQ(dot.size(), 1u);
  EXPECT_NEAR(dot[0].first, (rest.first + end.first) / 2, 0.11);
  EXPECT_NEAR(dot[0].second, (rest.second + end.second) / 2, 0.11);
  EXPECT_LT(rest.second, end.second);  // rest 15 mm up, drawn higher
  EXPECT_EQ(catches[0]->attrs.at("stroke"), dots[0]->attrs.at("stroke"));

  // Exact miss: one thin grey path.
  const auto misses = WithClass(in, "hook-miss");
  ASSERT_EQ(misses.size(), 1u);
  EXPECT_EQ(MoveTos(misses[0]->attrs.at("d")).size(), 1u);
  EXPECT_EQ(misses[0]->attrs.at("stroke"), "#787878");

  // Estimated: one path each, ramp-coloured, P in the tooltip.
  const auto estimated = WithClass(in, "hook-estimated");
  ASSERT_EQ(estimated.size(), 2u);
  EXPECT_EQ(TitleOf(xml, estimated[0]), "pose #1, hook 2: estimated P(catch) = 0.25");
  EXPECT_EQ(TitleOf(xml, estimated[1]), "pose #1, hook 3: estimated P(catch) = 0.90");
  EXPECT_GT(std::stod(estimated[0]->attrs.at("stroke-width")),
            std::stod(misses[0]->attrs.at("stroke-width")));
  for (const Element* e : estimated) {
    EXPECT_NE(e->attrs.at("stroke"), catches[0]->attrs.at("stroke"));
    EXPECT_NE(e->attrs.at("stroke"), misses[0]->attrs.at("stroke"));
  }

  // One white halo under the caught and estimated paths (not the miss), first.
  const auto halos = WithClass(in, "hook-halo");
  ASSERT_EQ(halos.size(), 1u);
  EXPECT_EQ(MoveTos(halos[0]->attrs.at("d")).size(), 3u);
  EXPECT_LT(halos[0], misses[0]);
  EXPECT_LT(misses[0], estimated[0]);
  EXPECT_LT(estimated[1], catches[0]);

  // The legend explains each kind and shows the ramp.
  for (const char* cls :
       {"legend-claw-cross", "legend-exact-catch", "legend-exact-miss", "legend-estimated"}) {
    EXPECT_EQ(WithClass(Inside(xml, "pose-legend"), cls).size(), 1u) << cls;
  }
  std::vector<std::string> stops;
  for (const Element* e : Inside(xml, "pramp")) stops.push_back(e->attrs.at("stop-color"));
  ASSERT_GE(stops.size(), 2u);
  EXPECT_EQ(stops.front(), "#fdbb84");
  EXPECT_EQ(stops.back(), "#7f0000");
}

TEST(GraspabilitySvgTest, RampColourChangesWithProbability) {
  const PointPatch patch = Grid(20, 20);
  SvgOptions options;
  DrawnPose pose;
  pose.centre = {9e-3, 9e-3, 0};
  const std::vector<double> ps = {0, 0.25, 0.5, 0.75, 1};
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double x = 2e-3 + 3e-3 * static_cast<double>(i);
    pose.hooks.push_back(Hook(Kind::kEstimated, {x, 2e-3, 0}, {x, 8e-3, 0}, ps[i]));
  }
  options.poses = {pose};
  Result<std::string> doc = RenderGraspabilitySvg(patch, {}, options);
  ASSERT_TRUE(doc.ok()) << doc.status().ToString();
  const ParsedXml xml = ParseXml(*doc);
  ASSERT_EQ(xml.error, "");
  const auto estimated = WithClass(Inside(xml, "pose-1"), "hook-estimated");
  ASSERT_EQ(estimated.size(), ps.size());
  EXPECT_EQ(estimated.front()->attrs.at("stroke"), "#fdbb84");  // light at P = 0
  EXPECT_EQ(estimated.back()->attrs.at("stroke"),
            "#7f0000");  // dark red at P = 1
  for (std::size_t i = 1; i < estimated.size(); ++i) {
    EXPECT_LT(Brightness(estimated[i]->attrs.at("stroke")),
              Brightness(estimated[i - 1]->attrs.at("stroke")))
        << "P " << ps[i - 1] << " -> " << ps[i];
  }
}

TEST(GraspabilitySvgTest, FinePatchOutlineAndInset) {
  const PointPatch patch = Grid(20, 20);  // origin (0.1, 0.2, 0.003), 19 mm square
  // A 1.8 mm fine patch with its own origin, 5 mm right and 6 mm up of the
  // analysed patch's, 0.1 mm higher; a second one that no hook crosses.
  PointPatch fine = Grid(10, 10, 2e-4);
  fine.origin = patch.origin + Eigen::Vector3d(5e-3, 6e-3, 1e-4);
  PointPatch other = Grid(5, 5, 2e-4);
  other.origin = patch.origin + Eigen::Vector3d(14e-3, 14e-3, 0);
  SvgOptions options;
  options.fine_patches = {{"left arm", &fine, {{Eigen::Vector3d(0, -1, 0), {3, 4, 50}}}},
                          {"right arm", &other, {}}};
  // A pose centred on the fine patch's lower-left corner; one hook catches
  // inside the patch at (0.9, 0.5) mm of it, one misses far away.
  DrawnPose pose;
  pose.centre = {5e-3, 6e-3, 0};
  pose.hooks = {Hook(Kind::kExactCatch, {5.9e-3, 7.5e-3, 0}, {5.9e-3, 5.5e-3, 0}),
                Hook(Kind::kExactMiss, {1e-3, 1e-3, 0}, {2e-3, 1e-3, 0})};
  options.poses = {pose};
  Result<std::string> doc = RenderGraspabilitySvg(patch, {}, options);
  ASSERT_TRUE(doc.ok()) << doc.status().ToString();
  const ParsedXml xml = ParseXml(*doc);
  ASSERT_EQ(xml.error, "");

  // Outline at the claw scale, placed by absolute position: its lower-left
  // corner on the claw centre; 1.8 mm of 19 mm across 840 px.
  const Element* outline = xml.WithId("fine-patch-0");
  ASSERT_NE(outline, nullptr);
  EXPECT_TRUE(HasClass(*outline, "fine-patch-outline"));
  const auto cross = WithClass(Inside(xml, "pose-1"), "claw-cross");
  ASSERT_EQ(cross.size(), 1u);
  const std::string& d = cross[0]->attrs.at("d");
  ASSERT_EQ(MoveTos(d).size(), 2u);
  const auto [a0, a1] = Segment(d.substr(0, d.find('M', 1)));
  const double cx = (a0.first + a1.first) / 2, cy = (a0.second + a1.second) / 2;
  EXPECT_NEAR(std::stod(outline->attrs.at("x")), cx, 0.15);
  EXPECT_NEAR(std::stod(outline->attrs.at("y")) + std::stod(outline->attrs.at("height")), cy, 0.15);
  EXPECT_NEAR(std::stod(outline->attrs.at("width")), 1.8e-3 * 840 / 19e-3, 0.15);
  EXPECT_NEAR(std::stod(outline->attrs.at("height")), 1.8e-3 * 840 / 19e-3, 0.15);
  ASSERT_NE(xml.WithId("fine-patch-1"), nullptr);
  std::vector<std::string> labels;
  for (const Element* e : WithClass(Inside(xml, "fine-patches"), "fine-patch-label")) {
    labels.push_back(e->text);
  }
  EXPECT_EQ(labels, (std::vector<std::string>{"left arm", "right arm"}));
  EXPECT_LT(IndexOfId(xml, "graspable"), IndexOfId(xml, "fine-patches"));
  EXPECT_LT(IndexOfId(xml, "fine-patches"), IndexOfId(xml, "poses"));

  // The insets: name, own heights and markers, the crossing hook, scale bar,
  // caption.
  const Element* inset = xml.WithId("inset-0");
  ASSERT_NE(inset, nullptr);
  EXPECT_TRUE(HasClass(*inset, "fine-patch-inset"));
  ASSERT_NE(xml.WithId("inset-1"), nullptr);
  ASSERT_NE(xml.WithId("insets-heading"), nullptr);
  const auto in0 = Inside(xml, "inset-0"), in1 = Inside(xml, "inset-1");
  const auto title0 = WithClass(in0, "inset-title"), title1 = WithClass(in1, "inset-title");
  ASSERT_EQ(title0.size(), 1u);
  ASSERT_EQ(title1.size(), 1u);
  EXPECT_EQ(title0[0]->text, "left arm");
  EXPECT_EQ(title1[0]->text, "right arm");
  std::size_t dots = 0;
  bool heights = false;
  for (const Element* e : in0) {
    if (HasClass(*e, "inset-heights")) {
      heights = true;
      EXPECT_EQ(e->attrs.at("opacity"), "0.55");  // light under the hooks
    }
  }
  EXPECT_TRUE(heights);
  const int heights_depth = WithClass(in0, "inset-heights").at(0)->depth;
  for (const Element* e : in0) {
    if (e->name == "path" && e->depth == heights_depth + 1 &&
        e > WithClass(in0, "inset-heights")[0] && e < WithClass(in0, "inset-graspable")[0]) {
      dots += MoveTos(e->attrs.at("d")).size();
    }
  }
  EXPECT_EQ(dots, 100u);
  const auto markers = WithClass(in0, "inset-markers-0");
  ASSERT_EQ(markers.size(), 1u);
  EXPECT_EQ(MoveTos(markers[0]->attrs.at("d")).size(), 3u);
  EXPECT_EQ(markers[0]->attrs.at("fill"), "#e41a1c");
  EXPECT_EQ(markers[0]->attrs.at("fill-opacity"), "0.40");

  ASSERT_EQ(WithClass(in0, "inset-hooks").size(), 1u);
  EXPECT_TRUE(WithClass(in0, "hook-miss").empty());  // the far hook does not cross
  EXPECT_TRUE(WithClass(in1, "inset-hooks").empty());
  const auto dot = WithClass(in0, "catch-dot");
  ASSERT_EQ(dot.size(), 1u);
  const auto at = MoveTos(dot[0]->attrs.at("d"));
  ASSERT_EQ(at.size(), 1u);
  // The frame is 280 px wide, the 1.8 mm patch 260 px inside its 10 px pad:
  // (0.9, 0.5) mm of the patch is 140 px right of the frame's left, and
  // 10 + 1.3 / 1.8 * 260 px below its top.
  const auto frame = WithClass(in0, "inset-frame");
  ASSERT_EQ(frame.size(), 1u);
  const double fx = std::stod(frame[0]->attrs.at("x")), fy = std::stod(frame[0]->attrs.at("y"));
  EXPECT_NEAR(std::stod(frame[0]->attrs.at("width")), 280, 0.05);
  EXPECT_NEAR(at[0].first, fx + 140, 0.2);
  EXPECT_NEAR(at[0].second, fy + 10 + 1.3 / 1.8 * 260, 0.2);
  ASSERT_NE(xml.WithId("inset-clip-0"), nullptr);
  EXPECT_EQ(WithClass(in0, "inset-scale-bar").size(), 1u);
  std::vector<std::string> captions;
  for (const Element* e : WithClass(in0, "inset-caption")) captions.push_back(e->text);
  for (const Element* e : WithClass(in1, "inset-caption")) captions.push_back(e->text);
  EXPECT_EQ(captions, (std::vector<std::string>{
                          "100 points, 1 hook crosses",
                          "colour: z 3100.0 \u00b5m to 3280.0 \u00b5m",
                          "25 points, 0 hooks cross",
                          "colour: z 3000.0 \u00b5m to 3080.0 \u00b5m",
                      }));
  EXPECT_TRUE(HasText(xml, "200 \u00b5m"));  // the inset's scale bar

  // Without poses the fine patches are drawn too, markers opaque, no hooks.
  options.poses.clear();
  doc = RenderGraspabilitySvg(patch, {}, options);
  ASSERT_TRUE(doc.ok()) << doc.status().ToString();
  const ParsedXml no_poses = ParseXml(*doc);
  ASSERT_EQ(no_poses.error, "");
  ASSERT_NE(no_poses.WithId("fine-patch-0"), nullptr);
  const auto opaque = WithClass(Inside(no_poses, "inset-0"), "inset-markers-0");
  ASSERT_EQ(opaque.size(), 1u);
  EXPECT_EQ(opaque[0]->attrs.count("fill-opacity"), 0u);
  EXPECT_EQ(opaque[0]->attrs.at("stroke"), "#000000");
  EXPECT_TRUE(WithClass(Inside(no_poses, "inset-0"), "inset-hooks").empty());
  EXPECT_EQ(no_poses.WithId("poses"), nullptr);
}

TEST(GraspabilitySvgTest, EscapesFinePatchNames) {
  const PointPatch patch = Grid(20, 20);
  PointPatch fine = Grid(5, 5, 2e-4);
  fine.origin = patch.origin + Eigen::Vector3d(5e-3, 5e-3, 0);
  SvgOptions options;
  options.fine_patches = {{"arm <1> & \"x\"\xff", &fine, {}}};
  Result<std::string> doc = RenderGraspabilitySvg(patch, {}, options);
  ASSERT_TRUE(doc.ok()) << doc.status().ToString();
  const ParsedXml xml = ParseXml(*doc);
  ASSERT_EQ(xml.error, "");
  const std::string shown = "arm <1> & \"x\"?";
  const auto labels = WithClass(Inside(xml, "fine-patches"), "fine-patch-label");
  ASSERT_EQ(labels.size(), 1u);
  EXPECT_EQ(labels[0]->text, shown);
  const auto title = WithClass(Inside(xml, "inset-0"), "inset-title");
  ASSERT_EQ(title.size(), 1u);
  EXPECT_EQ(title[0]->text, shown);
  EXPECT_THAT(*doc, HasSubstr("arm &lt;1&gt; &amp; &quot;x&quot;?"));
  EXPECT_EQ(doc->find("\xff"), std::string::npos);
}

TEST(GraspabilitySvgTest, BadPoseIsInvalidArgumentAndWritesNothing) {
  TempDir tmp;
  const PointPatch patch = Grid(6, 6);
  const std::string path = tmp.File("bad.svg");
  auto expect_bad = [&](const SvgOptions& options, const std::vector<std::string>& parts) {
    const Status st = WriteGraspabilitySvg(path, patch, {}, options);
    EXPECT_EQ(st.code(), StatusCode::kInvalidArgument) << st.ToString();
    EXPECT_THAT(st.message(), HasSubstr(path));
    for (const std::string& part : parts) EXPECT_THAT(st.message(), HasSubstr(part));
    EXPECT_FALSE(std::filesystem::exists(path));
  };

  // Poses: each bad field named with the rank and the hook.
  SvgOptions options;
  DrawnPose pose;
  pose.rank = 3;
  pose.hooks = {Hook(Kind::kExactMiss, {0, 0, 0}, {1e-3, 0, 0}),
                Hook(Kind::kEstimated, {0, 0, 0}, {1e-3, 0, 0}, std::nan(""))};
  options.poses = {pose};
  expect_bad(options, {"pose #3 hook 1", "probability"});
  options.poses[0].hooks[1].probability = 1.5;
  expect_bad(options, {"pose #3 hook 1", "[0, 1]"});
  options.poses[0].hooks[1] = Hook(Kind::kExactCatch, {0, 0, 0}, {1e-3, 0, 0});
  options.poses[0].hooks[1].catch_point.x() = std::numeric_limits<double>::infinity();
  expect_bad(options, {"pose #3 hook 1", "catch point"});
  options.poses[0].hooks[1] = Hook(static_cast<Kind>(7), {0, 0, 0}, {1e-3, 0, 0});
  expect_bad(options, {"pose #3 hook 1", "unknown kind"});
  options.poses[0].hooks.resize(1);
  options.poses[0].hooks[0].end.y() = std::nan("");
  expect_bad(options, {"pose #3 hook 0", "non-finite"});
  options.poses[0].hooks.clear();
  options.poses[0].feasible_probability = -0.1;
  expect_bad(options, {"pose #3", "feasible_probability"});
  options.poses[0].feasible_probability = 1;
  options.poses[0].yaw_rad = std::numeric_limits<double>::infinity();
  expect_bad(options, {"pose #3", "yaw"});

  // The same pose without the faults is fine.
  options = SvgOptions();
  pose.hooks.resize(1);
  options.poses = {pose};
  ASSERT_TRUE(WriteGraspabilitySvg(path, patch, {}, options).ok());
  EXPECT_TRUE(std::filesystem::exists(path));
}

TEST(GraspabilitySvgTest, BadFinePatchIsInvalidArgumentNamingIt) {
  TempDir tmp;
  const PointPatch patch = Grid(6, 6);
  const std::string path = tmp.File("bad.svg");
  PointPatch good = Grid(4, 4, 1e-4);
  good.origin = patch.origin;
  auto expect_bad = [&](const SvgOptions& options, const std::vector<std::string>& parts) {
    const Status st = WriteGraspabilitySvg(path, patch, {}, options);
    EXPECT_EQ(st.code(), StatusCode::kInvalidArgument) << st.ToString();
    EXPECT_THAT(st.message(), HasSubstr(path));
    for (const std::string& part : parts) EXPECT_THAT(st.message(), HasSubstr(part));
    EXPECT_FALSE(std::filesystem::exists(path));
  };

  SvgOptions options;
  options.fine_patches = {{"good", &good, {}}, {"ghost", nullptr, {}}};
  expect_bad(options, {"fine patch 1 'ghost'", "null"});
  const PointPatch empty;
  options.fine_patches = {{"hollow", &empty, {}}};
  expect_bad(options, {"fine patch 0 'hollow'", "empty"});
  PointPatch nan = good;
  nan.points[3].x() = std::numeric_limits<double>::quiet_NaN();
  options.fine_patches = {{"good", &good, {}}, {"speck", &nan, {}}};
  expect_bad(options, {"fine patch 1 'speck'", "point 3", "non-finite"});
  PointPatch far = good;
  far.origin.y() = std::numeric_limits<double>::infinity();
  options.fine_patches = {{"far", &far, {}}};
  expect_bad(options, {"fine patch 0 'far'", "origin"});
  options.fine_patches = {{"left", &good, {{Eigen::Vector3d(0, -1, 0), {2, 16}}}}};
  expect_bad(options, {"fine patch 0 'left'", "point_indices[1] = 16", "16 points"});
  options.fine_patches = {{"tilt", &good, {{Eigen::Vector3d(std::nan(""), 0, 0), {}}}}};
  expect_bad(options, {"fine patch 0 'tilt'", "direction 0"});
  options = SvgOptions();
  options.inset_width_px = 50;
  expect_bad(options, {"inset_width_px"});

  // The same patch without the faults is fine.
  options = SvgOptions();
  options.fine_patches = {{"good", &good, {{Eigen::Vector3d(0, -1, 0), {2, 15}}}}};
  ASSERT_TRUE(WriteGraspabilitySvg(path, patch, {}, options).ok());
  EXPECT_TRUE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace clawplan
