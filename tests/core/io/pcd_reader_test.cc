// PCD reader on hand-made files: every DATA kind, header variants, and every
// malformed input the reader must reject with a precise error.
#include "clawplan/io/pcd_reader.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/io/scan_reader.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct FieldSpec {
  std::string name;
  int size;
  char type;
  int count;
};

enum class Kind { kAscii, kBinary, kCompressed };

const char* KindName(Kind k) {
  switch (k) {
    case Kind::kAscii:
      return "ascii";
    case Kind::kBinary:
      return "binary";
    case Kind::kCompressed:
      return "binary_compressed";
  }
  return "";
}

std::string Join(const std::vector<FieldSpec>& fields, int what) {
  std::string s;
  for (const FieldSpec& f : fields) {
    s += ' ';
    if (what == 0) s += f.name;
    if (what == 1) s += std::to_string(f.size);
    if (what == 2) s += f.type;
    if (what == 3) s += std::to_string(f.count);
  }
  return s;
}

std::string Header(const std::vector<FieldSpec>& fields, std::size_t width, std::size_t height,
                   const std::string& data) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS" + Join(fields, 0) +
         "\nSIZE" + Join(fields, 1) + "\nTYPE" + Join(fields, 2) + "\nCOUNT" + Join(fields, 3) +
         "\nWIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(width * height) + "\nDATA " + data +
         "\n";
}

template <typename T>
void Put(std::string* out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out->append(b, sizeof(T));
}

void PutValue(std::string* out, double v, const FieldSpec& f) {
  if (f.type == 'F') {
    if (f.size == 4)
      Put(out, static_cast<float>(v));
    else
      Put(out, v);
    return;
  }
  const std::int64_t i = static_cast<std::int64_t>(v);
  switch (f.size) {
    case 1:
      Put(out, static_cast<std::int8_t>(i));
      break;
    case 2:
      Put(out, static_cast<std::int16_t>(i));
      break;
    case 4:
      Put(out, static_cast<std::int32_t>(i));
      break;
    default:
      Put(out, i);
  }
}

std::string AsciiValue(double v, const FieldSpec& f) {
  char b[64];
  if (f.type != 'F') return std::to_string(static_cast<std::int64_t>(v));
  if (std::isnan(v)) return "nan";
  const auto r =
      f.size == 4 ? std::to_chars(b, b + 64, static_cast<float>(v)) : std::to_chars(b, b + 64, v);
  return std::string(b, r.ptr);
}

// Literal runs only: a valid LZF stream of `raw`.
std::string LiteralLzf(const std::string& raw) {
  std::string out;
  for (std::size_t i = 0; i < raw.size(); i += 32) {
    const std::size_t n = std::min<std::size_t>(32, raw.size() - i);
    out.push_back(static_cast<char>(n - 1));
    out.append(raw, i, n);
  }
  return out;
}

// values[p] holds the sum(count) values of point p, field after field.
std::string Body(const std::vector<FieldSpec>& fields,
                 const std::vector<std::vector<double>>& values, Kind kind) {
  std::string out;
  if (kind == Kind::kAscii) {
    for (const auto& row : values) {
      std::size_t v = 0;
      std::string line;
      for (const FieldSpec& f : fields) {
        for (int c = 0; c < f.count; ++c) {
          if (!line.empty()) line += ' ';
          line += AsciiValue(row[v++], f);
        }
      }
      out += line + "\n";
    }
    return out;
  }
  if (kind == Kind::kBinary) {
    for (const auto& row : values) {
      std::size_t v = 0;
      for (const FieldSpec& f : fields) {
        for (int c = 0; c < f.count; ++c) PutValue(&out, row[v++], f);
      }
    }
    return out;
  }
  std::string soa;
  std::size_t first = 0;
  for (const FieldSpec& f : fields) {
    for (const auto& row : values) {
      for (int c = 0; c < f.count; ++c) PutValue(&soa, row[first + c], f);
    }
    first += f.count;
  }
  const std::string packed = LiteralLzf(soa);
  Put(&out, static_cast<std::uint32_t>(packed.size()));
  Put(&out, static_cast<std::uint32_t>(soa.size()));
  return out + packed;
}

