// ReadScan / ReadScanFromBuffer / WriteXyz: dispatch on the extension, file
// errors, committed fixtures, units, the XYZ round trip, speed, and
// robustness against truncated or mutated input.
#include "clawplan/io/scan_reader.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/synth/synthetic_wall.h"
#include "support/temp_dir.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kDataDir = std::string(CLAWPLAN_TEST_DATA_DIR) + "/io/";

// A fresh directory per test, removed afterwards.
class ScanFileTest : public ::testing::Test {
 protected:
  const test_support::TempDir dir_;
};

void ExpectError(const Status& st, StatusCode code, std::initializer_list<std::string> parts) {
  ASSERT_FALSE(st.ok()) << "expected an error containing " << *parts.begin();
  EXPECT_EQ(st.code(), code) << st.ToString();
  for (const std::string& p : parts) EXPECT_THAT(st.message(), HasSubstr(p));
}

TEST(ScanFormatTest, ExtensionsAreCaseInsensitive) {
  const std::pair<const char*, ScanFormat> cases[] = {
      {"a.pcd", ScanFormat::kPcd},    {"DIR/B.PCD", ScanFormat::kPcd},
      {"scan.Ply", ScanFormat::kPly}, {"/x/y.v2/wall.xyz", ScanFormat::kXyz},
      {"wall.TXT", ScanFormat::kXyz}, {"wall.csv", ScanFormat::kXyz},
      {"wall.asc", ScanFormat::kXyz}, {"archive.tar.XyZ", ScanFormat::kXyz}};
  for (const auto& [path, format] : cases) {
    Result<ScanFormat> f = ScanFormatFromPath(path);
    ASSERT_TRUE(f.ok()) << path << ": " << f.status().ToString();
    EXPECT_EQ(*f, format) << path;
  }
  EXPECT_STREQ(ScanFormatName(ScanFormat::kPly), "PLY");
}

TEST(ScanFormatTest, UnknownExtensionNamesItAndTheAcceptedOnes) {
  ExpectError(ScanFormatFromPath("site/wall.las").status(), StatusCode::kInvalidArgument,
              {"site/wall.las", "unknown scan file extension '.las'",
               ".pcd, .ply, .xyz, .txt, .csv, .asc"});
  ExpectError(ScanFormatFromPath("dir.pcd/wall").status(), StatusCode::kInvalidArgument,
              {"no extension", ".pcd"});
  ExpectError(ScanFormatFromPath(".pcd").status(), StatusCode::kInvalidArgument, {"no extension"});
}

TEST_F(ScanFileTest, UnknownExtensionIsCheckedBeforeOpening) {
  ExpectError(ReadScan(dir_.File("missing.e57")).status(), StatusCode::kInvalidArgument,
              {"'.e57'"});
}

TEST_F(ScanFileTest, MissingFileIsNotFound) {
  for (const char* name : {"missing.pcd", "missing.ply", "missing.xyz", "no/dir/x.csv"}) {
    const std::string path = dir_.File(name);
    ExpectError(ReadScan(path).status(), StatusCode::kNotFound, {path, "no such file"});
  }
}

TEST_F(ScanFileTest, DirectoryIsInvalidArgument) {
  std::filesystem::create_directories(dir_.File("folder.pcd"));
  ExpectError(ReadScan(dir_.File("folder.pcd")).status(), StatusCode::kInvalidArgument,
              {"folder.pcd", "is a directory"});
}

TEST_F(ScanFileTest, EmptyFileOfEveryFormat) {
  for (const char* name : {"empty.pcd", "empty.ply", "empty.xyz", "empty.csv"}) {
    const std::string path = dir_.Write(name, "");
    ExpectError(ReadScan(path).status(), StatusCode::kInvalidArgument, {path, "file is empty"});
  }
}

