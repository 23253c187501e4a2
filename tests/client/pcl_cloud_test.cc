// The header-only PCL adapter (clawplan/client/pcl_cloud.h): PCL clouds
// (PointXYZ organized with NaN holes, PointXYZI unorganized) to requests,
// checked field by field, then through a real grasp_server, the answer
// mapped back to pcl::PointIndices that index the original cloud and hit
// the finite points the plain request (finite points alone) calls
// graspable. The only test file that includes PCL headers with the adapter.
#include "clawplan/client/pcl_cloud.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <pcl/point_types.h>

#include "api/request_codec.h"
#include "clawplan/client/planner_client.h"
#include "support/server_process.h"
#include "support/wall_requests.h"

namespace clawplan::client {
namespace {

using test_support::ServerProcess;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// A 36 x 28 rough wall (4 µm grid) as a depth camera's organized cloud:
// absolute coordinates near the sensor at (0.3, -0.1, 0.5) m, a block
// and a stripe of NaN, is_dense false.
pcl::PointCloud<pcl::PointXYZ> OrganizedWithHoles() {
  const PointPatch wall = test_support::RoughWall(36, 28, 17);
  pcl::PointCloud<pcl::PointXYZ> cloud(36, 28);
  cloud.sensor_origin_ = Eigen::Vector4f(0.3f, -0.1f, 0.5f, 0.0f);
  cloud.header.frame_id = "camera_depth_optical_frame";
  for (std::size_t i = 0; i < wall.size(); ++i) {
    const Eigen::Vector3d p = wall.origin + wall.points[i] + Eigen::Vector3d(0.3, -0.1, 0.5);
    cloud.points[i] = pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                    static_cast<float>(p.z()));
  }
  for (std::size_t row = 4; row < 9; ++row) {
    for (std::size_t col = 20; col < 26; ++col) {
      cloud.at(static_cast<int>(col), static_cast<int>(row)) = pcl::PointXYZ(kNaN, kNaN, kNaN);
    }
  }
  for (std::size_t col = 0; col < 36; col += 5) {
    cloud.at(static_cast<int>(col), 15).x = kNaN;
  }
  cloud.is_dense = false;
  return cloud;
}

// The plain request a client that drops the NaN itself would send: the
// finite points alone, as doubles relative to the same origin; `kept`
// gets their indices in `cloud`.
template <typename PointT>
grasp::v1::AnalyzeRequest FiniteOnlyRequest(const pcl::PointCloud<PointT>& cloud,
                                            std::vector<std::uint32_t>* kept) {
  grasp::v1::AnalyzeRequest request;
  grasp::v1::PointCloud* out = request.mutable_cloud();
  const Eigen::Vector3d o = cloud.sensor_origin_.template head<3>().template cast<double>();
  out->mutable_origin_m()->set_x(o.x());
  out->mutable_origin_m()->set_y(o.y());
  out->mutable_origin_m()->set_z(o.z());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const PointT& p = cloud.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    out->add_xyz_f64(double{p.x} - o.x());
    out->add_xyz_f64(double{p.y} - o.y());
    out->add_xyz_f64(double{p.z} - o.z());
    kept->push_back(static_cast<std::uint32_t>(i));
  }
  return request;
}

void SetParameters(grasp::v1::AnalyzeRequest& request) {
  for (const Eigen::Vector3d& d : ClawDragDirections()) {
    grasp::v1::Vec3* v = request.mutable_discriminator()->add_drag_directions();
    v->set_x(d.x());
    v->set_y(d.y());
    v->set_z(d.z());
  }
  request.mutable_roughness()->set_disable(true);
}

TEST(PclCloud, OrganizedCloudWithHolesBecomesTheRequest) {
  const pcl::PointCloud<pcl::PointXYZ> cloud = OrganizedWithHoles();
  const grasp::v1::AnalyzeRequest request = ToAnalyzeRequest(cloud);
  const grasp::v1::PointCloud& c = request.cloud();
  EXPECT_TRUE(c.drop_non_finite());  // is_dense false
  EXPECT_EQ(c.width(), 36u);
  EXPECT_EQ(c.height(), 28u);
  EXPECT_EQ(c.frame().frame_id(), "camera_depth_optical_frame");
  EXPECT_EQ(c.frame().kind(), grasp::v1::FRAME_KIND_SENSOR);
  EXPECT_EQ(c.origin_m().x(), double{0.3f});
  EXPECT_EQ(c.origin_m().y(), double{-0.1f});
  EXPECT_EQ(c.origin_m().z(), double{0.5f});
  EXPECT_EQ(c.xyz_size(), 0);
  ASSERT_EQ(c.xyz_f64_size(), static_cast<int>(3 * cloud.size()));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const pcl::PointXYZ& p = cloud.points[i];
    const double x = c.xyz_f64(static_cast<int>(3 * i));
    if (!std::isfinite(p.x)) {
      EXPECT_TRUE(std::isnan(x));
      continue;
    }
    // Exact: the absolute coordinate is PCL's float.
    EXPECT_EQ(c.origin_m().x() + x, double{p.x}) << i;
    EXPECT_EQ(c.origin_m().z() + c.xyz_f64(static_cast<int>(3 * i + 2)), double{p.z}) << i;
  }

  PclCloudOptions floats;
  floats.use_float = true;
  floats.drop_non_finite = false;
  floats.frame_kind = grasp::v1::FRAME_KIND_WALL;
  const grasp::v1::PointCloud f = ToPointCloudMessage(cloud, floats);
  EXPECT_FALSE(f.drop_non_finite());
  EXPECT_EQ(f.frame().kind(), grasp::v1::FRAME_KIND_WALL);
  EXPECT_EQ(f.xyz_f64_size(), 0);
  EXPECT_EQ(f.xyz_size(), static_cast<int>(3 * cloud.size()));
}

