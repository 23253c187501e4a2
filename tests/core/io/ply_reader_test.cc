// PLY reader on hand-made files: ascii and both binary byte orders, every
// property type, elements around the vertex element, and malformed inputs.
#include "clawplan/io/ply_reader.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/io/scan_reader.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;

template <typename T>
void Put(std::string* out, T v, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  }
  out->append(b, sizeof(T));
}

void Encode(std::string* out, const std::string& type, double v, bool big) {
  if (type == "char" || type == "int8")
    Put(out, static_cast<std::int8_t>(v), big);
  else if (type == "uchar" || type == "uint8")
    Put(out, static_cast<std::uint8_t>(v), big);
  else if (type == "short" || type == "int16")
    Put(out, static_cast<std::int16_t>(v), big);
  else if (type == "ushort" || type == "uint16")
    Put(out, static_cast<std::uint16_t>(v), big);
  else if (type == "int" || type == "int32")
    Put(out, static_cast<std::int32_t>(v), big);
  else if (type == "uint" || type == "uint32")
    Put(out, static_cast<std::uint32_t>(v), big);
  else if (type == "float" || type == "float32")
    Put(out, static_cast<float>(v), big);
  else if (type == "double" || type == "float64")
    Put(out, v, big);
  else
    ADD_FAILURE() << "bad type " << type;
}

// Properties of the test vertex element: (type, name).
const std::vector<std::pair<std::string, std::string>> kAllTypes = {
    {"int8", "a"},    {"uint8", "b"},   {"int16", "c"},  {"uint16", "d"},
    {"float32", "x"}, {"int32", "e"},   {"uint32", "f"}, {"float64", "y"},
    {"char", "g"},    {"uchar", "red"}, {"ushort", "i"}, {"int", "j"},
    {"uint", "k"},    {"float", "nx"},  {"short", "z"},  {"double", "m"}};

std::vector<double> AllTypesRow(int i) {
  return {-3.0 - i, 200.0 + i,     -30000.0 + i, 60000.0 + i, 0.1 * i - 1, -2e9 + i,
          4e9 + i,  1.0 / (i + 7), -100.0 + i,   255.0 - i,   65535.0 - i, 7.0 * i,
          3e9 + i,  0.5,           -i * 100.0,   1e300};
}

std::string HeaderFor(const std::string& format,
                      const std::vector<std::pair<std::string, std::string>>& props,
                      std::size_t vertices, const std::string& before = "",
                      const std::string& after = "") {
  std::string h = "ply\nformat " + format + " 1.0\ncomment hand-made test file\n" +
                  "obj_info scanner: none\n" + before + "element vertex " +
                  std::to_string(vertices) + "\n";
  for (const auto& [type, name] : props) h += "property " + type + " " + name + "\n";
  return h + after + "end_header\n";
}

const char* kFaces = "element face 2\nproperty list uchar int vertex_indices\n";

std::string BinaryFaces(bool big) {
  std::string out;
  Encode(&out, "uchar", 3, big);
  for (int v : {0, 1, 2}) Encode(&out, "int", v, big);
  Encode(&out, "uchar", 4, big);
  for (int v : {0, 1, 2, 3}) Encode(&out, "int", v, big);
  return out;
}

std::string AllTypesBinary(bool big, int n) {
  std::string body;
  for (int i = 0; i < n; ++i) {
    const std::vector<double> row = AllTypesRow(i);
    for (std::size_t k = 0; k < kAllTypes.size(); ++k) {
      Encode(&body, kAllTypes[k].first, row[k], big);
    }
  }
  return HeaderFor(big ? "binary_big_endian" : "binary_little_endian", kAllTypes, n, "", kFaces) +
         body + BinaryFaces(big);
}

std::string AllTypesAscii(int n) {
  std::string body;
  for (int i = 0; i < n; ++i) {
    const std::vector<double> row = AllTypesRow(i);
    for (std::size_t k = 0; k < row.size(); ++k) {
      char buf[64];
      const bool is_float = kAllTypes[k].first.find("float") == 0 || kAllTypes[k].first == "double";
      std::snprintf(buf, sizeof(buf), is_float ? "%.17g" : "%.0f", row[k]);
      body += (k ? " " : "") + std::string(buf);
    }
    body += "\n";
  }
  return HeaderFor("ascii", kAllTypes, n, "", kFaces) + body + "3 0 1 2\n4 0 1 2 3\n";
}