TEST_F(ScanFileTest, DispatchesOnExtension) {
  const std::string pcd = "VERSION 0.7\nFIELDS x y z\nPOINTS 1\nDATA ascii\n1 2 3\n";
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\n"
      "property double z\nend_header\n1 2 3\n";
  for (const auto& [name, bytes] : {std::pair{"a.PCD", pcd}, std::pair{"b.ply", ply},
                                    std::pair{"c.Csv", std::string("1,2,3\n")}}) {
    const std::string path = dir_.Write(name, bytes);
    Result<PointPatch> r = ReadScan(path);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    EXPECT_EQ(r->points.at(0), Eigen::Vector3d(1, 2, 3));
    EXPECT_EQ(r->source, path);
  }
  // A PLY file named .pcd is read as PCD and rejected clearly.
  ExpectError(ReadScan(dir_.Write("mislabelled.pcd", ply)).status(), StatusCode::kInvalidArgument,
              {"mislabelled.pcd:1", "unknown PCD header keyword 'ply'"});
}

TEST(ScanReaderTest, FromBufferUsesTheGivenName) {
  Result<PointPatch> r =
      ReadScanFromBuffer("1 2 3\n", ScanFormat::kXyz, ScanReadOptions(), "upload#42");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->source, "upload#42");
  ExpectError(ReadScanFromBuffer("", ScanFormat::kPly, ScanReadOptions(), "upload#43").status(),
              StatusCode::kInvalidArgument, {"upload#43", "file is empty"});
}

TEST(ScanFixtureTest, TyScanExport) {
  Result<PointPatch> r = ReadScan(kDataDir + "tyscan_export.xyz");
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 4u);
  EXPECT_EQ(r->points[0], Eigen::Vector3d(0.0125, 0.0034, -0.0005));
  EXPECT_EQ(r->points[3], Eigen::Vector3d(0.0128, 0.0035, -0.00049));
}

TEST(ScanFixtureTest, CubePlyInMillimetres) {
  ScanReadOptions options;
  options.units = LengthUnit::kMillimetre;
  Result<PointPatch> r = ReadScan(kDataDir + "cube_ascii.ply", options);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 8u);
  EXPECT_EQ(r->points[6], Eigen::Vector3d(10 * 1e-3, 10 * 1e-3, 10 * 1e-3));
  EXPECT_EQ(r->points[7], Eigen::Vector3d(0, 10 * 1e-3, 10 * 1e-3));
}

TEST(ScanFixtureTest, OrganizedPcdWithMissingPoint) {
  const std::string path = kDataDir + "organized_ascii.pcd";
  ExpectError(ReadScan(path).status(), StatusCode::kInvalidArgument,
              {path + ":16:", "point 4 ", "non-finite"});
  ScanReadOptions options;
  options.drop_non_finite = true;
  Result<PointPatch> r = ReadScan(path, options);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->size(), 5u);
  EXPECT_FALSE(r->organized());
  EXPECT_EQ(r->width, 0u);
  EXPECT_EQ(r->points[4],
            Eigen::Vector3d(static_cast<float>(0.002), static_cast<float>(0.001), 0.5));
}

TEST(ScanFixtureTest, CsvInMicrometresAndMetres) {
  for (const char* unit : {"m", "mm", "um"}) {
    Result<LengthUnit> u = ParseLengthUnit(unit);
    ASSERT_TRUE(u.ok());
    ScanReadOptions options;
    options.units = *u;
    Result<PointPatch> r = ReadScan(kDataDir + "points_mm.csv", options);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    const double s = MetresPer(*u);
    EXPECT_EQ(r->points[1], Eigen::Vector3d(12.75 * s, 3.25 * s, -0.25 * s)) << unit;
  }
  EXPECT_FALSE(ParseLengthUnit("km").ok());
}