std::string MakePcd(const std::vector<FieldSpec>& fields, std::size_t width, std::size_t height,
                    const std::vector<std::vector<double>>& values, Kind kind) {
  return Header(fields, width, height, KindName(kind)) + Body(fields, values, kind);
}

const std::vector<FieldSpec> kXyz = {{"x", 4, 'F', 1}, {"y", 4, 'F', 1}, {"z", 4, 'F', 1}};

// Padding, colour, normals, a multi-count descriptor, integers, a double.
const std::vector<FieldSpec> kRich = {
    {"intensity", 4, 'F', 1}, {"x", 4, 'F', 1},        {"_", 1, 'U', 4},
    {"y", 4, 'F', 1},         {"rgb", 4, 'U', 1},      {"z", 4, 'F', 1},
    {"normal_x", 4, 'F', 1},  {"normal_y", 4, 'F', 1}, {"normal_z", 4, 'F', 1},
    {"curvature", 4, 'F', 1}, {"desc", 4, 'F', 3},     {"label", 2, 'I', 1},
    {"ring", 1, 'U', 1},      {"time", 8, 'F', 1},     {"id", 8, 'U', 1}};

std::vector<double> RichRow(double x, double y, double z, int i) {
  return {0.5 * i, x,          0,   0,    0, 0, y, 255.0 * i, z,
          0.1,     0.2,        0.3, 0.01, 1, 2, 3, -7.0 * i,  static_cast<double>(i % 200),
          1e9 + i, 12345.0 + i};
}

Result<PointPatch> Read(const std::string& bytes, const ScanReadOptions& options = {},
                        const std::string& name = "cloud.pcd") {
  return ReadPcd(bytes, options, name);
}

void ExpectError(const Result<PointPatch>& r, StatusCode code,
                 std::initializer_list<const char*> parts) {
  ASSERT_FALSE(r.ok()) << "expected an error containing " << *parts.begin();
  EXPECT_EQ(r.status().code(), code) << r.status().ToString();
  for (const char* p : parts) EXPECT_THAT(r.status().message(), HasSubstr(p));
}

double F(double v) { return static_cast<double>(static_cast<float>(v)); }

class PcdKindTest : public ::testing::TestWithParam<Kind> {};

INSTANTIATE_TEST_SUITE_P(AllKinds, PcdKindTest,
                         ::testing::Values(Kind::kAscii, Kind::kBinary, Kind::kCompressed),
                         [](const auto& info) { return std::string(KindName(info.param)); });

TEST_P(PcdKindTest, ReadsXyzAmongExtraFields) {
  std::vector<std::vector<double>> rows;
  std::vector<Eigen::Vector3d> expected;
  for (int i = 0; i < 50; ++i) {
    const double x = 0.1 * i - 2.3, y = 1.0 / (i + 3), z = -1e-4 * i * i;
    rows.push_back(RichRow(x, y, z, i));
    expected.emplace_back(F(x), F(y), F(z));
  }
  Result<PointPatch> r = Read(MakePcd(kRich, 50, 1, rows, GetParam()));
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(r->points[i], expected[i]) << i;
  EXPECT_EQ(r->width, 0u);  // HEIGHT 1: unorganized
  EXPECT_EQ(r->height, 0u);
  EXPECT_EQ(r->source, "cloud.pcd");
  EXPECT_EQ(r->origin, Eigen::Vector3d::Zero());
}

TEST_P(PcdKindTest, OrganizedCloudKeepsGrid) {
  std::vector<std::vector<double>> rows;
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 5; ++col) rows.push_back({col * 0.25, row * 0.5, 1.0});
  }
  Result<PointPatch> r = Read(MakePcd(kXyz, 5, 4, rows, GetParam()));
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->width, 5u);
  EXPECT_EQ(r->height, 4u);
  EXPECT_TRUE(r->organized());
  EXPECT_EQ(r->points[2 * 5 + 3], Eigen::Vector3d(0.75, 1.0, 1.0));
}

