// Tests of WriteGraspabilityPly: the project's reader gets the coordinates
// back bit-exactly, and a hand-rolled parse of the header and the binary
// body checks the layout, the colours and the graspable mask.
#include "cli/output/graspability_ply.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/io/scan_reader.h"
#include "support/temp_dir.h"

namespace clawplan {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using test_support::ReadFile;
using test_support::TempDir;

struct PlyVertex {
  double x = 0, y = 0, z = 0;
  int r = 0, g = 0, b = 0, mask = 0;
};

struct PlyFile {
  std::vector<std::string> header;  // lines, without '\n'
  std::vector<PlyVertex> vertices;
  std::string error;
};

double LoadDoubleLe(const unsigned char* p) {
  std::uint64_t bits = 0;
  for (int i = 7; i >= 0; --i) bits = (bits << 8) | p[i];
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

// Parses exactly the layout the writer promises; anything else is an error.
PlyFile ParsePly(const std::string& bytes) {
  PlyFile f;
  const std::string end = "end_header\n";
  const std::size_t stop = bytes.find(end);
  if (stop == std::string::npos) {
    f.error = "no end_header";
    return f;
  }
  std::istringstream in(bytes.substr(0, stop + end.size()));
  for (std::string line; std::getline(in, line);) f.header.push_back(line);
  std::size_t count = 0;
  std::vector<std::string> properties;
  for (const std::string& line : f.header) {
    if (line.rfind("element vertex ", 0) == 0) count = std::stoul(line.substr(15));
    if (line.rfind("property ", 0) == 0) properties.push_back(line);
  }
  const std::vector<std::string> expected = {"property double x",
                                             "property double y",
                                             "property double z",
                                             "property uchar red",
                                             "property uchar green",
                                             "property uchar blue",
                                             "property uchar graspable_mask"};
  if (properties != expected) {
    f.error = "unexpected properties";
    return f;
  }
  const std::size_t body = stop + end.size();
  if (bytes.size() != body + count * 28) {
    f.error = "body is " + std::to_string(bytes.size() - body) + " bytes, expected " +
              std::to_string(count * 28);
    return f;
  }
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + body);
  for (std::size_t i = 0; i < count; ++i, p += 28) {
    PlyVertex v;
    v.x = LoadDoubleLe(p);
    v.y = LoadDoubleLe(p + 8);
    v.z = LoadDoubleLe(p + 16);
    v.r = p[24];
    v.g = p[25];
    v.b = p[26];
    v.mask = p[27];
    f.vertices.push_back(v);
  }
  return f;
}

// Coordinates over several binary exponents, none representable in float.
PointPatch TestPatch(std::size_t n) {
  PointPatch p;
  p.origin = Eigen::Vector3d(0.3, -1.7, 0.0625);
  p.source = "wall.pcd";
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i);
    p.points.emplace_back(1e-4 * t + 1e-7 / 3, -2e-5 * t * t / 7, 1e-6 * std::sin(t) * (i % 3));
  }
  return p;
}

const std::vector<int> kRed = {228, 26, 28}, kWhite = {255, 255, 255}, kBlack = {0, 0, 0},
                       kGrey = {150, 150, 150};

std::vector<int> Colour(const PlyVertex& v) { return {v.r, v.g, v.b}; }

TEST(GraspabilityPlyTest, ReadScanGetsTheAbsoluteCoordinatesBack) {
  TempDir tmp;
  const PointPatch patch = TestPatch(500);
  const std::string path = tmp.File("out.ply");
  const Status st = WriteGraspabilityPly(
      path, patch, {{Eigen::Vector3d(0, -1, 0), {1, 2, 400}}, {Eigen::Vector3d(0, 1, 0), {2}}});
  ASSERT_TRUE(st.ok()) << st.ToString();
  Result<PointPatch> read = ReadScan(path);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  ASSERT_EQ(read->size(), patch.size());
  for (std::size_t i = 0; i < patch.size(); ++i) {
    const Eigen::Vector3d expected = patch.origin + patch.points[i];
    const Eigen::Vector3d got = read->origin + read->points[i];
    ASSERT_EQ(got.x(), expected.x()) << "point " << i;
    ASSERT_EQ(got.y(), expected.y()) << "point " << i;
    ASSERT_EQ(got.z(), expected.z()) << "point " << i;
  }
}