TEST_F(ScanFileTest, WriteXyzRoundTripsExactly) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  PointPatch patch;
  patch.origin = Eigen::Vector3d(12.3456789, -0.001, 1e-7);
  patch.source = "synthetic\nwall";
  for (int i = 0; i < 1000; ++i) patch.points.emplace_back(u(rng), u(rng), u(rng) * 1e-3);
  patch.points.emplace_back(0, 0, 0);
  const std::string path = dir_.File("out.xyz");
  ASSERT_TRUE(WriteXyz(path, patch).ok());

  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  EXPECT_THAT(first, StartsWith("# "));
  EXPECT_THAT(first, HasSubstr("1001 points"));

  Result<PointPatch> r = ReadScan(path);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), patch.size());
  for (std::size_t i = 0; i < patch.size(); ++i) {
    ASSERT_EQ(r->points[i], patch.origin + patch.points[i]) << i;
  }
}

// `grasp_client synth`'s wall (MakeGaussianRoughWall, row-major, x fastest)
// written as XYZ, CSV and PLY reads back organized with its shape.
TEST_F(ScanFileTest, SynthGridRoundTripsOrganized) {
  RoughWallOptions o;
  o.nx = 30;
  o.ny = 20;
  o.seed = 4;
  const PointPatch wall = MakeGaussianRoughWall(o);
  ASSERT_EQ(wall.size(), 600u) << wall.source;

  const std::string xyz = dir_.File("wall.xyz");
  ASSERT_TRUE(WriteXyz(xyz, wall).ok());
  std::string csv = "x,y,z\n", ply_body;
  for (const Eigen::Vector3d& p : wall.points) {
    char line[128];
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g\n", p.x(), p.y(), p.z());
    csv += line;
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    ply_body += line;
  }
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 600\nproperty double x\nproperty double y\n"
      "property double z\nend_header\n" +
      ply_body;
  for (const std::string& path : {xyz, dir_.Write("wall.csv", csv), dir_.Write("wall.ply", ply)}) {
    SCOPED_TRACE(path);
    Result<PointPatch> r = ReadScan(path);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    EXPECT_TRUE(r->organized());
    EXPECT_EQ(r->width, 30u);
    EXPECT_EQ(r->height, 20u);
    ASSERT_EQ(r->size(), wall.size());
    for (std::size_t i = 0; i < wall.size(); ++i) ASSERT_EQ(r->points[i], wall.points[i]) << i;
  }

  // With x, y jitter of a tenth of the spacing it is scattered data.
  o.xy_jitter_m = 0.1 * o.spacing_m;
  const std::string jittered = dir_.File("jittered.xyz");
  ASSERT_TRUE(WriteXyz(jittered, MakeGaussianRoughWall(o)).ok());
  Result<PointPatch> r = ReadScan(jittered);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->size(), 600u);
  EXPECT_FALSE(r->organized());
}

TEST_F(ScanFileTest, WriteXyzErrors) {
  PointPatch patch;
  patch.points.emplace_back(1, 2, 3);
  ExpectError(WriteXyz(dir_.File("no/such/dir/out.xyz"), patch), StatusCode::kNotFound,
              {"no/such/dir/out.xyz", "cannot create"});
  std::filesystem::create_directories(dir_.File("taken"));
  const Status st = WriteXyz(dir_.File("taken"), patch);
  EXPECT_FALSE(st.ok());
  EXPECT_THAT(st.message(), HasSubstr("taken"));
}

template <typename T>
void Put(std::string* out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out->append(b, sizeof(T));
}

TEST_F(ScanFileTest, MillionPointBinaryPcdReadsCompletely) {
  constexpr int kN = 1000000;
  std::string pcd =
      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\n"
      "SIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 1000\nHEIGHT 1000\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1000000\nDATA binary\n";
  pcd.reserve(pcd.size() + 16 * kN);
  for (int i = 0; i < kN; ++i) {
    Put(&pcd, 1e-4f * (i % 1000));
    Put(&pcd, 1e-4f * (i / 1000));
    Put(&pcd, 1e-6f * (i % 77));
    Put(&pcd, std::uint32_t{0xff00ff00u});
  }
  const std::string path = dir_.Write("big.pcd", pcd);
  Result<PointPatch> r = ReadScan(path);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), static_cast<std::size_t>(kN));
  EXPECT_EQ(r->width, 1000u);
  EXPECT_EQ(r->points[123456], Eigen::Vector3d(1e-4f * 456, 1e-4f * 123, 1e-6f * (123456 % 77)));
}