TEST_P(PcdKindTest, DoubleCoordinatesAreExact) {
  const std::vector<FieldSpec> fields = {{"x", 8, 'F', 1}, {"y", 8, 'F', 1}, {"z", 4, 'F', 1}};
  Result<PointPatch> r =
      Read(MakePcd(fields, 2, 1, {{0.1, 1.0 / 3, 0.1}, {1e-300, -123456.789, 2}}, GetParam()));
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->points[0], Eigen::Vector3d(0.1, 1.0 / 3, F(0.1)));
  EXPECT_EQ(r->points[1], Eigen::Vector3d(1e-300, -123456.789, 2));
}

TEST_P(PcdKindTest, NonFiniteIsAnErrorNamingThePoint) {
  const std::vector<std::vector<double>> rows = {{0, 0, 0}, {1, 1, 1}, {2, kNaN, 2}, {3, 3, 3}};
  Result<PointPatch> r = Read(MakePcd(kXyz, 2, 2, rows, GetParam()));
  ExpectError(r, StatusCode::kInvalidArgument,
              {"cloud.pcd", "point 2 ", "non-finite", "drop_non_finite"});
  if (GetParam() == Kind::kAscii) {
    // Header has 11 lines; point 2 is on line 14.
    EXPECT_THAT(r.status().message(), HasSubstr("cloud.pcd:14:"));
  }
}

TEST_P(PcdKindTest, DroppingNonFiniteMakesOrganizedCloudUnorganized) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<double>> rows = {
      {kNaN, kNaN, kNaN}, {1, 1, 1}, {2, 2, inf}, {3, 3, 3}};
  ScanReadOptions options;
  options.drop_non_finite = true;
  Result<PointPatch> r = Read(MakePcd(kXyz, 2, 2, rows, GetParam()), options);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ(r->points[0], Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(r->points[1], Eigen::Vector3d(3, 3, 3));
  EXPECT_EQ(r->width, 0u);
  EXPECT_EQ(r->height, 0u);
}

TEST_P(PcdKindTest, DroppingNothingKeepsGrid) {
  ScanReadOptions options;
  options.drop_non_finite = true;
  Result<PointPatch> r = Read(MakePcd(kXyz, 1, 2, {{1, 2, 3}, {4, 5, 6}}, GetParam()), options);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->width, 1u);
  EXPECT_EQ(r->height, 2u);
}

TEST_P(PcdKindTest, UnitsScaleCoordinates) {
  const std::vector<FieldSpec> fields = {{"x", 8, 'F', 1}, {"y", 8, 'F', 1}, {"z", 8, 'F', 1}};
  ScanReadOptions options;
  options.units = LengthUnit::kMillimetre;
  Result<PointPatch> r = Read(MakePcd(fields, 1, 1, {{1000, 250, -4}}, GetParam()), options);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->points[0], Eigen::Vector3d(1000 * 1e-3, 250 * 1e-3, -4 * 1e-3));
  options.units = LengthUnit::kMicrometre;
  r = Read(MakePcd(fields, 1, 1, {{1000, 250, -4}}, GetParam()), options);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->points[0], Eigen::Vector3d(1000 * 1e-6, 250 * 1e-6, -4 * 1e-6));
}

TEST_P(PcdKindTest, ZeroPointsIsAnEmptyPatch) {
  std::string pcd = Header(kXyz, 0, 1, KindName(GetParam()));
  if (GetParam() == Kind::kCompressed) pcd += std::string(8, '\0');  // as PCL writes it
  Result<PointPatch> r = Read(pcd);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_TRUE(r->empty());
}