TEST(GraspabilityPlyTest, HeaderColoursAndMask) {
  TempDir tmp;
  const PointPatch patch = TestPatch(10);
  const std::vector<DirectionPoints> dirs = {
      {Eigen::Vector3d(0, -1, 0), {1, 2, 2}},  // duplicate counts once
      {Eigen::Vector3d(1, 0, 0), {3, 2}},
      {Eigen::Vector3d(0.6, 0.8, 0), {4, 3}},
  };
  const std::string path = tmp.File("c.ply");
  ASSERT_TRUE(WriteGraspabilityPly(path, patch, dirs).ok());
  const PlyFile ply = ParsePly(ReadFile(path));
  ASSERT_EQ(ply.error, "");
  ASSERT_GE(ply.header.size(), 3u);
  EXPECT_EQ(ply.header[0], "ply");
  EXPECT_EQ(ply.header[1], "format binary_little_endian 1.0");
  EXPECT_EQ(ply.header.back(), "end_header");
  std::vector<std::string> comments;
  for (const std::string& line : ply.header) {
    if (line.rfind("comment direction", 0) == 0) comments.push_back(line);
  }
  EXPECT_THAT(comments,
              ElementsAre("comment direction 0 drag (0,-1,0): red (228 26 28), graspable_mask "
                          "bit 0 (1), 2 points",
                          "comment direction 1 drag (1,0,0): white (255 255 255), graspable_mask "
                          "bit 1 (2), 2 points",
                          "comment direction 2 drag (0.6,0.8,0): black (0 0 0), graspable_mask "
                          "bit 2 (4), 2 points"));
  EXPECT_THAT(ply.header, ::testing::Contains("comment source wall.pcd"));
  EXPECT_THAT(ply.header,
              ::testing::Contains("comment ordinary points: grey (150 150 150), graspable_mask 0"));

  ASSERT_EQ(ply.vertices.size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) {
    const Eigen::Vector3d a = patch.origin + patch.points[i];
    EXPECT_EQ(ply.vertices[i].x, a.x());
    EXPECT_EQ(ply.vertices[i].y, a.y());
    EXPECT_EQ(ply.vertices[i].z, a.z());
  }
  // 1: dir 0 only; 2: dirs 0 and 1 (first one's colour); 3: dirs 1 and 2;
  // 4: dir 2 only; the rest: ordinary.
  EXPECT_EQ(ply.vertices[1].mask, 1);
  EXPECT_EQ(Colour(ply.vertices[1]), kRed);
  EXPECT_EQ(ply.vertices[2].mask, 3);
  EXPECT_EQ(Colour(ply.vertices[2]), kRed);
  EXPECT_EQ(ply.vertices[3].mask, 6);
  EXPECT_EQ(Colour(ply.vertices[3]), kWhite);
  EXPECT_EQ(ply.vertices[4].mask, 4);
  EXPECT_EQ(Colour(ply.vertices[4]), kBlack);
  for (std::size_t i : {0, 5, 6, 7, 8, 9}) {
    EXPECT_EQ(ply.vertices[i].mask, 0) << i;
    EXPECT_EQ(Colour(ply.vertices[i]), kGrey) << i;
  }
}

TEST(GraspabilityPlyTest, EightDirectionsFitNineDoNot) {
  TempDir tmp;
  const PointPatch patch = TestPatch(16);
  std::vector<DirectionPoints> dirs;
  for (std::uint32_t k = 0; k < 8; ++k) {
    dirs.push_back({Eigen::Vector3d(1, 0, 0), {k, 15}});
  }
  const std::string path = tmp.File("eight.ply");
  ASSERT_TRUE(WriteGraspabilityPly(path, patch, dirs).ok());
  const PlyFile ply = ParsePly(ReadFile(path));
  ASSERT_EQ(ply.error, "");
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_EQ(ply.vertices[k].mask, 1 << k);
    const Rgb c = DirectionColour(k);
    EXPECT_EQ(Colour(ply.vertices[k]), (std::vector<int>{c.r, c.g, c.b})) << k;
  }
  EXPECT_EQ(ply.vertices[15].mask, 255);
  EXPECT_EQ(Colour(ply.vertices[15]), kRed);
  // The eight colours are distinct and none is the ordinary grey.
  for (std::size_t a = 0; a < 8; ++a) {
    EXPECT_NE(Colour(ply.vertices[a]), kGrey);
    for (std::size_t b = a + 1; b < 8; ++b) {
      EXPECT_NE(Colour(ply.vertices[a]), Colour(ply.vertices[b]));
    }
  }

  dirs.push_back({Eigen::Vector3d(0, 1, 0), {}});
  const std::string nine = tmp.File("nine.ply");
  const Status st = WriteGraspabilityPly(nine, patch, dirs);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(st.message(), HasSubstr("at most 8"));
  EXPECT_FALSE(std::filesystem::exists(nine));
}

TEST(GraspabilityPlyTest, NoDirectionsAllGreyAndOddSourceStaysOneLine) {
  TempDir tmp;
  PointPatch patch = TestPatch(4);
  patch.source = "line1\nend_header\n\xc3\xa9";
  const std::string path = tmp.File("grey.ply");
  ASSERT_TRUE(WriteGraspabilityPly(path, patch, {}).ok());
  const PlyFile ply = ParsePly(ReadFile(path));
  ASSERT_EQ(ply.error, "");
  EXPECT_THAT(ply.header, ::testing::Contains("comment source line1 end_header ??"));
  ASSERT_EQ(ply.vertices.size(), 4u);
  for (const PlyVertex& v : ply.vertices) {
    EXPECT_EQ(v.mask, 0);
    EXPECT_EQ(Colour(v), kGrey);
  }
  Result<PointPatch> read = ReadScan(path);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read->size(), 4u);
}

TEST(GraspabilityPlyTest, Errors) {
  TempDir tmp;
  const PointPatch patch = TestPatch(5);
  const std::string path = tmp.File("e.ply");

  Status st = WriteGraspabilityPly(path, PointPatch{}, {});
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(st.message(), HasSubstr(path));

  st = WriteGraspabilityPly(path, patch, {{Eigen::Vector3d(0, -1, 0), {0, 1, 5}}});
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(st.message(), HasSubstr("point_indices[2] = 5"));
  EXPECT_FALSE(std::filesystem::exists(path));

  PointPatch bad = patch;
  bad.origin.z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(WriteGraspabilityPly(path, bad, {}).code(), StatusCode::kInvalidArgument);

  const std::string unreachable = tmp.File("missing/e.ply");
  st = WriteGraspabilityPly(unreachable, patch, {});
  EXPECT_EQ(st.code(), StatusCode::kUnavailable);
  EXPECT_THAT(st.message(), HasSubstr(unreachable));

  if (std::filesystem::exists("/dev/full")) {
    st = WriteGraspabilityPly("/dev/full", TestPatch(100000), {});
    EXPECT_EQ(st.code(), StatusCode::kUnavailable);
    EXPECT_THAT(st.message(), HasSubstr("/dev/full"));
  }
}

}  // namespace
}  // namespace clawplan
