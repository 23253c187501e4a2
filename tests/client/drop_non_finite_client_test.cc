// PointCloud.drop_non_finite through a real grasp_server on 127.0.0.1:
// an organized cloud with NaN holes (what a depth camera gives) answers, by
// Analyze, by a chunked StreamAnalyze and by PlanGrasp, the graspable points
// of its finite points sent alone, numbered as the points were sent; and
// without the option it is refused naming the first bad point.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "api/plan_codec.h"
#include "api/request_codec.h"
#include "clawplan/client/analyze_stream.h"
#include "clawplan/client/planner_client.h"
#include "clawplan/finite_points.h"
#include "clawplan/pipeline/analysis.h"
#include "core/claw/claw_test_walls.h"
#include "support/server_process.h"
#include "support/wall_requests.h"

namespace clawplan::client {
namespace {

using grasp::v1::AnalyzeRequest;
using grasp::v1::AnalyzeResponse;
using test_support::ServerProcess;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::unique_ptr<PlannerClient> Connect(const std::string& address) {
  ClientOptions o;
  o.address = address;
  o.deadline = std::chrono::seconds(60);
  auto c = PlannerClient::Connect(o);
  EXPECT_TRUE(c.ok()) << c.status().ToString();
  return c.ok() ? std::move(c).value() : nullptr;
}

struct HoleyWall {
  PointPatch with_holes;            // organized, NaN holes
  PointPatch finite;                // the finite points alone, in order
  std::vector<std::uint32_t> kept;  // index in with_holes of finite[i]
};

// A 40 x 30 rough wall (4 µm grid) with a missing block and scattered
// missing points, as a depth camera leaves them.
HoleyWall MakeHoleyWall() {
  HoleyWall w;
  w.with_holes = test_support::RoughWall(40, 30, 21);
  for (std::size_t row = 10; row < 14; ++row) {
    for (std::size_t col = 5; col < 12; ++col) {
      w.with_holes.points[row * 40 + col] = Eigen::Vector3d::Constant(kNaN);
    }
  }
  for (std::size_t i = 3; i < w.with_holes.size(); i += 37) {
    w.with_holes.points[i] = Eigen::Vector3d::Constant(kNaN);
  }
  w.finite.origin = w.with_holes.origin;
  for (std::size_t i = 0; i < w.with_holes.size(); ++i) {
    if (!w.with_holes.points[i].allFinite()) continue;
    w.finite.points.push_back(w.with_holes.points[i]);
    w.kept.push_back(static_cast<std::uint32_t>(i));
  }
  return w;
}

std::vector<std::uint32_t> Indices(const grasp::v1::DirectionResult& d) {
  return {d.graspable_point_indices().begin(), d.graspable_point_indices().end()};
}

// Every direction of `holes` equals `alone`'s mapped through `kept`.
void ExpectMappedEqual(const AnalyzeResponse& holes, const AnalyzeResponse& alone,
                       const std::vector<std::uint32_t>& kept) {
  ASSERT_EQ(holes.directions_size(), alone.directions_size());
  std::size_t graspable = 0;
  for (int k = 0; k < holes.directions_size(); ++k) {
    std::vector<std::uint32_t> mapped;
    for (std::uint32_t i : Indices(alone.directions(k))) mapped.push_back(kept[i]);
    EXPECT_EQ(Indices(holes.directions(k)), mapped) << "direction " << k;
    std::vector<std::uint32_t> triangles;
    for (std::uint32_t i : alone.directions(k).graspable_triangles()) triangles.push_back(kept[i]);
    EXPECT_EQ(std::vector<std::uint32_t>(holes.directions(k).graspable_triangles().begin(),
                                         holes.directions(k).graspable_triangles().end()),
              triangles)
        << "direction " << k;
    graspable += mapped.size();
  }
  EXPECT_GT(graspable, 0u);
}

TEST(DropNonFiniteService, HolesAnswerTheFiniteSubsetInTheNumberingSent) {
  ServerProcess server(GRASP_SERVER, {"--workers", "1"});
  ASSERT_TRUE(server.ok()) << server.error();
  auto client = Connect(server.address());
  ASSERT_NE(client, nullptr);
  const HoleyWall wall = MakeHoleyWall();
  const std::size_t dropped = wall.with_holes.size() - wall.finite.size();

  AnalysisOptions options;
  options.discriminator.drag_directions = ClawDragDirections();
  grasp::v1::ResultDetail detail;
  detail.set_triangles(true);
  auto alone = client->Analyze(api::EncodeAnalyzeRequest(wall.finite, options, detail));
  ASSERT_TRUE(alone.ok()) << alone.status().ToString();

  // Without the option: refused, naming the first missing point (index 3).
  auto refused = client->Analyze(api::EncodeAnalyzeRequest(wall.with_holes, options, detail));
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(refused.status().message(), "cloud.xyz_f64: point 3 has a non-finite coordinate");

  options.drop_non_finite = true;
  const AnalyzeRequest request = api::EncodeAnalyzeRequest(wall.with_holes, options, detail);
  ASSERT_TRUE(request.cloud().drop_non_finite());
  auto holes = client->Analyze(request);
  ASSERT_TRUE(holes.ok()) << holes.status().ToString();
  EXPECT_EQ(holes->points_received(), wall.with_holes.size());
  EXPECT_EQ(holes->dropped_non_finite_points(), dropped);
  EXPECT_EQ(holes->points_analysed(), wall.finite.size());
  ExpectMappedEqual(*holes, *alone, wall.kept);

  // The same through a chunked stream (the option rides in chunk 0).
  StreamOptions so;
  so.chunk_points = 300;
  auto stream = client->OpenStream(so);
  ASSERT_TRUE(stream.ok()) << stream.status().ToString();
  ASSERT_TRUE((*stream)->Send(7, request).ok());
  EXPECT_GT((*stream)->chunks_sent(), 1u);
  auto result = (*stream)->Receive();
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  ASSERT_TRUE(PatchStatus(*result).ok()) << PatchStatus(*result).ToString();
  EXPECT_EQ(result->response().dropped_non_finite_points(), dropped);
  ExpectMappedEqual(result->response(), *alone, wall.kept);
  EXPECT_TRUE((*stream)->Finish().ok());

  // And the in-process path (what grasp_client --local runs) gives the same.
  Result<AnalysisReport> local = RunAnalysis(wall.with_holes, options);
  ASSERT_TRUE(local.ok()) << local.status().ToString();
  EXPECT_EQ(local->dropped_non_finite, dropped);
  for (int k = 0; k < holes->directions_size(); ++k) {
    std::vector<std::uint32_t> mapped;
    for (std::uint32_t i : local->discrimination.directions[k].graspable_points) {
      mapped.push_back(ToReceivedIndex(local->received_index, i));
    }
    EXPECT_EQ(Indices(holes->directions(k)), mapped);
  }
}

TEST(DropNonFiniteService, PlanGraspCatchTrianglesIndexThePointsSent) {
  ServerProcess server(GRASP_SERVER, {"--workers", "1"});
  ASSERT_TRUE(server.ok()) << server.error();
  auto client = Connect(server.address());
  ASSERT_NE(client, nullptr);
  // The scaled-down claw on a wall it catches on, with missing points.
  HoleyWall wall;
  wall.with_holes = claw_test_walls::TwoBandWall(72, 58e-6, -58e-6);
  for (std::size_t i = 5; i < wall.with_holes.size(); i += 53) {
    wall.with_holes.points[i] = Eigen::Vector3d::Constant(kNaN);
  }
  for (std::size_t i = 0; i < wall.with_holes.size(); ++i) {
    if (!wall.with_holes.points[i].allFinite()) continue;
    wall.finite.points.push_back(wall.with_holes.points[i]);
    wall.kept.push_back(static_cast<std::uint32_t>(i));
  }
  const ClawModel claw = claw_test_walls::SmallClaw();
  PosePlannerOptions search;
  search.position_step_m = 4e-6;
  search.nms_min_distance_m = 20e-6;
  search.top_k = 3;

  auto plan_for = [&](const PointPatch& patch, bool drop) {
    AnalysisOptions options;
    options.compute_roughness = false;
    options.drop_non_finite = drop;
    grasp::v1::PlanGraspRequest request;
    *request.mutable_analysis() = api::EncodeAnalyzeRequest(patch, options, {});
    *request.mutable_claw() = api::EncodeClawModel(claw);
    *request.mutable_search() = api::EncodePoseSearch(search);
    return client->PlanGrasp(request);
  };
  auto holes = plan_for(wall.with_holes, true);
  ASSERT_TRUE(holes.ok()) << holes.status().ToString();
  auto alone = plan_for(wall.finite, false);
  ASSERT_TRUE(alone.ok()) << alone.status().ToString();
  EXPECT_EQ(holes->analysis().dropped_non_finite_points(),
            wall.with_holes.size() - wall.finite.size());
  ASSERT_EQ(holes->poses_size(), alone->poses_size());
  std::size_t triangles = 0;
  for (int p = 0; p < holes->poses_size(); ++p) {
    ASSERT_EQ(holes->poses(p).claws_size(), alone->poses(p).claws_size());
    for (int c = 0; c < holes->poses(p).claws_size(); ++c) {
      const auto& h = holes->poses(p).claws(c).hooks();
      const auto& a = alone->poses(p).claws(c).hooks();
      ASSERT_EQ(h.size(), a.size());
      for (int k = 0; k < h.size(); ++k) {
        ASSERT_EQ(h[k].triangle_size(), a[k].triangle_size());
        for (int v = 0; v < h[k].triangle_size(); ++v) {
          EXPECT_EQ(h[k].triangle(v), wall.kept[a[k].triangle(v)]);
          EXPECT_TRUE(wall.with_holes.points[h[k].triangle(v)].allFinite());
          ++triangles;
        }
      }
    }
  }
  EXPECT_GT(triangles, 0u) << "no hook caught: the test claw does not fit the wall";
}

}  // namespace
}  // namespace clawplan::client
