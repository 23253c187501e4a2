// XYZ / CSV reader: the variants scanner software exports, the line that
// is garbage rather than a header, and the grid shape of gridded lists.
#include "clawplan/io/xyz_reader.h"

#include <cstdio>
#include <functional>
#include <limits>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/io/scan_reader.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;

Result<PointPatch> Read(const std::string& text, const ScanReadOptions& options = {}) {
  return ReadXyz(text, options, "wall.xyz");
}

void ExpectPoints(const Result<PointPatch>& r, std::vector<Eigen::Vector3d> expected) {
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(r->points[i], expected[i]) << "point " << i;
  }
  EXPECT_EQ(r->width, 0u);
  EXPECT_EQ(r->height, 0u);
  EXPECT_EQ(r->source, "wall.xyz");
}

void ExpectError(const Result<PointPatch>& r, StatusCode code,
                 std::initializer_list<const char*> parts) {
  ASSERT_FALSE(r.ok()) << "expected an error containing " << *parts.begin();
  EXPECT_EQ(r.status().code(), code) << r.status().ToString();
  EXPECT_THAT(r.status().message(), HasSubstr("wall.xyz"));
  for (const char* p : parts) EXPECT_THAT(r.status().message(), HasSubstr(p));
}

TEST(XyzReaderTest, SpaceSeparated) {
  ExpectPoints(Read("0.1 0.2 0.3\n-1 -2 -3\n"), {{0.1, 0.2, 0.3}, {-1, -2, -3}});
}

TEST(XyzReaderTest, TyScanHeader) {
  ExpectPoints(Read("Exported selected points by TYScan 2012\n"
                    "0.0012 0.0034 -0.0005\n0.0013 0.0034 -0.0004\n"),
               {{0.0012, 0.0034, -0.0005}, {0.0013, 0.0034, -0.0004}});
}

