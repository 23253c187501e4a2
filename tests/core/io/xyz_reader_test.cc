// XYZ / CSV reader: the variants scanner software exports, and the line
// that is garbage rather than a header.
#include "clawplan/io/xyz_reader.h"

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

}  // namespace
}  // namespace clawplan