Eigen::Vector3d ExpectedAllTypes(int i) {
  const std::vector<double> row = AllTypesRow(i);
  return {static_cast<double>(static_cast<float>(row[4])), row[7], row[14]};
}

Result<PointPatch> Read(const std::string& bytes, const ScanReadOptions& options = {}) {
  return ReadPly(bytes, options, "mesh.ply");
}

void ExpectError(const Result<PointPatch>& r, StatusCode code,
                 std::initializer_list<const char*> parts) {
  ASSERT_FALSE(r.ok()) << "expected an error containing " << *parts.begin();
  EXPECT_EQ(r.status().code(), code) << r.status().ToString();
  EXPECT_THAT(r.status().message(), HasSubstr("mesh.ply"));
  for (const char* p : parts) EXPECT_THAT(r.status().message(), HasSubstr(p));
}

TEST(PlyReaderTest, AsciiAllTypesWithFaces) {
  Result<PointPatch> r = Read(AllTypesAscii(5));
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(r->points[i], ExpectedAllTypes(i)) << i;
  EXPECT_EQ(r->width, 0u);
  EXPECT_EQ(r->source, "mesh.ply");
}

TEST(PlyReaderTest, BinaryLittleEndianAllTypesWithFaces) {
  Result<PointPatch> r = Read(AllTypesBinary(false, 7));
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 7u);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(r->points[i], ExpectedAllTypes(i)) << i;
}

TEST(PlyReaderTest, BinaryBigEndianAllTypesWithFaces) {
  Result<PointPatch> r = Read(AllTypesBinary(true, 7));
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 7u);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(r->points[i], ExpectedAllTypes(i)) << i;
}

TEST(PlyReaderTest, ElementBeforeVertexIsSkipped) {
  const std::string before =
      "element material 3\nproperty uchar id\nproperty list uint8 float32 coeffs\n"
      "element camera 2\nproperty double fov\n";
  const std::vector<std::pair<std::string, std::string>> xyz = {
      {"float", "x"}, {"float", "y"}, {"float", "z"}};
  for (bool big : {false, true}) {
    std::string body;
    for (int m = 0; m < 3; ++m) {
      Encode(&body, "uchar", m, big);
      Encode(&body, "uchar", m * 2, big);  // lists of 0, 2 and 4 floats
      for (int k = 0; k < m * 2; ++k) Encode(&body, "float", 9.5, big);
    }
    Encode(&body, "double", 60, big);
    Encode(&body, "double", 90, big);
    for (float v : {1.5f, 2.5f, 3.5f, -1.f, -2.f, -3.f}) Encode(&body, "float", v, big);
    Result<PointPatch> r =
        Read(HeaderFor(big ? "binary_big_endian" : "binary_little_endian", xyz, 2, before) + body);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    ASSERT_EQ(r->size(), 2u);
    EXPECT_EQ(r->points[0], Eigen::Vector3d(1.5, 2.5, 3.5));
    EXPECT_EQ(r->points[1], Eigen::Vector3d(-1, -2, -3));
  }
  const std::string ascii = HeaderFor("ascii", xyz, 2, before) +
                            "0 0\n1 2 9.5 9.5\n\n2 4 1 2 3 4\n60\n90\n1.5 2.5 3.5\n-1 -2 -3\n";
  Result<PointPatch> r = Read(ascii);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ(r->points[1], Eigen::Vector3d(-1, -2, -3));
}

TEST(PlyReaderTest, VertexWithListProperty) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n"
      "property list uchar int neighbours\nproperty float y\nproperty float z\nend_header\n";
  std::string body;
  Encode(&body, "float", 1, false);
  Encode(&body, "uchar", 2, false);
  Encode(&body, "int", 1, false);
  Encode(&body, "int", 0, false);
  Encode(&body, "float", 2, false);
  Encode(&body, "float", 3, false);
  Encode(&body, "float", 4, false);
  Encode(&body, "uchar", 0, false);
  Encode(&body, "float", 5, false);
  Encode(&body, "float", 6, false);
  Result<PointPatch> r = Read(header + body);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ(r->points[0], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(r->points[1], Eigen::Vector3d(4, 5, 6));
  // Cut inside the second vertex's fixed part.
  ExpectError(Read(header + body.substr(0, body.size() - 3)), StatusCode::kDataLoss, {"truncated"});

  std::string ascii = header;
  ascii.replace(ascii.find("binary_little_endian"), 20, "ascii");
  r = Read(ascii + "1 2 1 0 2 3\n4 0 5 6\n");
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->points[1], Eigen::Vector3d(4, 5, 6));
  ExpectError(Read(ascii + "1 2 1 0 2 3\n4 3 5 6\n"), StatusCode::kInvalidArgument,
              {"mesh.ply:10:", "vertex 1 has too few values"});
}

