// PlannerClient::PlanGrasp against a real grasp_server on loopback: the
// answer equals PlanClawPoses in-process, and the call retries exactly as
// Analyze does (UNAVAILABLE up to max_attempts, INVALID_ARGUMENT never).
#include <chrono>

#include <gtest/gtest.h>

#include "api/plan_codec.h"
#include "api/request_codec.h"
#include "clawplan/claw/pose_planner.h"
#include "clawplan/client/planner_client.h"
#include "clawplan/units.h"
#include "core/claw/claw_test_walls.h"
#include "support/server_process.h"
#include "unused_loopback_address.h"

namespace clawplan::client {
namespace {

using clawplan::test_support::ServerProcess;
using clawplan::test_support::UnusedLoopbackAddress;
using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

PosePlannerOptions SmallSearch() {
  PosePlannerOptions o;
  o.position_step_m = 4e-6;
  o.nms_min_distance_m = 20e-6;
  o.top_k = 3;
  o.num_threads = 2;
  return o;
}

grasp::v1::PlanGraspRequest PlanRequestFor(const PointPatch& wall) {
  AnalysisOptions analysis;
  analysis.compute_roughness = false;
  grasp::v1::PlanGraspRequest r;
  *r.mutable_analysis() = api::EncodeAnalyzeRequest(wall, analysis, grasp::v1::ResultDetail());
  *r.mutable_claw() = api::EncodeClawModel(claw_test_walls::SmallClaw());
  *r.mutable_search() = api::EncodePoseSearch(SmallSearch());
  return r;
}

ClientOptions OptionsFor(const std::string& address) {
  ClientOptions o;
  o.address = address;
  o.deadline = std::chrono::seconds(60);
  o.initial_backoff = milliseconds(20);
  o.max_backoff = milliseconds(200);
  return o;
}

std::unique_ptr<PlannerClient> MustConnect(const ClientOptions& o) {
  auto c = PlannerClient::Connect(o);
  EXPECT_TRUE(c.ok()) << c.status().ToString();
  return c.ok() ? std::move(c).value() : nullptr;
}

TEST(PlanGraspClientTest, TwoBandWallEqualsInProcessPlanner) {
  ServerProcess server(GRASP_SERVER, {"--workers", "1", "--threads-per-request", "2"});
  ASSERT_TRUE(server.ok()) << server.error();
  auto client = MustConnect(OptionsFor(server.address()));
  ASSERT_NE(client, nullptr);
  const PointPatch wall = claw_test_walls::TwoBandWall(72, 58e-6, -58e-6);
  Result<PosePlan> local = PlanClawPoses(wall.points, claw_test_walls::SmallClaw(), SmallSearch());
  ASSERT_TRUE(local.ok()) << local.status().ToString();
  ASSERT_FALSE(local->poses.empty());

  Result<grasp::v1::PlanGraspResponse> r = client->PlanGrasp(PlanRequestFor(wall));
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(static_cast<std::size_t>(r->poses_size()), local->poses.size());
  for (std::size_t i = 0; i < local->poses.size(); ++i) {
    const grasp::v1::ClawPose& p = r->poses(static_cast<int>(i));
    EXPECT_EQ(p.x_m(), local->poses[i].x_m) << i;
    EXPECT_EQ(p.y_m(), local->poses[i].y_m) << i;
    EXPECT_EQ(DegToRad(p.yaw_deg()), local->poses[i].yaw_rad) << i;
    EXPECT_EQ(p.feasible(), local->poses[i].feasible) << i;
    EXPECT_EQ(p.caught_hooks(), static_cast<std::uint32_t>(local->poses[i].caught_hooks)) << i;
  }
  EXPECT_TRUE(r->no_pose_reason().empty());
  EXPECT_EQ(client->stats().attempts, 1u);
}

TEST(PlanGraspClientTest, UnreachableServerIsRetriedUpToMaxAttempts) {
  ClientOptions o = OptionsFor(UnusedLoopbackAddress());
  o.max_attempts = 4;
  o.initial_backoff = milliseconds(50);
  o.max_backoff = milliseconds(400);
  o.jitter = 0;
  o.deadline = std::chrono::seconds(5);
  auto client = MustConnect(o);
  ASSERT_NE(client, nullptr);
  const auto start = Clock::now();
  auto r = client->PlanGrasp(PlanRequestFor(claw_test_walls::TwoBandWall(20, 10e-6, -10e-6)));
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kUnavailable) << r.status().ToString();
  const ClientStats s = client->stats();
  EXPECT_EQ(s.calls, 1u);
  EXPECT_EQ(s.attempts, 4u);
  EXPECT_EQ(s.retries_unavailable, 3u);
  EXPECT_GE(seconds, 0.35);  // backoffs 50 + 100 + 200 ms
  EXPECT_LT(seconds, 5.0);
}

TEST(PlanGraspClientTest, InvalidClawIsNotRetriedAndNamesTheField) {
  ServerProcess server(GRASP_SERVER, {"--workers", "1"});
  ASSERT_TRUE(server.ok()) << server.error();
  ClientOptions o = OptionsFor(server.address());
  o.max_attempts = 10;
  o.initial_backoff = milliseconds(1000);  // a retry would show in the time
  auto client = MustConnect(o);
  ASSERT_NE(client, nullptr);
  grasp::v1::PlanGraspRequest request =
      PlanRequestFor(claw_test_walls::TwoBandWall(20, 10e-6, -10e-6));
  request.mutable_claw()->set_stroke_m(0);
  const auto start = Clock::now();
  auto r = client->PlanGrasp(request);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("claw.stroke_m"), std::string::npos) << r.status().message();
  EXPECT_EQ(client->stats().attempts, 1u);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 0.9);
}

TEST(PlanGraspClientTest, OversizedRequestFailsAtOnceWithoutACall) {
  ClientOptions o = OptionsFor(UnusedLoopbackAddress());
  o.max_message_bytes = 1024;
  auto client = MustConnect(o);
  ASSERT_NE(client, nullptr);
  auto r = client->PlanGrasp(PlanRequestFor(claw_test_walls::TwoBandWall(20, 10e-6, -10e-6)));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kResourceExhausted);
  EXPECT_EQ(client->stats().attempts, 0u);
}

}  // namespace
}  // namespace clawplan::client