TEST_F(ScanFileTest, MillionLineXyzReadsCompletely) {
  constexpr int kN = 1000000;
  std::string xyz = "Exported selected points by TYScan 2012\n";
  xyz.reserve(kN * 32);
  char line[96];
  for (int i = 0; i < kN; ++i) {
    const int n = std::snprintf(line, sizeof(line), "%.6f\t%.6f\t%.7f\t%d\n", 1e-5 * (i % 1000),
                                1e-5 * (i / 1000), 1e-7 * (i % 91), i % 4096);
    xyz.append(line, static_cast<std::size_t>(n));
  }
  const std::string path = dir_.Write("big.xyz", xyz);
  Result<PointPatch> r = ReadScan(path);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), static_cast<std::size_t>(kN));
  EXPECT_EQ(r->points[654321].x(), 1e-5 * 321);
  // A 1000 x 1000 grid, x fastest, written with 6 decimals.
  EXPECT_EQ(r->width, 1000u);
  EXPECT_EQ(r->height, 1000u);
}

// Valid small inputs of every flavour, to be cut and mutated.
std::vector<std::pair<ScanFormat, std::string>> SeedInputs() {
  std::vector<std::pair<ScanFormat, std::string>> seeds;
  const std::string pcd_header =
      "VERSION 0.7\nFIELDS x y _ z rgb\nSIZE 4 4 1 8 4\nTYPE F F U F U\nCOUNT 1 1 3 1 1\n"
      "WIDTH 2\nHEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ";
  seeds.emplace_back(ScanFormat::kPcd, pcd_header +
                                           "ascii\n1 2 0 0 0 3 7\n4 5 0 0 0 6 7\n"
                                           "7 8 0 0 0 9 7\n1 1 0 0 0 1 7\n");
  std::string binary, soa;
  for (int i = 0; i < 4; ++i) {
    Put(&binary, 1.0f * i);
    Put(&binary, 2.0f * i);
    binary += std::string(3, 'p');
    Put(&binary, 0.5 * i);
    Put(&binary, std::uint32_t{7});
  }
  seeds.emplace_back(ScanFormat::kPcd, pcd_header + "binary\n" + binary);
  for (int i = 0; i < 4; ++i) Put(&soa, 1.0f * i);
  for (int i = 0; i < 4; ++i) Put(&soa, 2.0f * i);
  soa += std::string(12, 'p');
  for (int i = 0; i < 4; ++i) Put(&soa, 0.5 * i);
  for (int i = 0; i < 4; ++i) Put(&soa, std::uint32_t{7});
  // Literal runs, and a back-reference for the run of 12 padding bytes:
  // one literal 'p', then 11 bytes copied from 1 back (stored length 9 =
  // 7 + extension byte 2).
  std::string packed;
  auto literals = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; i += 32) {
      const std::size_t n = std::min<std::size_t>(32, to - i);
      packed.push_back(static_cast<char>(n - 1));
      packed.append(soa, i, n);
    }
  };
  literals(0, 33);
  packed.push_back(static_cast<char>(7 << 5));
  packed.push_back(2);
  packed.push_back(0);
  literals(44, soa.size());
  std::string compressed;
  Put(&compressed, static_cast<std::uint32_t>(packed.size()));
  Put(&compressed, static_cast<std::uint32_t>(soa.size()));
  seeds.emplace_back(ScanFormat::kPcd, pcd_header + "binary_compressed\n" + compressed + packed);
  const std::string ply_header =
      "ply\nformat %s 1.0\ncomment c\nelement pre 1\nproperty list uchar short l\n"
      "element vertex 3\nproperty uchar r\nproperty float x\nproperty list uint8 int32 n\n"
      "property double y\nproperty int16 z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  auto ply = [&](const char* format) {
    char h[512];
    std::snprintf(h, sizeof(h), ply_header.c_str(), format);
    return std::string(h);
  };
  seeds.emplace_back(
      ScanFormat::kPly,
      ply("ascii") + "2 5 6\n1 0.5 1 9 2.5 3\n2 1.5 0 3.5 4\n3 2.5 2 1 2 4.5 5\n3 0 1 2\n");
  std::string body;
  body.push_back(2);
  Put(&body, std::int16_t{5});
  Put(&body, std::int16_t{6});
  for (int i = 0; i < 3; ++i) {
    body.push_back(static_cast<char>(i));
    Put(&body, 0.5f + i);
    body.push_back(static_cast<char>(i % 2));
    if (i % 2) Put(&body, std::int32_t{9});
    Put(&body, 2.5 + i);
    Put(&body, static_cast<std::int16_t>(3 + i));
  }
  body.push_back(3);
  for (int v : {0, 1, 2}) Put(&body, std::int32_t{v});
  seeds.emplace_back(ScanFormat::kPly, ply("binary_little_endian") + body);
  seeds.emplace_back(ScanFormat::kXyz,
                     "Exported by TYScan\n# c\n1,2,3,4\n5;6;7\n8\t9 10 extra\n\"1\",2,3\n");
  return seeds;
}