TEST(PlyReaderTest, CrlfHeaderBeforeBinaryBody) {
  std::string h =
      "ply\r\nformat binary_little_endian 1.0\r\ncomment crlf\r\nelement vertex 1\r\n"
      "property double x\r\nproperty double y\r\nproperty double z\r\nend_header\r\n";
  std::string body;
  for (double v : {0.1, 0.2, 0.3}) Encode(&body, "double", v, false);
  Result<PointPatch> r = Read(h + body);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->points[0], Eigen::Vector3d(0.1, 0.2, 0.3));
}

TEST(PlyReaderTest, UnitsAndNonFinite) {
  const std::vector<std::pair<std::string, std::string>> xyz = {
      {"double", "x"}, {"double", "y"}, {"double", "z"}};
  ScanReadOptions options;
  options.units = LengthUnit::kMicrometre;
  Result<PointPatch> r = Read(HeaderFor("ascii", xyz, 2) + "10 20 30\n1 2 3\n", options);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->points[0], Eigen::Vector3d(10 * 1e-6, 20 * 1e-6, 30 * 1e-6));

  const std::string nan_file = HeaderFor("ascii", xyz, 3) + "1 2 3\n4 nan 6\n7 8 9\n";
  ExpectError(Read(nan_file), StatusCode::kInvalidArgument,
              {"mesh.ply:11:", "point 1 ", "non-finite"});
  options = ScanReadOptions();
  options.drop_non_finite = true;
  r = Read(nan_file, options);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ(r->points[1], Eigen::Vector3d(7, 8, 9));

  std::string body;
  for (double v : {1.0, std::numeric_limits<double>::infinity(), 3.0}) {
    Encode(&body, "double", v, true);
  }
  ExpectError(Read(HeaderFor("binary_big_endian", xyz, 1) + body), StatusCode::kInvalidArgument,
              {"point 0 ", "non-finite"});
}

TEST(PlyReaderTest, ZeroVerticesIsEmpty) {
  Result<PointPatch> r =
      Read(HeaderFor("binary_little_endian", {{"float", "x"}, {"float", "y"}, {"float", "z"}}, 0));
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_TRUE(r->empty());
}

