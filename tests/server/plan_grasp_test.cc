// PlanGrasp and the plan option of Analyze / StreamAnalyze, end to end: the
// real grasp_server on a loopback port, called through the generated stub,
// compared with PlanClawPoses in-process on the same constructed walls
// (tests/core/claw/claw_test_walls.h), single-cloud and multi-scale (fine
// patches).
#include <chrono>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "api/plan_codec.h"
#include "api/request_codec.h"
#include "clawplan/claw/pose_planner.h"
#include "clawplan/pipeline/analysis.h"
#include "clawplan/pipeline/fine_patches.h"
#include "clawplan/synth/synthetic_wall.h"
#include "clawplan/units.h"
#include "core/claw/claw_test_walls.h"
#include "grpc_channels.h"
#include "support/server_process.h"

namespace clawplan::test_support {
namespace {

using grasp::v1::AnalyzeRequest;
using grasp::v1::AnalyzeResponse;
using grasp::v1::PlanGraspRequest;
using grasp::v1::PlanGraspResponse;
using std::chrono::seconds;
using claw_test_walls::SmallClaw;
using claw_test_walls::TwoBandWall;

constexpr double kUp = 58e-6, kDown = -58e-6;  // the two ledge faces

#define START_SERVER(var)                                                                     \
  ServerProcess var(CLAWPLAN_GRASP_SERVER, {"--workers", "1", "--threads-per-request", "2"}); \
  ASSERT_TRUE(var.ok()) << var.error()

// The search of the core's pose planner tests, with three yaws.
PosePlannerOptions SmallSearch() {
  PosePlannerOptions o;
  o.position_step_m = 4e-6;
  o.nms_min_distance_m = 20e-6;
  o.top_k = 3;
  o.num_threads = 2;
  o.yaw_min_rad = DegToRad(-10);
  o.yaw_max_rad = DegToRad(10);
  o.yaw_step_rad = DegToRad(10);
  return o;
}

PointPatch FlatWall() {
  PlaneWallOptions po;
  po.nx = po.ny = 72;
  return MakePlaneWall(po);
}

AnalyzeRequest AnalysisOf(const PointPatch& wall) {
  AnalysisOptions o;
  o.compute_roughness = false;
  return api::EncodeAnalyzeRequest(wall, o, grasp::v1::ResultDetail());
}

PlanGraspRequest PlanRequestFor(const PointPatch& wall, const ClawModel& claw = SmallClaw(),
                                const PosePlannerOptions& search = SmallSearch()) {
  PlanGraspRequest r;
  *r.mutable_analysis() = AnalysisOf(wall);
  *r.mutable_claw() = api::EncodeClawModel(claw);
  *r.mutable_search() = api::EncodePoseSearch(search);
  return r;
}

grpc::Status CallPlan(grasp::v1::GraspPlanner::Stub& stub, const PlanGraspRequest& request,
                      PlanGraspResponse* response) {
  grpc::ClientContext context;
  SetTimeout(context, seconds(120));
  return stub.PlanGrasp(&context, request, response);
}

// The remote poses are the in-process ones: same order, centres, yaw,
// catches and forces.
void ExpectSamePoses(const google::protobuf::RepeatedPtrField<grasp::v1::ClawPose>& remote,
                     const PosePlan& local) {
  ASSERT_EQ(static_cast<std::size_t>(remote.size()), local.poses.size());
  for (std::size_t i = 0; i < local.poses.size(); ++i) {
    const ClawPose& l = local.poses[i];
    const grasp::v1::ClawPose& r = remote[static_cast<int>(i)];
    EXPECT_EQ(r.x_m(), l.x_m) << i;
    EXPECT_EQ(r.y_m(), l.y_m) << i;
    EXPECT_EQ(DegToRad(r.yaw_deg()), l.yaw_rad) << i;
    EXPECT_EQ(r.column(), static_cast<std::uint32_t>(l.column)) << i;
    EXPECT_EQ(r.row(), static_cast<std::uint32_t>(l.row)) << i;
    EXPECT_EQ(r.yaw_index(), static_cast<std::uint32_t>(l.yaw_index)) << i;
    EXPECT_EQ(r.feasible(), l.feasible) << i;
    EXPECT_EQ(r.partial_coverage(), l.partial_coverage) << i;
    EXPECT_EQ(r.caught_hooks(), static_cast<std::uint32_t>(l.caught_hooks)) << i;
    EXPECT_EQ(r.claws_catching(), static_cast<std::uint32_t>(l.claws_catching)) << i;
    EXPECT_EQ(r.min_stroke_reserve_m(), l.min_stroke_reserve_m) << i;
    EXPECT_EQ(r.holding_force_n(), l.holding.holding_force_n) << i;
    EXPECT_EQ(r.max_acceleration_mps2(), l.holding.max_wall_acceleration_mps2) << i;
    EXPECT_EQ(r.infeasible_reason(), l.infeasible_reason) << i;
    ASSERT_EQ(r.claws_size(), kSecondaryClawCount);
    for (int c = 0; c < kSecondaryClawCount; ++c) {
      const SecondaryClawResult& lc = l.claws[static_cast<std::size_t>(c)];
      const grasp::v1::SecondaryClawPose& rc = r.claws(c);
      EXPECT_EQ(rc.claw(), SecondaryClawName(c));
      EXPECT_EQ(rc.caught_hooks(), static_cast<std::uint32_t>(lc.caught_hooks));
      ASSERT_EQ(static_cast<std::size_t>(rc.hooks_size()), lc.hooks.size());
      for (std::size_t h = 0; h < lc.hooks.size(); ++h) {
        const HookResult& lh = lc.hooks[h];
        const grasp::v1::HookCatch& rh = rc.hooks(static_cast<int>(h));
        EXPECT_EQ(rh.caught(), lh.contact.caught);
        EXPECT_EQ(rh.travel_m(), lh.contact.caught ? lh.contact.travel_m : 0.0);
        if (lh.contact.caught) {
          EXPECT_EQ(rh.catch_point_m().y(), lh.contact.contact_centre.y());
          EXPECT_NEAR(rh.theta_deg(), RadToDeg(lh.contact.theta_rad), 1e-12);
        }
      }
    }
  }
}

Result<PosePlan> LocalPlan(const PointPatch& wall) {
  return PlanClawPoses(wall.points, SmallClaw(), SmallSearch());
}

TEST(PlanGraspTest, TwoBandWallEqualsInProcessPlanner) {
  START_SERVER(server);
  auto stub = Stub(PlainChannel(server.address()));
  const PointPatch wall = TwoBandWall(72, kUp, kDown);
  Result<PosePlan> local = LocalPlan(wall);
  ASSERT_TRUE(local.ok()) << local.status().ToString();
  ASSERT_EQ(local->poses.size(), 3u) << local->summary.reason;

  PlanGraspResponse response;
  const grpc::Status status = CallPlan(*stub, PlanRequestFor(wall), &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ExpectSamePoses(response.poses(), *local);
  EXPECT_TRUE(response.no_pose_reason().empty()) << response.no_pose_reason();
  for (const grasp::v1::ClawPose& p : response.poses()) {
    EXPECT_TRUE(p.feasible());
    EXPECT_EQ(p.caught_hooks(), 6u);  // 3 upper + 3 lower
  }
  // The analysis came back too, and its contacts were the planner's.
  EXPECT_EQ(response.analysis().points_analysed(), wall.size());
  EXPECT_TRUE(response.analysis().poses().empty());  // the poses are top level
  const grasp::v1::PlanSummary& s = response.summary();
  EXPECT_TRUE(s.contacts_reused());
  EXPECT_EQ(s.contacts(), local->summary.contacts);
  EXPECT_EQ(s.contacts(), response.analysis().contact_count());
  EXPECT_EQ(s.poses_searched(), local->summary.poses_searched);
  EXPECT_EQ(s.feasible_poses(), local->summary.feasible_poses);
  EXPECT_EQ(s.yaws(), 3u);
  EXPECT_EQ(s.contacts_s(), 0.0);  // not found again
  EXPECT_NE(server.Logs().find("rpc=PlanGrasp"), std::string::npos) << server.Logs();
  EXPECT_NE(server.Logs().find("poses=3 feasible="), std::string::npos) << server.Logs();
}

TEST(PlanGraspTest, OtherTipRadiusFindsItsOwnContacts) {
  START_SERVER(server);
  auto stub = Stub(PlainChannel(server.address()));
  const PointPatch wall = TwoBandWall(72, kUp, kDown);
  PlanGraspRequest request = PlanRequestFor(wall);
  // The analysis with another radius: the planner cannot reuse its contacts.
  request.mutable_analysis()->mutable_discriminator()->set_hook_radius_m(12e-6);
  PlanGraspResponse response;
  const grpc::Status status = CallPlan(*stub, request, &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_FALSE(response.summary().contacts_reused());
  Result<PosePlan> local = LocalPlan(wall);
  ASSERT_TRUE(local.ok());
  ExpectSamePoses(response.poses(), *local);
}

TEST(PlanGraspTest, FlatWallIsOkWithNoPosesAndAReason) {
  START_SERVER(server);
  auto stub = Stub(PlainChannel(server.address()));
  PlanGraspResponse response;
  const grpc::Status status = CallPlan(*stub, PlanRequestFor(FlatWall()), &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_TRUE(response.poses().empty());
  EXPECT_NE(response.no_pose_reason().find("no graspable ground"), std::string::npos)
      << response.no_pose_reason();
  EXPECT_EQ(response.summary().feasible_poses(), 0u);
  EXPECT_GT(response.summary().poses_evaluated(), 0u);
}

TEST(PlanGraspTest, InvalidFieldsAreInvalidArgumentNamingTheField) {
  START_SERVER(server);
  auto stub = Stub(PlainChannel(server.address()));
  const PointPatch wall = TwoBandWall(20, 10e-6, -10e-6);
  auto expect_field = [&](const PlanGraspRequest& request, const std::string& field) {
    PlanGraspResponse response;
    const grpc::Status status = CallPlan(*stub, request, &response);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT)
        << field << ": " << status.error_message();
    EXPECT_EQ(status.error_message().rfind(field, 0), 0u)
        << "want " << field << ", got: " << status.error_message();
  };
  PlanGraspRequest r = PlanRequestFor(wall);
  r.mutable_claw()->set_stroke_m(0);
  expect_field(r, "claw.stroke_m");
  r = PlanRequestFor(wall);
  r.mutable_claw()->set_mass_kg(std::nan(""));
  expect_field(r, "claw.mass_kg");
  r = PlanRequestFor(wall);
  r.mutable_claw()->mutable_lower()->set_hook_count(0);
  expect_field(r, "claw.lower.hook_count");
  r = PlanRequestFor(wall);
  r.mutable_claw()->mutable_right()->mutable_drag_direction()->set_u(0);
  r.mutable_claw()->mutable_right()->mutable_drag_direction()->set_v(0);
  expect_field(r, "claw.right.drag_direction");
  r = PlanRequestFor(wall);
  r.mutable_claw()->set_theta_min_deg(90);
  expect_field(r, "claw.theta_min_deg");
  r = PlanRequestFor(wall);
  r.mutable_search()->set_top_k(0);
  expect_field(r, "search.top_k");
  r = PlanRequestFor(wall);
  r.mutable_search()->set_yaw_max_deg(-20);
  expect_field(r, "search.yaw_max_deg");
  r = PlanRequestFor(wall);
  r.mutable_search()->set_safety_factor(0.5);
  expect_field(r, "search.safety_factor");
  r = PlanRequestFor(wall);
  r.mutable_search()->mutable_centre_range()->set_x_min_m(1);
  expect_field(r, "search.centre_range.x_min_m");
  r = PlanRequestFor(wall);
  r.mutable_analysis()->mutable_cloud()->clear_xyz_f64();
  expect_field(r, "analysis.cloud");
  r = PlanRequestFor(wall);
  r.mutable_analysis()->mutable_plan()->set_top_k(1);
  expect_field(r, "analysis.plan");

  // The plan option of Analyze names plan.* and claw.*.
  auto expect_analyze_field = [&](const AnalyzeRequest& request, const std::string& field) {
    AnalyzeResponse response;
    grpc::ClientContext context;
    SetTimeout(context, seconds(60));
    const grpc::Status status = stub->Analyze(&context, request, &response);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message();
    EXPECT_EQ(status.error_message().rfind(field, 0), 0u)
        << "want " << field << ", got: " << status.error_message();
  };
  AnalyzeRequest a = AnalysisOf(wall);
  *a.mutable_claw() = api::EncodeClawModel(SmallClaw());
  expect_analyze_field(a, "claw: set plan");
  a = AnalysisOf(wall);
  a.mutable_plan()->set_position_step_m(-1);
  expect_analyze_field(a, "plan.position_step_m");
  a = AnalysisOf(wall);
  a.mutable_plan();
  a.mutable_claw()->set_driving_force_n(-1);
  expect_analyze_field(a, "claw.driving_force_n");
}

TEST(PlanGraspTest, AnalyzeAndStreamAnalyzeWithThePlanOptionReturnPosesPerPatch) {
  START_SERVER(server);
  auto stub = Stub(PlainChannel(server.address()));
  const PointPatch bands = TwoBandWall(72, kUp, kDown);
  const PointPatch flat = FlatWall();
  Result<PosePlan> local = LocalPlan(bands);
  ASSERT_TRUE(local.ok());
  auto with_plan = [](const PointPatch& wall) {
    AnalyzeRequest r = AnalysisOf(wall);
    *r.mutable_plan() = api::EncodePoseSearch(SmallSearch());
    *r.mutable_claw() = api::EncodeClawModel(SmallClaw());
    return r;
  };

  {  // Unary Analyze.
    AnalyzeResponse response;
    grpc::ClientContext context;
    SetTimeout(context, seconds(120));
    const grpc::Status status = stub->Analyze(&context, with_plan(bands), &response);
    ASSERT_TRUE(status.ok()) << status.error_message();
    ExpectSamePoses(response.poses(), *local);
    EXPECT_TRUE(response.plan_summary().contacts_reused());
  }
  {  // Without the option: no plan at all.
    AnalyzeResponse response;
    grpc::ClientContext context;
    SetTimeout(context, seconds(60));
    ASSERT_TRUE(stub->Analyze(&context, AnalysisOf(bands), &response).ok());
    EXPECT_TRUE(response.poses().empty());
    EXPECT_FALSE(response.has_plan_summary());
  }

  // Three patches: bands (chunked), flat, a bad claw; one answer each, in order.
  grpc::ClientContext context;
  SetTimeout(context, seconds(180));
  auto stream = stub->StreamAnalyze(&context);
  {
    AnalyzeRequest first = with_plan(bands);
    grasp::v1::PatchChunk c0;
    c0.set_sequence_id(7);
    c0.set_chunk_index(0);
    // Chunk 0: the request with the first half of the points.
    const auto& xyz = first.cloud().xyz_f64();
    const int half = (xyz.size() / 6) * 3;
    std::vector<double> rest(xyz.begin() + half, xyz.end());
    first.mutable_cloud()->mutable_xyz_f64()->Truncate(half);
    *c0.mutable_request() = first;
    ASSERT_TRUE(stream->Write(c0));
    grasp::v1::PatchChunk c1;
    c1.set_sequence_id(7);
    c1.set_chunk_index(1);
    c1.set_last(true);
    c1.mutable_xyz_f64()->Add(rest.begin(), rest.end());
    ASSERT_TRUE(stream->Write(c1));
  }
  {
    grasp::v1::PatchChunk c;
    c.set_sequence_id(8);
    c.set_last(true);
    *c.mutable_request() = with_plan(flat);
    ASSERT_TRUE(stream->Write(c));
  }
  {
    grasp::v1::PatchChunk c;
    c.set_sequence_id(9);
    c.set_last(true);
    *c.mutable_request() = with_plan(flat);
    c.mutable_request()->mutable_claw()->set_stroke_m(-1);
    ASSERT_TRUE(stream->Write(c));
  }
  stream->WritesDone();
  std::vector<grasp::v1::PatchResult> results;
  grasp::v1::PatchResult result;
  while (stream->Read(&result)) results.push_back(result);
  const grpc::Status end = stream->Finish();
  ASSERT_TRUE(end.ok()) << end.error_message();
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0].sequence_id(), 7u);
  EXPECT_EQ(results[0].status_code(), 0) << results[0].status_message();
  ExpectSamePoses(results[0].response().poses(), *local);
  EXPECT_TRUE(results[0].response().no_pose_reason().empty());
  EXPECT_EQ(results[1].sequence_id(), 8u);
  EXPECT_EQ(results[1].status_code(), 0) << results[1].status_message();
  EXPECT_TRUE(results[1].response().poses().empty());
  EXPECT_NE(results[1].response().no_pose_reason().find("no graspable ground"), std::string::npos);
  EXPECT_EQ(results[2].sequence_id(), 9u);
  EXPECT_EQ(results[2].status_code(), static_cast<int>(grpc::StatusCode::INVALID_ARGUMENT));
  EXPECT_EQ(results[2].status_message().rfind("claw.stroke_m", 0), 0u)
      << results[2].status_message();
}

// --- Multi-scale plans: AnalyzeRequest.fine_patches ---

// The scene of tests/core/claw/multiscale_planner_test.cc away from the
// origin: a flat 1 mm claw-scale grid at 24 µm and a 0.384 mm texture patch
// at 4 µm in its middle, each with its own origin.
struct MultiScaleWall {
  PointPatch coarse;
  std::vector<NamedFinePatch> patches;
};

MultiScaleWall TexturedWall() {
  MultiScaleWall w;
  w.coarse = claw_test_walls::FlatClawScale(43, 24e-6);
  w.coarse.origin = {0.25, 0.5, 0.0625};
  PointPatch fine = claw_test_walls::FineTexture(22);
  const Eigen::Vector3d shift(1.0 / 1024, -1.0 / 1024, 0);
  fine.origin = w.coarse.origin + shift;
  for (Eigen::Vector3d& p : fine.points) p -= shift;
  w.patches.push_back({"texture", std::move(fine)});
  return w;
}

ClawModel MultiScaleClaw() {
  ClawModel claw = SmallClaw();
  claw.stroke_m = 60e-6;
  return claw;
}

PosePlannerOptions MultiScaleSearch() {
  PosePlannerOptions o;
  o.num_threads = 2;
  o.top_k = 12;
  o.return_infeasible = true;
  o.nms_min_distance_m = kNoMinimumSeparation;
  return o;
}

AnalysisOptions MultiScaleAnalysis() {
  AnalysisOptions o;
  o.compute_roughness = false;
  return o;
}

PlanGraspRequest MultiScaleRequest(const MultiScaleWall& w) {
  PlanGraspRequest r;
  *r.mutable_analysis() =
      api::EncodeAnalyzeRequest(w.coarse, MultiScaleAnalysis(), grasp::v1::ResultDetail());
  api::AddFinePatches(w.patches, /*use_float=*/false, r.mutable_analysis());
  *r.mutable_claw() = api::EncodeClawModel(MultiScaleClaw());
  *r.mutable_search() = api::EncodePoseSearch(MultiScaleSearch());
  return r;
}

// The plan in this process: the analysis, the fine patches placed on its
// cloud, PlanClawPoses on the scene (the analysis's contacts reused, as the
// server does when the tip radius is the analysis's). `origin` is the
// analysed cloud's.
Result<PosePlan> LocalMultiScalePlan(const MultiScaleWall& w, Eigen::Vector3d* origin) {
  Result<AnalysisReport> report = RunAnalysis(w.coarse, MultiScaleAnalysis());
  if (!report.ok()) return report.status();
  std::vector<NamedFinePatch> patches = w.patches;
  CLAWPLAN_RETURN_IF_ERROR(PlaceFinePatches(*report, patches));
  *origin = report->analysed.origin;
  return PlanClawPoses(MakePlanningScene(*report, patches, /*reuse_contacts=*/true),
                       MultiScaleClaw(), MultiScaleSearch());
}

// The remote poses are the in-process multi-scale ones: centres, yaw,
// P(feasible), and every hook's source, catch, travel and P(catch).
void ExpectSameMultiScalePoses(
    const google::protobuf::RepeatedPtrField<grasp::v1::ClawPose>& remote, const PosePlan& local,
    const Eigen::Vector3d& origin) {
  ASSERT_EQ(static_cast<std::size_t>(remote.size()), local.poses.size());
  for (std::size_t i = 0; i < local.poses.size(); ++i) {
    SCOPED_TRACE("pose " + std::to_string(i));
    const ClawPose& l = local.poses[i];
    const grasp::v1::ClawPose& r = remote[static_cast<int>(i)];
    EXPECT_EQ(r.x_m(), origin.x() + l.x_m);
    EXPECT_EQ(r.y_m(), origin.y() + l.y_m);
    EXPECT_EQ(DegToRad(r.yaw_deg()), l.yaw_rad);
    EXPECT_EQ(r.feasible(), l.feasible);
    EXPECT_EQ(r.feasible_probability(), l.feasible_probability);
    EXPECT_EQ(r.estimated_hooks(), static_cast<std::uint32_t>(l.estimated_hooks));
    EXPECT_EQ(r.holding_force_n(), l.holding.holding_force_n);
    ASSERT_EQ(r.claws_size(), kSecondaryClawCount);
    for (int c = 0; c < kSecondaryClawCount; ++c) {
      const SecondaryClawResult& lc = l.claws[static_cast<std::size_t>(c)];
      const grasp::v1::SecondaryClawPose& rc = r.claws(c);
      EXPECT_EQ(rc.enough_hooks_probability(), lc.enough_hooks_probability);
      ASSERT_EQ(static_cast<std::size_t>(rc.hooks_size()), lc.hooks.size());
      for (std::size_t h = 0; h < lc.hooks.size(); ++h) {
        SCOPED_TRACE(std::string(SecondaryClawName(c)) + " hook " + std::to_string(h));
        const HookResult& lh = lc.hooks[h];
        const grasp::v1::HookCatch& rh = rc.hooks(static_cast<int>(h));
        EXPECT_EQ(rh.source(), api::EncodeCatchSource(lh.source));
        EXPECT_EQ(rh.fine_patch(), lh.fine_patch);
        EXPECT_EQ(rh.caught(), lh.contact.caught);
        EXPECT_EQ(rh.travel_m(), lh.contact.caught ? lh.contact.travel_m : 0.0);
        EXPECT_EQ(rh.catch_probability(), lh.catch_probability);
        EXPECT_EQ(rh.model_travel_m(), lh.model_travel_m);
      }
    }
  }
}

// The sources of every hook of `poses`.
std::set<grasp::v1::CatchSource> SourcesOf(
    const google::protobuf::RepeatedPtrField<grasp::v1::ClawPose>& poses) {
  std::set<grasp::v1::CatchSource> sources;
  for (const grasp::v1::ClawPose& p : poses) {
    for (const grasp::v1::SecondaryClawPose& c : p.claws()) {
      for (const grasp::v1::HookCatch& h : c.hooks()) sources.insert(h.source());
    }
  }
  return sources;
}

TEST(PlanGraspTest, MultiScalePlanEqualsInProcessPlanner) {
  START_SERVER(server);
  auto stub = Stub(PlainChannel(server.address()));
  const MultiScaleWall wall = TexturedWall();
  Eigen::Vector3d origin;
  Result<PosePlan> local = LocalMultiScalePlan(wall, &origin);
  ASSERT_TRUE(local.ok()) << local.status().ToString();
  ASSERT_FALSE(local->poses.empty());

  PlanGraspResponse response;
  const grpc::Status status = CallPlan(*stub, MultiScaleRequest(wall), &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ExpectSameMultiScalePoses(response.poses(), *local, origin);
  EXPECT_EQ(response.no_pose_reason(), local->summary.reason);
  // The plan used the patch: exact answers inside it, estimated ones outside.
  const std::set<grasp::v1::CatchSource> sources = SourcesOf(response.poses());
  EXPECT_TRUE(sources.count(grasp::v1::CATCH_SOURCE_FINE_PATCH));
  EXPECT_TRUE(sources.count(grasp::v1::CATCH_SOURCE_MODEL));
  const grasp::v1::PlanSummary& s = response.summary();
  EXPECT_EQ(s.fine_patches(), 1u);
  EXPECT_EQ(s.fine_patch_points(), wall.patches[0].patch.size());
  EXPECT_EQ(s.fine_patch_contacts(), local->summary.fine_patch_contacts);
  EXPECT_GT(s.fine_patch_contacts(), 0u);
  EXPECT_EQ(s.catch_model().min_effective_sample_size(),
            local->summary.catch_model.min_effective_sample_size);
  EXPECT_EQ(s.origin_m().x(), origin.x());
  EXPECT_NE(server.Logs().find("fine_patches=1"), std::string::npos) << server.Logs();

  // The plan option of Analyze: the same poses.
  AnalyzeRequest analyze = MultiScaleRequest(wall).analysis();
  *analyze.mutable_plan() = api::EncodePoseSearch(MultiScaleSearch());
  *analyze.mutable_claw() = api::EncodeClawModel(MultiScaleClaw());
  AnalyzeResponse answer;
  grpc::ClientContext context;
  SetTimeout(context, seconds(120));
  const grpc::Status analyzed = stub->Analyze(&context, analyze, &answer);
  ASSERT_TRUE(analyzed.ok()) << analyzed.error_message();
  ExpectSameMultiScalePoses(answer.poses(), *local, origin);
  EXPECT_EQ(answer.plan_summary().fine_patches(), 1u);
}

TEST(PlanGraspTest, BadFinePatchesAreInvalidArgumentNamingThePatchAndField) {
  START_SERVER(server);
  auto stub = Stub(PlainChannel(server.address()));
  // A 0.384 mm claw-scale square at 24 µm and 40 x 40 texture patches (0.156 mm).
  const PointPatch coarse = claw_test_walls::FlatClawScale();
  auto request_with = [&](std::vector<NamedFinePatch> patches) {
    PlanGraspRequest r = PlanRequestFor(coarse);
    api::AddFinePatches(patches, false, r.mutable_analysis());
    return r;
  };
  auto expect_error = [&](const PlanGraspRequest& request, const std::string& start,
                          const std::string& also = "") {
    SCOPED_TRACE(start);
    PlanGraspResponse response;
    const grpc::Status status = CallPlan(*stub, request, &response);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message();
    EXPECT_EQ(status.error_message().rfind(start, 0), 0u) << status.error_message();
    EXPECT_NE(status.error_message().find(also), std::string::npos) << status.error_message();
  };
  PointPatch far = claw_test_walls::FineTexture(23, 40);
  for (Eigen::Vector3d& p : far.points) p.x() += 0.3e-3;
  expect_error(request_with({{"far", far}}), "analysis.fine_patches[0] ('far'): points: x-y box",
               "not inside the claw-scale scan");
  expect_error(request_with({{"a", claw_test_walls::FineTexture(24, 40)},
                             {"b", claw_test_walls::FineTexture(25, 40)}}),
               "analysis.fine_patches[1] ('b'): points overlap analysis.fine_patches[0] ('a')");
  // 24 µm spacing with 10 µm tips: no two points within 2 r.
  expect_error(request_with({{"coarse", claw_test_walls::FlatClawScale(9, 24e-6)}}),
               "analysis.fine_patches[0] ('coarse'): points: no two points lie within 2 r");
  PlanGraspRequest sensor = request_with({{"sensor", claw_test_walls::FineTexture(26, 40)}});
  sensor.mutable_analysis()->mutable_fine_patches(0)->mutable_cloud()->mutable_frame()->set_kind(
      grasp::v1::FRAME_KIND_SENSOR);
  expect_error(sensor,
               "analysis.fine_patches[0] ('sensor').cloud.frame.kind: FRAME_KIND_SENSOR does not "
               "match cloud.frame.kind FRAME_KIND_WALL");
  PlanGraspRequest nan = request_with({{"nan", claw_test_walls::FineTexture(26, 40)}});
  nan.mutable_analysis()->mutable_fine_patches(0)->mutable_cloud()->set_xyz_f64(3 * 17 + 2,
                                                                                std::nan(""));
  expect_error(nan,
               "analysis.fine_patches[0] ('nan').cloud.xyz_f64: point 17 has a non-finite "
               "coordinate");

  // Analyze: the plan option names the patch without the prefix; fine
  // patches without a plan are refused.
  AnalyzeRequest a = request_with({{"far", far}}).analysis();
  *a.mutable_plan() = api::EncodePoseSearch(SmallSearch());
  *a.mutable_claw() = api::EncodeClawModel(SmallClaw());
  auto analyze_error = [&](const AnalyzeRequest& request) {
    AnalyzeResponse response;
    grpc::ClientContext context;
    SetTimeout(context, seconds(60));
    const grpc::Status status = stub->Analyze(&context, request, &response);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message();
    return status.error_message();
  };
  EXPECT_EQ(analyze_error(a).rfind("fine_patches[0] ('far'): points: x-y box", 0), 0u)
      << analyze_error(a);
  a.clear_plan();
  a.clear_claw();
  EXPECT_EQ(analyze_error(a),
            "fine_patches: only the planner uses fine patches (set plan, or call PlanGrasp)");
}

}  // namespace
}  // namespace clawplan::test_support
