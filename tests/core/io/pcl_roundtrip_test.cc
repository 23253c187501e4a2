// Cross-check of the PCD reader against files written by PCL itself
// (pcl::io::savePCDFileASCII / Binary / BinaryCompressed), for the point
// types scans come in, organized and unorganized, with and without the NaN
// points PCL uses for missing measurements. Also checks our LZF decoder
// against PCL's LZF encoder. The only test file that includes PCL headers.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pcl/io/lzf.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "clawplan/io/scan_reader.h"
#include "io/lzf.h"
#include "support/temp_dir.h"

// A point with a multi-count descriptor, a double and a 16-bit field.
struct EIGEN_ALIGN16 PointXYZDescriptor {
  PCL_ADD_POINT4D;
  float descriptor[5];
  double weight;
  std::uint16_t ring;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};
POINT_CLOUD_REGISTER_POINT_STRUCT(PointXYZDescriptor,
                                  (float, x, x)(float, y, y)(float, z, z)(float[5], descriptor,
                                                                          descriptor)(
                                      double, weight, weight)(std::uint16_t, ring, ring))

// Double precision coordinates (F 8 fields).
struct PointXYZDouble {
  double x, y, z;
  float intensity;
};
POINT_CLOUD_REGISTER_POINT_STRUCT(PointXYZDouble,
                                  (double, x, x)(double, y, y)(double, z, z)(float, intensity,
                                                                             intensity))

namespace clawplan {
namespace {

using ::testing::HasSubstr;
using test_support::TempDir;

enum class Writer { kAscii, kBinary, kCompressed };
constexpr Writer kWriters[] = {Writer::kAscii, Writer::kBinary, Writer::kCompressed};

const char* WriterName(Writer w) {
  switch (w) {
    case Writer::kAscii:
      return "ascii";
    case Writer::kBinary:
      return "binary";
    case Writer::kCompressed:
      return "binary_compressed";
  }
  return "";
}

template <typename PointT>
void Save(const std::string& path, const pcl::PointCloud<PointT>& cloud, Writer w) {
  int rc = -1;
  switch (w) {
    case Writer::kAscii:
      rc = pcl::io::savePCDFileASCII(path, cloud);
      break;
    case Writer::kBinary:
      rc = pcl::io::savePCDFileBinary(path, cloud);
      break;
    case Writer::kCompressed:
      rc = pcl::io::savePCDFileBinaryCompressed(path, cloud);
      break;
  }
  ASSERT_EQ(rc, 0) << "PCL failed to write " << path;
}

// Random coordinates over several binary exponents, random bytes in every
// other field (including NaN patterns in float fields, which we skip).
template <typename PointT>
pcl::PointCloud<PointT> RandomCloud(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  pcl::PointCloud<PointT> cloud;
  cloud.resize(n);
  for (PointT& p : cloud.points) {
    auto* bytes = reinterpret_cast<unsigned char*>(&p);
    for (std::size_t i = 0; i < sizeof(PointT); ++i) bytes[i] = static_cast<unsigned char>(rng());
    const double scale = std::ldexp(1.0, static_cast<int>(rng() % 12) - 10);
    p.x = static_cast<decltype(p.x)>(mantissa(rng) * scale);
    p.y = static_cast<decltype(p.y)>(mantissa(rng) * scale);
    p.z = static_cast<decltype(p.z)>(mantissa(rng) * scale);
  }
  cloud.width = static_cast<std::uint32_t>(n);
  cloud.height = 1;
  cloud.is_dense = true;
  return cloud;
}

template <typename PointT>
Eigen::Vector3d Xyz(const PointT& p) {
  return {static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z)};
}

template <typename PointT>
class PclRoundTripTest : public ::testing::Test {};

using PointTypes =
    ::testing::Types<pcl::PointXYZ, pcl::PointXYZRGB, pcl::PointXYZRGBA, pcl::PointXYZI,
                     pcl::PointNormal, pcl::PointXYZRGBNormal, PointXYZDescriptor, PointXYZDouble>;
TYPED_TEST_SUITE(PclRoundTripTest, PointTypes);

TYPED_TEST(PclRoundTripTest, UnorganizedCloudMatchesExactly) {
  TempDir dir;
  const pcl::PointCloud<TypeParam> cloud = RandomCloud<TypeParam>(2000, 17);
  for (Writer w : kWriters) {
    SCOPED_TRACE(WriterName(w));
    const std::string path = dir.File(std::string("cloud_") + WriterName(w) + ".pcd");
    Save(path, cloud, w);
    Result<PointPatch> r = ReadScan(path);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    ASSERT_EQ(r->size(), cloud.size());
    EXPECT_EQ(r->width, 0u);
    EXPECT_EQ(r->height, 0u);
    if (w == Writer::kAscii) {
      // savePCDFileASCII prints 8 significant digits, so the file holds
      // decimal approximations: we must read what PCL itself reads back.
      pcl::PointCloud<TypeParam> back;
      ASSERT_EQ(pcl::io::loadPCDFile(path, back), 0);
      ASSERT_EQ(back.size(), cloud.size());
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        ASSERT_EQ(r->points[i], Xyz(back[i])) << i;
        ASSERT_LE((r->points[i] - Xyz(cloud[i])).norm(), 1e-7 * Xyz(cloud[i]).norm()) << i;
      }
    } else {
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        ASSERT_EQ(r->points[i], Xyz(cloud[i])) << i;
      }
    }
  }
}