TEST(XyzReaderTest, CommasWithAndWithoutSpaces) {
  ExpectPoints(Read("1,2,3\n4, 5 ,6\n 7 ,8,  9 \n"), {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
}

TEST(XyzReaderTest, TabsAndMixedWhitespace) {
  ExpectPoints(Read("1\t2\t3\n4 \t 5\t\t6\n\t7  8 9\t\n"), {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
}

TEST(XyzReaderTest, Semicolons) {
  ExpectPoints(Read("x;y;z\n1.5;2.5;3.5\n4; 5; 6;\n"), {{1.5, 2.5, 3.5}, {4, 5, 6}});
}

TEST(XyzReaderTest, CsvHeaderAndExtraColumns) {
  ExpectPoints(Read("x,y,z,intensity,r,g,b,nx,ny,nz\n"
                    "0.5,0.25,0.125,1200,255,0,0,0,0,1\n"
                    "1,2,3,900,0,255,0,0,1,0\n"),
               {{0.5, 0.25, 0.125}, {1, 2, 3}});
}

TEST(XyzReaderTest, ExtraColumnsMayBeAnything) {
  ExpectPoints(Read("1 2 3 red label-7\n4 5 6 # a comment\n7 8 9,,\n"),
               {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
}

TEST(XyzReaderTest, CommentsBlankLinesCrlfBomQuotes) {
  ExpectPoints(Read("\xEF\xBB\xBF# exported by ScanStudio\r\n// units: m\r\n\r\n"
                    "\"X\",\"Y\",\"Z\"\r\n\"1\",\"2\",\"3\"\r\n   \r\n"
                    "# a comment between data lines\r\n4 5 6\r\n// another\r\n7 8 9"),
               {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
}

TEST(XyzReaderTest, NumberSpellings) {
  ExpectPoints(Read("+1.5 -0 .5\n1e-3 -2.5E+2 7.\n"), {{1.5, -0.0, 0.5}, {1e-3, -250, 7}});
}

TEST(XyzReaderTest, PointCountLineIsAHeader) {
  ExpectPoints(Read("2\n1 2 3\n4 5 6\n"), {{1, 2, 3}, {4, 5, 6}});
}

TEST(XyzReaderTest, Units) {
  ScanReadOptions options;
  options.units = LengthUnit::kMillimetre;
  ExpectPoints(Read("1000 -2 0.5\n", options), {{1000 * 1e-3, -2 * 1e-3, 0.5 * 1e-3}});
  options.units = LengthUnit::kMicrometre;
  ExpectPoints(Read("1000 -2 0.5\n", options), {{1000 * 1e-6, -2 * 1e-6, 0.5 * 1e-6}});
}

TEST(XyzReaderTest, GarbageLineAfterDataNamesTheLine) {
  ExpectError(Read("header line\n1 2 3\n4 5 6\n<html><body>oops</body>\n7 8 9\n"),
              StatusCode::kInvalidArgument,
              {"wall.xyz:4:", "x value '<html><body>oops</body>' is not a number"});
}

TEST(XyzReaderTest, SecondHeaderAfterDataIsAnError) {
  ExpectError(Read("x,y,z\n1,2,3\nx,y,z\n4,5,6\n"), StatusCode::kInvalidArgument,
              {"wall.xyz:3:", "x value 'x' is not a number"});
}

TEST(XyzReaderTest, TooFewValuesAfterDataStarted) {
  ExpectError(Read("1 2 3\n4 5\n"), StatusCode::kInvalidArgument,
              {"wall.xyz:2:", "expected x y z but the line has only 2 values"});
  ExpectError(Read("1 2 3\n\n\n4\n"), StatusCode::kInvalidArgument,
              {"wall.xyz:4:", "only 1 value"});
}

TEST(XyzReaderTest, EmptyField) {
  ExpectError(Read("1,2,3\n1,,3\n"), StatusCode::kInvalidArgument,
              {"wall.xyz:2:", "y value is empty"});
}

TEST(XyzReaderTest, DecimalCommasAreRejectedNotMisread) {
  ExpectError(Read("1;2;3\n1,5;2,5;3,5\n"), StatusCode::kInvalidArgument,
              {"wall.xyz:2:", "x value '1,5' is not a number", "decimal commas"});
}

TEST(XyzReaderTest, NoDataLine) {
  ExpectError(
      Read("Exported selected points by TYScan 2012\n# nothing else\n"),
      StatusCode::kInvalidArgument,
      {"no data line", "1 header lines skipped", "'Exported selected points by TYScan 2012'"});
  ExpectError(Read("\n\n  \n"), StatusCode::kInvalidArgument, {"no data line"});
  ExpectError(Read("1 2\n3 4\n"), StatusCode::kInvalidArgument, {"no data line"});
}

TEST(XyzReaderTest, EmptyFile) {
  ExpectError(Read(""), StatusCode::kInvalidArgument, {"file is empty"});
}

TEST(XyzReaderTest, NonFiniteNamesPointAndLine) {
  ExpectError(Read("# c\n1 2 3\n4 nan 6\n"), StatusCode::kInvalidArgument,
              {"wall.xyz:3:", "point 1 ", "non-finite"});
  ExpectError(Read("1 2 3\n4 5 -inf\n"), StatusCode::kInvalidArgument, {"wall.xyz:2:", "point 1 "});
  ScanReadOptions options;
  options.drop_non_finite = true;
  ExpectPoints(Read("nan nan nan\n1 2 3\n4 inf 6\n7 8 9\n", options), {{1, 2, 3}, {7, 8, 9}});
}

TEST(XyzReaderTest, HugeValuesOverflowToInfinity) {
  ExpectError(Read("1 2 3\n1e999 2 3\n"), StatusCode::kInvalidArgument,
              {"wall.xyz:2:", "non-finite"});
  ExpectPoints(Read("1e-400 2 3\n"), {{0, 2, 3}});
}

// A cols x rows grid written row by row, node (c, r) at c * a + r * b (in
// file units), one "x<sep>y<sep>z" line each with 17 digits; `edit` may
// change the node list before it is written.
std::string GridText(std::size_t cols, std::size_t rows, Eigen::Vector2d a, Eigen::Vector2d b,
                     const char* sep = " ",
                     const std::function<void(std::vector<Eigen::Vector3d>&)>& edit = nullptr) {
  std::vector<Eigen::Vector3d> nodes;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      const Eigen::Vector2d xy =
          Eigen::Vector2d(0.25, -0.5) + static_cast<double>(c) * a + static_cast<double>(r) * b;
      nodes.emplace_back(xy.x(), xy.y(), 1e-3 * static_cast<double>((c * 7 + r * 3) % 5));
    }
  }
  if (edit) edit(nodes);
  std::string text = "# a gridded export\n";
  for (const Eigen::Vector3d& n : nodes) {
    char line[128];
    std::snprintf(line, sizeof line, "%.17g%s%.17g%s%.17g\n", n.x(), sep, n.y(), sep, n.z());
    text += line;
  }
  return text;
}

void ExpectShape(const Result<PointPatch>& r, std::size_t width, std::size_t height) {
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_TRUE(r->organized());
  EXPECT_EQ(r->width, width);
  EXPECT_EQ(r->height, height);
}

void ExpectUnorganized(const Result<PointPatch>& r, std::size_t points) {
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->size(), points);
  EXPECT_EQ(r->width, 0u);
  EXPECT_EQ(r->height, 0u);
}

TEST(XyzGridShapeTest, RowMajorGridIsOrganized) {
  ExpectShape(Read(GridText(8, 6, {1e-4, 0}, {0, 1e-4})), 8, 6);
  // CSV with a header line and extra columns.
  ExpectShape(ReadXyz("x,y,z,intensity\n0,0,1,9\n1,0,1,9\n2,0,1,9\n0,1,1,9\n1,1,1,9\n2,1,1,9\n", {},
                      "grid.csv"),
              3, 2);
  ExpectShape(Read(GridText(8, 6, {1e-4, 0}, {0, 1e-4}, ", ")), 8, 6);
  ExpectShape(Read(GridText(8, 6, {1e-4, 0}, {0, 1e-4}, ";")), 8, 6);
}

TEST(XyzGridShapeTest, YFastestNegativeStepsAndRotatedGridsAreOrganized) {
  ExpectShape(Read(GridText(6, 9, {0, 2e-4}, {1e-4, 0})), 6, 9);    // y fastest
  ExpectShape(Read(GridText(6, 9, {0, -2e-4}, {-1e-4, 0})), 6, 9);  // both steps negative
  const Eigen::Vector2d a(0.8, 0.6), b(-0.6, 0.8);                  // ~37 degrees
  ExpectShape(Read(GridText(7, 5, 3e-3 * a, 3e-3 * b)), 7, 5);
}

TEST(XyzGridShapeTest, UnitsKeepTheGrid) {
  ScanReadOptions mm;
  mm.units = LengthUnit::kMillimetre;
  // 0.1 mm grid in millimetres with 6 decimals, as scanner software writes.
  std::string text;
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 4; ++c) {
      char line[64];
      std::snprintf(line, sizeof line, "%.6f %.6f %.6f\n", 123.4 + 0.1 * c, -5.0 + 0.1 * r,
                    0.01 * ((c + r) % 3));
      text += line;
    }
  }
  ExpectShape(Read(text, mm), 4, 5);
}

TEST(XyzGridShapeTest, JitterWithinToleranceIsOrganizedBeyondIsNot) {
  const auto nudge = [](double steps) {
    return [steps](std::vector<Eigen::Vector3d>& n) { n[20].x() += steps * 1e-4; };
  };
  ExpectShape(Read(GridText(8, 6, {1e-4, 0}, {0, 1e-4}, " ", nudge(0.5e-4))), 8, 6);
  ExpectUnorganized(Read(GridText(8, 6, {1e-4, 0}, {0, 1e-4}, " ", nudge(3e-4))), 48);
}

TEST(XyzGridShapeTest, RaggedDuplicatedAndTinyListsAreUnorganized) {
  const auto drop = [](std::size_t i) {
    return [i](std::vector<Eigen::Vector3d>& n) {
      n.erase(n.begin() + static_cast<std::ptrdiff_t>(i));
    };
  };
  ExpectUnorganized(Read(GridText(7, 5, {1e-4, 0}, {0, 1e-4}, " ", drop(2))), 34);
  ExpectUnorganized(Read(GridText(7, 5, {1e-4, 0}, {0, 1e-4}, " ", drop(19))), 34);
  const auto repeat_last = [](std::vector<Eigen::Vector3d>& n) { n.push_back(n.back()); };
  ExpectUnorganized(Read(GridText(7, 5, {1e-4, 0}, {0, 1e-4}, " ", repeat_last)), 36);
  ExpectUnorganized(Read(GridText(2, 1, {1e-4, 0}, {0, 1e-4})), 2);    // two points
  ExpectUnorganized(Read(GridText(40, 1, {1e-4, 0}, {0, 1e-4})), 40);  // one row
}

TEST(XyzGridShapeTest, DroppedNonFinitePointLeavesItUnorganized) {
  const auto poison = [](std::vector<Eigen::Vector3d>& n) {
    n[11].z() = std::numeric_limits<double>::quiet_NaN();
  };
  const std::string text = GridText(6, 4, {1e-4, 0}, {0, 1e-4}, " ", poison);
  ScanReadOptions options;
  options.drop_non_finite = true;
  ExpectUnorganized(Read(text, options), 23);
  // The same grid with the point intact is organized.
  ExpectShape(Read(GridText(6, 4, {1e-4, 0}, {0, 1e-4})), 6, 4);
}

}  // namespace
}  // namespace clawplan