TEST_P(PcdKindTest, TruncatedDataIsDataLoss) {
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < 20; ++i) rows.push_back(RichRow(i, -i, 2 * i, i));
  const std::string header = Header(kRich, 20, 1, KindName(GetParam()));
  const std::string full = header + Body(kRich, rows, GetParam());
  ASSERT_TRUE(Read(full).ok());
  const std::size_t body = full.size() - header.size();
  for (std::size_t keep : {std::size_t{0}, std::size_t{1}, std::size_t{4}, std::size_t{7},
                           std::size_t{8}, std::size_t{9}, body / 2, body - 2, body - 1}) {
    SCOPED_TRACE("body bytes kept: " + std::to_string(keep));
    if (GetParam() == Kind::kAscii && keep >= body - 2) {
      // A cut inside the final value of the final line cannot be detected
      // in text; a missing final newline is fine. See the tests below.
      continue;
    }
    Result<PointPatch> r = Read(full.substr(0, header.size() + keep));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kDataLoss) << r.status().ToString();
    EXPECT_THAT(r.status().message(), HasSubstr("cloud.pcd"));
    EXPECT_THAT(r.status().message(),
                ::testing::AnyOf(HasSubstr("truncated"), HasSubstr("corrupt")));
  }
}

TEST(PcdReaderTest, AsciiMissingOnlyFinalNewlineIsComplete) {
  std::string pcd = MakePcd(kXyz, 2, 1, {{1, 2, 3}, {4, 5, 6}}, Kind::kAscii);
  pcd.pop_back();
  Result<PointPatch> r = Read(pcd);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->points[1], Eigen::Vector3d(4, 5, 6));
}

TEST(PcdReaderTest, AsciiCutInsideLastLineIsDataLoss) {
  const std::string pcd = Header(kXyz, 3, 1, "ascii") + "1 2 3\n4 5 6\n7 8";
  ExpectError(Read(pcd), StatusCode::kDataLoss,
              {"cloud.pcd:14:", "point 2: the last line ends after 2 of 3 values", "truncated"});
}

TEST(PcdReaderTest, BinaryCutAtSeveralPointsNamesSizes) {
  std::vector<std::vector<double>> rows(100, {1, 2, 3});
  const std::string header = Header(kXyz, 100, 1, "binary");
  const std::string full = header + Body(kXyz, rows, Kind::kBinary);
  for (std::size_t cut : {header.size(), header.size() + 11, header.size() + 12,
                          header.size() + 600, full.size() - 1}) {
    Result<PointPatch> r = Read(full.substr(0, cut));
    ExpectError(r, StatusCode::kDataLoss,
                {"cloud.pcd", "binary data is truncated", "100 points of 12 bytes need 1200"});
  }
}

TEST(PcdReaderTest, HeaderCutBeforeDataLineIsDataLoss) {
  const std::string full = MakePcd(kXyz, 1, 1, {{1, 2, 3}}, Kind::kBinary);
  const std::size_t data = full.find("DATA");
  for (std::size_t cut : {std::size_t{10}, data - 1, data}) {
    Result<PointPatch> r = Read(full.substr(0, cut));
    ExpectError(r, StatusCode::kDataLoss, {"cloud.pcd", "without a DATA line"});
  }
}

TEST(PcdReaderTest, EmptyFile) {
  ExpectError(Read(""), StatusCode::kInvalidArgument, {"cloud.pcd", "file is empty"});
}

TEST(PcdReaderTest, VersionFiveWithoutSizeTypeWidth) {
  const std::string pcd =
      "# old file\nVERSION .5\nCOLUMNS x y z\nPOINTS 2\nDATA ascii\n1 2 3\n4.5 5 6\n";
  Result<PointPatch> r = Read(pcd);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ(r->points[1], Eigen::Vector3d(4.5, 5, 6));
}

TEST(PcdReaderTest, VersionSixWithoutCount) {
  const std::string pcd =
      "VERSION 0.6\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\n"
      "POINTS 1\nDATA ascii\n1 2 3\n";
  Result<PointPatch> r = Read(pcd);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->points[0], Eigen::Vector3d(1, 2, 3));
}

TEST(PcdReaderTest, CrlfLinesCommentsAndBlankDataLines) {
  const std::string pcd =
      "# .PCD v0.7\r\n# written on Windows\r\nVERSION 0.7\r\nFIELDS x y z rgb\r\n"
      "SIZE 4 4 4 4\r\nTYPE F F F F\r\nCOUNT 1 1 1 1\r\nWIDTH 2\r\nHEIGHT 1\r\n"
      "VIEWPOINT 0 0 0 1 0 0 0\r\nPOINTS 2\r\nDATA ascii\r\n"
      "0.5 -1.25 3e-3 4278190080\r\n\r\n  \t\r\n7 8 9 16777215\r\n";
  Result<PointPatch> r = Read(pcd);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ(r->points[0], Eigen::Vector3d(0.5, -1.25, F(3e-3)));
  EXPECT_EQ(r->points[1], Eigen::Vector3d(7, 8, 9));
}