TEST(PlyReaderTest, MalformedHeaders) {
  ExpectError(Read(""), StatusCode::kInvalidArgument, {"file is empty"});
  ExpectError(Read("PLY\nformat ascii 1.0\n"), StatusCode::kInvalidArgument,
              {"mesh.ply:1:", "not a PLY file"});
  ExpectError(Read("ply\nformat binary_middle_endian 1.0\nend_header\n"),
              StatusCode::kInvalidArgument,
              {"mesh.ply:2:", "unknown PLY format 'binary_middle_endian'"});
  ExpectError(Read("ply\nformat ascii 2.0\nend_header\n"), StatusCode::kInvalidArgument,
              {"unsupported PLY version '2.0'"});
  ExpectError(Read("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"),
              StatusCode::kDataLoss, {"without end_header"});
  ExpectError(Read("ply\nelement vertex 1\nend_header\n"), StatusCode::kInvalidArgument,
              {"no format line"});
  ExpectError(Read("ply\nformat ascii 1.0\nelement face 1\nend_header\n3 0 1 2\n"),
              StatusCode::kInvalidArgument, {"no 'element vertex'"});
  ExpectError(Read("ply\nformat ascii 1.0\nproperty float x\nend_header\n"),
              StatusCode::kInvalidArgument, {"mesh.ply:3:", "property line before any element"});
  ExpectError(Read("ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n"),
              StatusCode::kInvalidArgument, {"mesh.ply:4:", "unknown property type 'float128'"});
  ExpectError(Read("ply\nformat ascii 1.0\nelement vertex -1\nend_header\n"),
              StatusCode::kInvalidArgument, {"count '-1'"});
  ExpectError(Read("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                   "property float y\nend_header\n1 2\n"),
              StatusCode::kInvalidArgument, {"mesh.ply:3:", "missing property 'z'", "x y"});
  ExpectError(Read("ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar float x\n"
                   "property float y\nproperty float z\nend_header\n1 2 3 4\n"),
              StatusCode::kInvalidArgument, {"'x' is a list"});
  ExpectError(Read("ply\nformat ascii 1.0\nelemental vertex 1\nend_header\n"),
              StatusCode::kInvalidArgument, {"unknown PLY header keyword 'elemental'"});
}

TEST(PlyReaderTest, HugeHeaderLineIsRejected) {
  ExpectError(Read(std::string(3 << 20, 'p')), StatusCode::kInvalidArgument,
              {"mesh.ply:1:", "not a PLY file"});
  ExpectError(Read("ply\ncomment " + std::string(3 << 20, ' ') + "\n"),
              StatusCode::kInvalidArgument, {"mesh.ply:2:", "longer than"});
}

TEST(PlyReaderTest, TruncatedBinaryAtSeveralCutPoints) {
  for (bool big : {false, true}) {
    const std::string full = AllTypesBinary(big, 10);
    const std::string header = full.substr(0, full.find("end_header\n") + 11);
    const std::size_t vertex_bytes = full.size() - header.size() - BinaryFaces(big).size();
    for (std::size_t keep :
         {std::size_t{0}, std::size_t{1}, std::size_t{43}, vertex_bytes / 2, vertex_bytes - 1}) {
      SCOPED_TRACE(keep);
      ExpectError(Read(full.substr(0, header.size() + keep)), StatusCode::kDataLoss,
                  {"binary body is truncated", "10 vertices of"});
    }
    // Faces are not read: a cut there still gives all vertices.
    Result<PointPatch> r = Read(full.substr(0, full.size() - 3));
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    EXPECT_EQ(r->size(), 10u);
  }
}

TEST(PlyReaderTest, TruncatedElementBeforeVertex) {
  const std::string h =
      "ply\nformat binary_little_endian 1.0\nelement extra 1000000000000\n"
      "property list uint int data\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  std::string body;
  Encode(&body, "uint", 4000000000u, false);  // a list of 4e9 ints
  ExpectError(Read(h + body + "abcd"), StatusCode::kDataLoss, {"truncated inside element 'extra'"});
  const std::string fixed =
      "ply\nformat binary_little_endian 1.0\nelement extra 1000000000000\n"
      "property int data\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nend_header\nxxxx";
  ExpectError(Read(fixed), StatusCode::kDataLoss, {"element 'extra' needs 4000000000000 bytes"});
  const std::string ascii =
      "ply\nformat ascii 1.0\nelement extra 3\nproperty int data\nelement vertex 1\n"
      "property float x\nproperty float y\nproperty float z\nend_header\n1\n2\n";
  ExpectError(Read(ascii), StatusCode::kDataLoss, {"ends inside element 'extra'"});
}

TEST(PlyReaderTest, AbsurdVertexCountFailsBeforeAllocating) {
  const std::vector<std::pair<std::string, std::string>> xyz = {
      {"float", "x"}, {"float", "y"}, {"float", "z"}};
  ExpectError(Read(HeaderFor("binary_little_endian", xyz, 1000000000000000) + "123456789012"),
              StatusCode::kDataLoss, {"1000000000000000 vertices"});
  ExpectError(Read(HeaderFor("ascii", xyz, 1000000000000000) + "1 2 3\n"), StatusCode::kDataLoss,
              {"ends after 1 of 1000000000000000 vertices"});
  ExpectError(Read(HeaderFor("binary_little_endian", xyz, 4611686018427387904) + "1234"),
              StatusCode::kDataLoss, {"more than 2^64"});
}

TEST(PlyReaderTest, MalformedAsciiVertices) {
  const std::vector<std::pair<std::string, std::string>> props = {
      {"float", "x"}, {"float", "y"}, {"float", "z"}, {"uchar", "red"}};
  const std::string h = HeaderFor("ascii", props, 3);  // 10 header lines
  ASSERT_TRUE(Read(h + "1 2 3 4\n5 6 7 8\n9 10 11 12\n").ok());
  ExpectError(Read(h + "1 2 3 4\n5 6 7\n9 10 11 12\n"), StatusCode::kInvalidArgument,
              {"mesh.ply:12:", "vertex 1 has too few values (3)", "x y z red"});
  ExpectError(Read(h + "1 2 3 4\n5 6 7 8 9\n9 10 11 12\n"), StatusCode::kInvalidArgument,
              {"mesh.ply:12:", "vertex 1 has more values", "starting at '9'"});
  ExpectError(Read(h + "1 2 3 4\n5 six 7 8\n9 10 11 12\n"), StatusCode::kInvalidArgument,
              {"mesh.ply:12:", "vertex 1: y value 'six' is not a number"});
  ExpectError(Read(h + "1 2 3 4\n5 6 7 8\n"), StatusCode::kDataLoss,
              {"ends after 2 of 3 vertices"});
  ExpectError(Read(h + "1 2 3 4\n5 6 7 8\n9 10"), StatusCode::kDataLoss,
              {"mesh.ply:13:", "vertex 2: the last line ends after 2 values", "truncated"});
}

// Vertices of a cols x rows grid, row by row: node (c, r) at c * a + r * b
// plus a small offset, z a little relief.
std::vector<Eigen::Vector3d> GridVertices(std::size_t cols, std::size_t rows, Eigen::Vector2d a,
                                          Eigen::Vector2d b) {
  std::vector<Eigen::Vector3d> v;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      const Eigen::Vector2d xy =
          Eigen::Vector2d(2.0, -1.0) + static_cast<double>(c) * a + static_cast<double>(r) * b;
      v.emplace_back(xy.x(), xy.y(), 0.125 * static_cast<double>((c + 2 * r) % 3));
    }
  }
  return v;
}