TYPED_TEST(PclRoundTripTest, AsciiWithShortDecimalsIsExact) {
  TempDir dir;
  pcl::PointCloud<TypeParam> cloud = RandomCloud<TypeParam>(500, 5);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    cloud[i].x = static_cast<float>(i % 100) / 64;  // at most 8 significant digits
    cloud[i].y = -static_cast<float>(i % 37) / 64;
    cloud[i].z = static_cast<float>(i) / 8;
  }
  const std::string path = dir.File("short.pcd");
  Save(path, cloud, Writer::kAscii);
  Result<PointPatch> r = ReadScan(path);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) ASSERT_EQ(r->points[i], Xyz(cloud[i])) << i;
}

TYPED_TEST(PclRoundTripTest, OrganizedCloudKeepsGrid) {
  TempDir dir;
  pcl::PointCloud<TypeParam> cloud = RandomCloud<TypeParam>(40 * 30, 23);
  cloud.width = 40;
  cloud.height = 30;
  for (Writer w : {Writer::kBinary, Writer::kCompressed}) {
    SCOPED_TRACE(WriterName(w));
    const std::string path = dir.File(std::string("grid_") + WriterName(w) + ".pcd");
    Save(path, cloud, w);
    Result<PointPatch> r = ReadScan(path);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    EXPECT_EQ(r->width, 40u);
    EXPECT_EQ(r->height, 30u);
    ASSERT_TRUE(r->organized());
    // Point (col 7, row 11).
    EXPECT_EQ(r->points[11 * 40 + 7], Xyz(cloud.at(7, 11)));
    for (std::size_t i = 0; i < cloud.size(); ++i) ASSERT_EQ(r->points[i], Xyz(cloud[i])) << i;
  }
}

TYPED_TEST(PclRoundTripTest, OrganizedCloudWithNaNs) {
  TempDir dir;
  pcl::PointCloud<TypeParam> cloud = RandomCloud<TypeParam>(32 * 24, 29);
  cloud.width = 32;
  cloud.height = 24;
  cloud.is_dense = false;
  std::vector<Eigen::Vector3d> finite;
  std::size_t first_nan = cloud.size();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    // Missing measurements: a few isolated points and the whole of row 5.
    if (i % 13 == 3 || i / 32 == 5) {
      cloud[i].x = cloud[i].y = cloud[i].z = std::numeric_limits<float>::quiet_NaN();
      first_nan = std::min(first_nan, i);
    } else {
      finite.push_back(Xyz(cloud[i]));
    }
  }
  ASSERT_EQ(first_nan, 3u);
  for (Writer w : kWriters) {
    SCOPED_TRACE(WriterName(w));
    const std::string path = dir.File(std::string("nan_") + WriterName(w) + ".pcd");
    Save(path, cloud, w);

    Result<PointPatch> r = ReadScan(path);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_THAT(r.status().message(), HasSubstr(path));
    EXPECT_THAT(r.status().message(), HasSubstr("point 3 has a non-finite coordinate"));

    ScanReadOptions options;
    options.drop_non_finite = true;
    r = ReadScan(path, options);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    EXPECT_EQ(r->width, 0u);
    EXPECT_EQ(r->height, 0u);
    ASSERT_EQ(r->size(), finite.size());
    if (w != Writer::kAscii) {
      for (std::size_t i = 0; i < finite.size(); ++i) ASSERT_EQ(r->points[i], finite[i]) << i;
    }
  }
}