TEST(PcdReaderTest, AsciiFloatFieldsRoundToFloat) {
  // 0.1 in a F 4 field is the float 0.1f, as PCL would hold it.
  const std::string pcd = Header(kXyz, 1, 1, "ascii") + "0.1 0.2 0.30000001\n";
  Result<PointPatch> r = Read(pcd);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->points[0], Eigen::Vector3d(F(0.1), F(0.2), F(0.3)));
}

TEST(PcdReaderTest, SizeTypeCountLengthsMustMatchFields) {
  const std::string base =
      "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
      "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3 4\n";
  ASSERT_TRUE(Read(base).ok());
  std::string bad = base;
  bad.replace(bad.find("SIZE 4 4 4 4"), 12, "SIZE 4 4 4");
  ExpectError(Read(bad), StatusCode::kInvalidArgument,
              {"cloud.pcd:3", "SIZE lists 3 values but FIELDS names 4 fields"});
  bad = base;
  bad.replace(bad.find("TYPE F F F U"), 12, "TYPE F F F U U");
  ExpectError(Read(bad), StatusCode::kInvalidArgument,
              {"cloud.pcd:4", "TYPE lists 5 values but FIELDS names 4 fields"});
  bad = base;
  bad.replace(bad.find("COUNT 1 1 1 1"), 13, "COUNT 1 1");
  ExpectError(Read(bad), StatusCode::kInvalidArgument,
              {"cloud.pcd:5", "COUNT lists 2 values but FIELDS names 4 fields"});
}

TEST(PcdReaderTest, BadSizeTypeCountValues) {
  auto pcd = [](const std::string& size, const std::string& type, const std::string& count) {
    return "VERSION 0.7\nFIELDS x y z\nSIZE " + size + "\nTYPE " + type + "\nCOUNT " + count +
           "\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n";
  };
  ASSERT_TRUE(Read(pcd("4 4 4", "F F F", "1 1 1")).ok());
  ExpectError(Read(pcd("4 3 4", "F F F", "1 1 1")), StatusCode::kInvalidArgument,
              {"field 'y' has SIZE '3'"});
  ExpectError(Read(pcd("4 4 2", "F F F", "1 1 1")), StatusCode::kInvalidArgument,
              {"field 'z' has TYPE F with SIZE 2"});
  ExpectError(Read(pcd("4 4 4", "F X F", "1 1 1")), StatusCode::kInvalidArgument,
              {"field 'y' has TYPE 'X'"});
  ExpectError(Read(pcd("4 4 4", "F F F", "1 0 1")), StatusCode::kInvalidArgument,
              {"field 'y' has COUNT '0'"});
  ExpectError(Read(pcd("4 4 4", "F F F", "1 1 99999999999")), StatusCode::kInvalidArgument,
              {"field 'z' has COUNT"});
  ExpectError(Read(pcd("4 4 4", "F F F", "1 1 3")), StatusCode::kInvalidArgument,
              {"field 'z'", "COUNT 3", "coordinates must be F 4 or F 8"});
  ExpectError(Read(pcd("4 4 4", "I F F", "1 1 1")), StatusCode::kInvalidArgument,
              {"field 'x' is I 4", "coordinates must be F 4 or F 8"});
}

TEST(PcdReaderTest, MissingCoordinateField) {
  const std::string pcd =
      "VERSION 0.7\nFIELDS x z rgb\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n";
  ExpectError(Read(pcd), StatusCode::kInvalidArgument,
              {"cloud.pcd", "missing field 'y'", "FIELDS x z rgb"});
}

TEST(PcdReaderTest, DuplicateCoordinateField) {
  const std::string pcd =
      "VERSION 0.7\nFIELDS x y z x\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
      "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3 4\n";
  ExpectError(Read(pcd), StatusCode::kInvalidArgument, {"names 'x' twice"});
}