TEST(ScanRobustnessTest, SeedsAreValid) {
  for (const auto& [format, bytes] : SeedInputs()) {
    Result<PointPatch> r = ReadScanFromBuffer(bytes, format, ScanReadOptions(), "seed");
    ASSERT_TRUE(r.ok()) << ScanFormatName(format) << ": " << r.status().ToString();
    EXPECT_GE(r->size(), 3u);
  }
}

void CheckOutcome(const Result<PointPatch>& r, std::size_t input_size) {
  if (r.ok()) {
    // A result is never bigger than the input could describe.
    EXPECT_LE(r->size(), input_size);
    for (const Eigen::Vector3d& p : r->points) ASSERT_TRUE(p.allFinite());
    return;
  }
  EXPECT_THAT(r.status().message(), StartsWith("fuzz")) << r.status().ToString();
  EXPECT_NE(r.status().code(), StatusCode::kInternal) << r.status().ToString();
}

TEST(ScanRobustnessTest, EveryTruncationIsHandled) {
  for (const auto& [format, bytes] : SeedInputs()) {
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      // A copy of exactly n bytes, so that sanitizers see any over-read.
      const std::vector<char> cut(bytes.begin(), bytes.begin() + n);
      CheckOutcome(
          ReadScanFromBuffer(std::string_view(cut.data(), n), format, ScanReadOptions(), "fuzz"),
          n);
    }
  }
}

TEST(ScanRobustnessTest, RandomMutationsAreHandled) {
  std::mt19937 rng(1234);
  const char interesting[] = {'\0', '\n', ' ', ',', '-', '9', 'e', '.', '\x7f', '\xff', '\x20'};
  for (const auto& [format, bytes] : SeedInputs()) {
    for (int trial = 0; trial < 3000; ++trial) {
      std::string m = bytes;
      const int edits = 1 + static_cast<int>(rng() % 3);
      for (int k = 0; k < edits; ++k) {
        const std::size_t at = rng() % m.size();
        switch (rng() % 4) {
          case 0:
            m[at] = static_cast<char>(rng());
            break;
          case 1:
            m[at] = interesting[rng() % sizeof(interesting)];
            break;
          case 2:
            m.erase(at, 1 + rng() % 4);
            break;
          default:
            m.insert(at, 1, interesting[rng() % sizeof(interesting)]);
        }
        if (m.empty()) m = "x";
      }
      const std::vector<char> exact(m.begin(), m.end());
      ScanReadOptions options;
      options.drop_non_finite = trial % 2 == 0;
      CheckOutcome(
          ReadScanFromBuffer(std::string_view(exact.data(), exact.size()), format, options, "fuzz"),
          m.size());
    }
  }
}

}  // namespace
}  // namespace clawplan