TYPED_TEST(PclRoundTripTest, UnitsApplyToPclFiles) {
  TempDir dir;
  const pcl::PointCloud<TypeParam> cloud = RandomCloud<TypeParam>(100, 31);
  const std::string path = dir.File("mm.pcd");
  Save(path, cloud, Writer::kCompressed);
  ScanReadOptions options;
  options.units = LengthUnit::kMillimetre;
  Result<PointPatch> r = ReadScan(path, options);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ASSERT_EQ(r->points[i], Xyz(cloud[i]) * 1e-3) << i;
  }
}

TEST(PclRoundTripTest, EmptyCloud) {
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (Writer w : kWriters) {
    SCOPED_TRACE(WriterName(w));
    const std::string path = dir.File(std::string("empty_") + WriterName(w) + ".pcd");
    Save(path, cloud, w);
    Result<PointPatch> r = ReadScan(path);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    EXPECT_TRUE(r->empty());
  }
}

TEST(PclRoundTripTest, LargeCompressedCloud) {
  TempDir dir;
  // Smooth wall: compresses well, so long back-references occur.
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.width = 500;
  cloud.height = 400;
  cloud.resize(500 * 400);
  for (std::uint32_t row = 0; row < 400; ++row) {
    for (std::uint32_t col = 0; col < 500; ++col) {
      pcl::PointXYZ& p = cloud.at(col, row);
      p.x = col * 1e-4f;
      p.y = row * 1e-4f;
      p.z = 0.25f + ((col / 50) % 2) * 1e-5f;
    }
  }
  const std::string path = dir.File("large.pcd");
  Save(path, cloud, Writer::kCompressed);
  Result<PointPatch> r = ReadScan(path);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) ASSERT_EQ(r->points[i], Xyz(cloud[i])) << i;
}

TEST(PclRoundTripTest, TruncatedPclFilesAreDataLoss) {
  TempDir dir;
  const pcl::PointCloud<pcl::PointXYZRGB> cloud = RandomCloud<pcl::PointXYZRGB>(300, 41);
  for (Writer w : {Writer::kBinary, Writer::kCompressed}) {
    SCOPED_TRACE(WriterName(w));
    const std::string path = dir.File("full.pcd");
    Save(path, cloud, w);
    const std::uintmax_t size = std::filesystem::file_size(path);
    for (std::uintmax_t cut : {size - 1, size - 100, size / 2}) {
      std::filesystem::copy_file(path, dir.File("cut.pcd"),
                                 std::filesystem::copy_options::overwrite_existing);
      std::filesystem::resize_file(dir.File("cut.pcd"), cut);
      Result<PointPatch> r = ReadScan(dir.File("cut.pcd"));
      ASSERT_FALSE(r.ok()) << cut;
      EXPECT_EQ(r.status().code(), StatusCode::kDataLoss) << r.status().ToString();
      EXPECT_THAT(r.status().message(), HasSubstr("cut.pcd"));
    }
  }
}

TEST(PclLzfTest, DecodesWhatPclEncodes) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 50; ++trial) {
    std::string data;
    const std::size_t n = 1 + rng() % 100000;
    while (data.size() < n) {
      if (rng() % 2) {
        data.append(1 + rng() % 500, static_cast<char>(rng() % 4));
      } else {
        for (int k = 0; k < 50; ++k) data.push_back(static_cast<char>(rng()));
      }
    }
    data.resize(n);
    std::vector<char> packed(n * 2 + 64);
    const unsigned packed_size = pcl::lzfCompress(
        data.data(), static_cast<unsigned>(n), packed.data(), static_cast<unsigned>(packed.size()));
    ASSERT_GT(packed_size, 0u);
    std::vector<char> out(n);
    const Status st = LzfDecompress(std::string_view(packed.data(), packed_size), out);
    ASSERT_TRUE(st.ok()) << st.ToString();
    ASSERT_EQ(std::string(out.begin(), out.end()), data);
  }
}

}  // namespace
}  // namespace clawplan