TEST(PcdReaderTest, PointsMustEqualWidthTimesHeight) {
  std::string pcd =
      MakePcd(kXyz, 3, 2, std::vector<std::vector<double>>(6, {1, 2, 3}), Kind::kBinary);
  pcd.replace(pcd.find("POINTS 6"), 8, "POINTS 5");
  ExpectError(Read(pcd), StatusCode::kInvalidArgument,
              {"cloud.pcd", "POINTS 5 differs from WIDTH x HEIGHT = 3 x 2 = 6"});
}

TEST(PcdReaderTest, WidthTimesHeightOverflow) {
  const std::string pcd =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      "WIDTH 4294967296\nHEIGHT 4294967297\nDATA binary\n";
  ExpectError(Read(pcd), StatusCode::kInvalidArgument, {"overflows"});
}

TEST(PcdReaderTest, AbsurdPointCountsFailBeforeAllocating) {
  for (Kind kind : {Kind::kAscii, Kind::kBinary}) {
    std::string pcd = Header(kXyz, 1, 1, KindName(kind)) + Body(kXyz, {{1, 2, 3}}, kind);
    pcd.replace(pcd.find("WIDTH 1"), 7, "WIDTH 1000000000000");
    pcd.replace(pcd.find("POINTS 1"), 8, "POINTS 1000000000000");
    ExpectError(Read(pcd), StatusCode::kDataLoss, {"cloud.pcd", "1000000000000", "truncated"});
  }
  // binary_compressed: the size header claims 4 GB from a few bytes.
  std::string pcd = Header(kXyz, 357913941, 1, "binary_compressed");
  Put(&pcd, std::uint32_t{2});
  Put(&pcd, std::uint32_t{4294967292u});
  pcd += std::string("\x01\x00\x00", 3);
  ExpectError(Read(pcd), StatusCode::kDataLoss,
              {"cloud.pcd", "2 compressed bytes cannot expand to 4294967292"});
  // Overflowing POINTS x point size.
  pcd = Header(kXyz, 1, 1, "binary") + std::string(12, '\0');
  pcd.replace(pcd.find("WIDTH 1"), 7, "WIDTH 4611686018427387904");
  pcd.replace(pcd.find("POINTS 1"), 8, "POINTS 4611686018427387904");
  ExpectError(Read(pcd), StatusCode::kDataLoss, {"more than 2^64"});
}

TEST(PcdReaderTest, CompressedSizesMustMatchHeader) {
  std::string pcd = MakePcd(kXyz, 2, 1, {{1, 2, 3}, {4, 5, 6}}, Kind::kCompressed);
  const std::size_t sizes = pcd.find("binary_compressed\n") + 18;
  std::string bad = pcd;
  bad[sizes + 4] = 23;  // uncompressed size 23 instead of 24
  ExpectError(Read(bad), StatusCode::kDataLoss,
              {"declares 23 uncompressed bytes", "2 points of 12 bytes need 24"});
  bad = pcd;
  bad[sizes] = static_cast<char>(bad[sizes] + 1);  // one compressed byte more than present
  ExpectError(Read(bad), StatusCode::kDataLoss, {"truncated", "compressed bytes declared"});
}

TEST(PcdReaderTest, CorruptCompressedDataIsDataLoss) {
  const std::string pcd = MakePcd(kXyz, 2, 1, {{1, 2, 3}, {4, 5, 6}}, Kind::kCompressed);
  const std::size_t stream = pcd.find("binary_compressed\n") + 18 + 8;
  std::string bad = pcd;
  bad[stream] = static_cast<char>(0xE0);  // back-reference before the start
  ExpectError(Read(bad), StatusCode::kDataLoss, {"cloud.pcd", "corrupt LZF data"});
  bad = pcd;
  bad[stream] = 30;  // literal run longer than the stream
  ExpectError(Read(bad), StatusCode::kDataLoss, {"cloud.pcd", "corrupt LZF data"});
}

