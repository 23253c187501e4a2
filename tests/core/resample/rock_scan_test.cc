// The real rock-joint scan (deploy/sample/README.md): 8,599 scattered
// points in mm, about 21.7 x 27.6 mm, RMS height about 0.33 mm after plane
// removal, with a triangular corner of its bounding box missing.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "clawplan/frame/wall_frame.h"
#include "clawplan/resample/grid_resampler.h"
#include "clawplan/resample/scattered_interpolation.h"

namespace clawplan {
namespace {

constexpr const char* kFile = "rock_fracture_izok.xyz";

// Tiny local "x y z" reader (the project's reader lives elsewhere): '#'
// lines are comments; coordinates are scaled by `scale`.
bool ReadXyz(const std::string& path, double scale, PointPatch* out) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    double x, y, z;
    if (!(ls >> x >> y >> z)) {
      ADD_FAILURE() << path << ": bad line \"" << line << "\"";
      return false;
    }
    out->points.emplace_back(scale * x, scale * y, scale * z);
  }
  out->source = path;
  return true;
}

const PointPatch& RockScan() {
  static const PointPatch* scan = [] {
    auto* p = new PointPatch;
    for (const std::string dir : {CLAWPLAN_SAMPLE_DIR}) {
      p->points.clear();
      if (ReadXyz(dir + "/" + kFile, 1e-3, p)) break;  // mm -> m
    }
    return p;
  }();
  return *scan;
}

// RMS of z after removing the least-squares plane z = a + b x + c y (the
// roughness convention: vertical residuals).
double RmsAfterPlaneRemoval(const PointPatch& p) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& q : p.points) mean += q;
  mean /= static_cast<double>(p.size());
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (const auto& q : p.points) {
    const Eigen::Vector3d b(1.0, q.x() - mean.x(), q.y() - mean.y());
    ata += b * b.transpose();
    atb += b * (q.z() - mean.z());
  }
  const Eigen::Vector3d c = ata.ldlt().solve(atb);
  double sum = 0.0;
  for (const auto& q : p.points) {
    const double r =
        q.z() - mean.z() - c[0] - c[1] * (q.x() - mean.x()) - c[2] * (q.y() - mean.y());
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(p.size()));
}

class RockScanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(RockScan().size(), 8599u)
        << kFile << " not found (or incomplete) in " << CLAWPLAN_SAMPLE_DIR;
  }
};

TEST_F(RockScanTest, MatchesTheReadme) {
  const Rect b = XYBounds(RockScan());
  EXPECT_NEAR(b.width(), 21.7e-3, 0.1e-3);
  EXPECT_NEAR(b.height(), 27.6e-3, 0.1e-3);
  const double rms = RmsAfterPlaneRemoval(RockScan());
  EXPECT_NEAR(rms, 0.33e-3, 0.03e-3);
  std::printf("rock scan: RMS after plane removal %.4f mm\n", rms * 1e3);
}

TEST_F(RockScanTest, WallFrameFacesPlusZ) {
  Result<WallFrame> frame = EstimateWallFrame(RockScan());
  ASSERT_TRUE(frame.ok()) << frame.status().ToString();
  EXPECT_GT(frame->z_axis().z(), 0.99);
  EXPECT_GT(frame->y_axis().y(), 0.99);
  // Orthogonal and vertical residuals agree for a nearly level scan.
  EXPECT_NEAR(frame->rms_residual_m, RmsAfterPlaneRemoval(RockScan()), 0.02e-3);
}

TEST_F(RockScanTest, ResampledTo0p2mmKeepsTheRms) {
  ResampleOptions opt;
  opt.spacing_m = 0.2e-3;
  ResampleReport rep;
  Result<PointPatch> out = Resample(RockScan(), opt, &rep);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(rep.method, ResampleMethod::kScattered);
  EXPECT_FALSE(rep.not_a_grid_reason.empty());
  EXPECT_EQ(rep.grid_width, 109u);   // floor(21.716 / 0.2) + 1
  EXPECT_EQ(rep.grid_height, 139u);  // floor(27.609 / 0.2) + 1
  // The missing corner of the bounding box is holes; the rest is kept.
  EXPECT_GT(rep.holes, 500u);
  EXPECT_EQ(rep.holes + out->size(), rep.grid_width * rep.grid_height);
  EXPECT_GT(rep.input_spacing_m, 0.1e-3);
  EXPECT_LT(rep.input_spacing_m, 0.3e-3);

  const double rms_in = RmsAfterPlaneRemoval(RockScan());
  const double rms_out = RmsAfterPlaneRemoval(*out);
  EXPECT_NEAR(rms_out, rms_in, 0.1 * rms_in);
  std::printf("0.2 mm: %zu x %zu grid, %zu holes, RMS %.4f mm (input %.4f)\n", rep.grid_width,
              rep.grid_height, rep.holes, rms_out * 1e3, rms_in * 1e3);
}

TEST_F(RockScanTest, FitStaysCloseToTheMeasuredPoints) {
  // The MLS surface smooths, but only at the scale of the point spacing:
  // at the input points it deviates by much less than the surface's RMS.
  Result<ScatteredInterpolator> interp = ScatteredInterpolator::Create(RockScan(), {});
  ASSERT_TRUE(interp.ok());
  double sum = 0.0;
  for (const auto& p : RockScan().points) {
    double z;
    ASSERT_TRUE(interp->Evaluate(p.x(), p.y(), &z));
    sum += (z - p.z()) * (z - p.z());
  }
  const double rms_dev = std::sqrt(sum / static_cast<double>(RockScan().size()));
  std::printf("MLS deviation at the input points: RMS %.4f mm\n", rms_dev * 1e3);
  EXPECT_LT(rms_dev, 0.1 * RmsAfterPlaneRemoval(RockScan()));
}

TEST_F(RockScanTest, CropInsideTheFootprintIsFullyOrganized) {
  const Rect b = XYBounds(RockScan());
  ResampleOptions opt;
  opt.spacing_m = 0.1e-3;
  // The upper right part of the scan is covered (the missing corner is at
  // the lower left).
  opt.crop = Rect{b.x_min + 8e-3, b.x_max - 1e-3, b.y_min + 12e-3, b.y_max - 1e-3};
  ResampleReport rep;
  Result<PointPatch> out = Resample(RockScan(), opt, &rep);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(rep.holes, 0u);
  EXPECT_TRUE(out->organized());
  EXPECT_EQ(out->width, rep.grid_width);
  EXPECT_EQ(out->height, rep.grid_height);
  EXPECT_EQ(rep.x0, opt.crop->x_min);
}

TEST_F(RockScanTest, WallFrameThenResample) {
  PointPatch scan = RockScan();
  Result<WallFrame> frame = EstimateWallFrame(scan);
  ASSERT_TRUE(frame.ok());
  ASSERT_TRUE(ApplyWallFrame(*frame, scan).ok());
  ResampleOptions opt;
  opt.spacing_m = 0.2e-3;
  Result<PointPatch> out = Resample(scan, opt);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_NEAR(RmsAfterPlaneRemoval(*out), frame->rms_residual_m, 0.1 * frame->rms_residual_m);
}

}  // namespace
}  // namespace clawplan