TEST(PclCloud, UnorganizedDenseCloudWithIntensity) {
  pcl::PointCloud<pcl::PointXYZI> cloud;
  for (int i = 0; i < 5; ++i) {
    pcl::PointXYZI p;
    p.x = 0.001f * i;
    p.y = 0.002f;
    p.z = 0.01f;
    p.intensity = 7.0f;
    cloud.push_back(p);
  }
  ASSERT_TRUE(cloud.is_dense);
  ASSERT_FALSE(cloud.isOrganized());
  const grasp::v1::PointCloud c = ToPointCloudMessage(cloud);
  EXPECT_FALSE(c.drop_non_finite());
  EXPECT_EQ(c.width(), 0u);
  EXPECT_EQ(c.height(), 0u);
  EXPECT_EQ(c.frame().frame_id(), "");
  ASSERT_EQ(c.xyz_f64_size(), 15);
  EXPECT_EQ(c.xyz_f64(3), double{0.001f});
}

// Through the server: the answer's indices, as pcl::PointIndices, are the
// graspable points of the finite points sent alone, in the cloud's numbering.
template <typename PointT>
void ExpectAnswerIndexesTheCloud(PlannerClient& client, const pcl::PointCloud<PointT>& cloud,
                                 const PclCloudOptions& options) {
  grasp::v1::AnalyzeRequest request = ToAnalyzeRequest(cloud, options);
  SetParameters(request);
  auto answer = client.Analyze(request);
  ASSERT_TRUE(answer.ok()) << answer.status().ToString();

  std::vector<std::uint32_t> kept;
  grasp::v1::AnalyzeRequest plain = FiniteOnlyRequest(cloud, &kept);
  SetParameters(plain);
  auto reference = client.Analyze(plain);
  ASSERT_TRUE(reference.ok()) << reference.status().ToString();
  EXPECT_EQ(answer->dropped_non_finite_points(), cloud.size() - kept.size());

  Result<std::vector<pcl::PointIndices>> indices = GraspablePointIndices(*answer, cloud);
  ASSERT_TRUE(indices.ok()) << indices.status().ToString();
  ASSERT_EQ(indices->size(), 4u);
  std::size_t graspable = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const pcl::PointIndices& pi = (*indices)[k];
    EXPECT_EQ(pi.header.frame_id, cloud.header.frame_id);
    pcl::Indices expected;
    for (std::uint32_t i : reference->directions(static_cast<int>(k)).graspable_point_indices()) {
      expected.push_back(static_cast<pcl::index_t>(kept[i]));
    }
    EXPECT_EQ(pi.indices, expected) << "direction " << k;
    for (pcl::index_t i : pi.indices) {
      const PointT& p = cloud.points[static_cast<std::size_t>(i)];
      EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << i;
    }
    graspable += pi.indices.size();
  }
  EXPECT_GT(graspable, 0u);
}

TEST(PclCloud, AnswersIndexTheOriginalCloudThroughARealServer) {
  ServerProcess server(GRASP_SERVER, {"--workers", "1"});
  ASSERT_TRUE(server.ok()) << server.error();
  ClientOptions o;
  o.address = server.address();
  o.deadline = std::chrono::seconds(60);
  auto client = PlannerClient::Connect(o);
  ASSERT_TRUE(client.ok()) << client.status().ToString();

  const pcl::PointCloud<pcl::PointXYZ> organized = OrganizedWithHoles();
  ExpectAnswerIndexesTheCloud(**client, organized, PclCloudOptions());

  // PointXYZI, unorganized, a few NaN, is_dense left true: asked explicitly.
  pcl::PointCloud<pcl::PointXYZI> scattered;
  for (std::size_t i = 0; i < organized.size(); ++i) {
    pcl::PointXYZI p;
    p.x = organized.points[i].x;
    p.y = organized.points[i].y;
    p.z = organized.points[i].z;
    p.intensity = static_cast<float>(i);
    scattered.push_back(p);
  }
  scattered.header.frame_id = "lidar";
  scattered.sensor_origin_ = organized.sensor_origin_;
  ASSERT_TRUE(scattered.is_dense);
  PclCloudOptions drop;
  drop.drop_non_finite = true;
  ExpectAnswerIndexesTheCloud(**client, scattered, drop);

  // Without dropping the server names the first NaN point.
  grasp::v1::AnalyzeRequest strict = ToAnalyzeRequest(scattered);
  auto refused = (*client)->Analyze(strict);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(refused.status().message().find("has a non-finite coordinate"), std::string::npos);

  // A resampled answer does not index the cloud: refused by the adapter.
  grasp::v1::AnalyzeRequest cropped = ToAnalyzeRequest(organized);
  SetParameters(cropped);
  cropped.mutable_resample()->set_spacing_m(8e-6);
  auto cropped_answer = (*client)->Analyze(cropped);
  ASSERT_TRUE(cropped_answer.ok()) << cropped_answer.status().ToString();
  EXPECT_FALSE(GraspablePointIndices(*cropped_answer, organized).ok());
}

}  // namespace
}  // namespace clawplan::client