TEST(PcdReaderTest, AsciiRowWithTooFewOrTooManyValues) {
  std::string pcd = Header(kRich, 2, 1, "ascii");
  const std::string body = Body(kRich, {RichRow(1, 2, 3, 0), RichRow(4, 5, 6, 1)}, Kind::kAscii);
  const std::string first = body.substr(0, body.find('\n') + 1);
  ExpectError(Read(pcd + first + "1 2 3\n"), StatusCode::kInvalidArgument,
              {"cloud.pcd:13:", "point 1 has 3 values, expected 20"});
  ExpectError(Read(pcd + first + first.substr(0, first.size() - 1) + " 9\n"),
              StatusCode::kInvalidArgument, {"cloud.pcd:13:", "point 1 has 21 values"});
}

TEST(PcdReaderTest, AsciiNonNumericCoordinate) {
  const std::string pcd = Header(kXyz, 2, 1, "ascii") + "1 2 3\n4 five 6\n";
  ExpectError(Read(pcd), StatusCode::kInvalidArgument,
              {"cloud.pcd:13:", "point 1: y value 'five' is not a number"});
}

TEST(PcdReaderTest, AsciiTooFewRowsIsDataLoss) {
  const std::string pcd = Header(kXyz, 3, 1, "ascii") + "1 2 3\n4 5 6\n\n";
  ExpectError(Read(pcd), StatusCode::kDataLoss,
              {"cloud.pcd", "ascii data ends after 2 of 3 points"});
}

TEST(PcdReaderTest, UnknownDataKind) {
  const std::string pcd = Header(kXyz, 1, 1, "binary_lz4") + "xxxxxxxxxxxx";
  ExpectError(
      Read(pcd), StatusCode::kInvalidArgument,
      {"cloud.pcd:11", "unknown DATA kind 'binary_lz4'", "ascii, binary or binary_compressed"});
}

TEST(PcdReaderTest, UnknownKeywordAndBadVersion) {
  ExpectError(Read("VERSION 0.7\nFIELDS x y z\nCOLOUR red\nDATA ascii\n"),
              StatusCode::kInvalidArgument, {"cloud.pcd:3", "unknown PCD header keyword 'COLOUR'"});
  ExpectError(Read("VERSION 2.0\nFIELDS x y z\nPOINTS 0\nDATA ascii\n"),
              StatusCode::kInvalidArgument, {"cloud.pcd:1", "unsupported PCD VERSION '2.0'"});
  ExpectError(Read("ply\nformat ascii 1.0\n"), StatusCode::kInvalidArgument,
              {"unknown PCD header keyword 'ply'"});
  ExpectError(Read("VERSION 0.7\nFIELDS x y z\nWIDTH -3\nDATA ascii\n"),
              StatusCode::kInvalidArgument, {"WIDTH value '-3'"});
  ExpectError(Read("VERSION 0.7\nFIELDS x y z\nVIEWPOINT 0 0 0\nPOINTS 0\nDATA ascii\n"),
              StatusCode::kInvalidArgument, {"VIEWPOINT needs 7 numbers"});
  ExpectError(Read("VERSION 0.7\nSIZE 4 4 4\nPOINTS 0\nDATA ascii\n"), StatusCode::kInvalidArgument,
              {"no FIELDS line"});
}

TEST(PcdReaderTest, HugeHeaderLineIsRejected) {
  ExpectError(Read(std::string(3 << 20, 'a')), StatusCode::kInvalidArgument,
              {"cloud.pcd:1:", "longer than 1048576"});
  std::string spaces = "FIELDS";
  for (int i = 0; i < (1 << 20); ++i) spaces += " x";
  ExpectError(Read("VERSION 0.7\n" + spaces + "\n"), StatusCode::kInvalidArgument,
              {"cloud.pcd:2:", "longer than"});
}

TEST(PcdReaderTest, TrailingBytesAfterDeclaredPointsAreIgnored) {
  std::string pcd = MakePcd(kXyz, 1, 1, {{1, 2, 3}}, Kind::kBinary) + "extra";
  Result<PointPatch> r = Read(pcd);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->size(), 1u);
}

}  // namespace
}  // namespace clawplan