std::string AsciiPly(const std::vector<Eigen::Vector3d>& v) {
  std::string body;
  for (const Eigen::Vector3d& p : v) {
    char line[128];
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    body += line;
  }
  return HeaderFor("ascii", {{"double", "x"}, {"double", "y"}, {"double", "z"}}, v.size()) + body;
}

TEST(PlyGridShapeTest, GriddedVerticesAreOrganized) {
  Result<PointPatch> r = Read(AsciiPly(GridVertices(6, 4, {1e-4, 0}, {0, 1e-4})));
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->width, 6u);
  EXPECT_EQ(r->height, 4u);

  // Binary float32 (exact at these steps), y fastest, with faces after the
  // vertices.
  const std::vector<Eigen::Vector3d> v = GridVertices(5, 3, {0, -0.5}, {0.25, 0});
  std::string body;
  for (const Eigen::Vector3d& p : v) {
    for (int k = 0; k < 3; ++k) Encode(&body, "float", p[k], false);
  }
  r = Read(HeaderFor("binary_little_endian", {{"float", "x"}, {"float", "y"}, {"float", "z"}},
                     v.size(), "", kFaces) +
           body + BinaryFaces(false));
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->width, 5u);
  EXPECT_EQ(r->height, 3u);
}

TEST(PlyGridShapeTest, RaggedJitteredOrDroppedVerticesAreUnorganized) {
  std::vector<Eigen::Vector3d> missing = GridVertices(7, 5, {1e-4, 0}, {0, 1e-4});
  missing.erase(missing.begin() + 9);
  std::vector<Eigen::Vector3d> jittered = GridVertices(7, 5, {1e-4, 0}, {0, 1e-4});
  jittered[30].y() += 0.01 * 1e-4;
  std::vector<Eigen::Vector3d> with_nan = GridVertices(7, 5, {1e-4, 0}, {0, 1e-4});
  with_nan[12].x() = std::numeric_limits<double>::quiet_NaN();
  ScanReadOptions drop;
  drop.drop_non_finite = true;
  for (const auto& [v, expected_points] :
       {std::pair{missing, 34u}, std::pair{jittered, 35u}, std::pair{with_nan, 34u}}) {
    Result<PointPatch> r = Read(AsciiPly(v), drop);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    EXPECT_EQ(r->size(), expected_points);
    EXPECT_EQ(r->width, 0u);
    EXPECT_EQ(r->height, 0u);
  }
}

}  // namespace
}  // namespace clawplan
