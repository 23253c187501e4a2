// The wire-format decoders without a server: every check of
// api::DecodeAnalyzeRequest / DecodePlanJob that the end-to-end tables in
// tests/service do not reach gives its code and names its field (rows of
// tests/BAD_INPUTS.md, "Handled but not tested" until these tests); fine
// patches (AnalyzeRequest.fine_patches) decoded and round-tripped; a
// multi-scale plan through EncodePosePlan and back.
#include "api/request_codec.h"

#include <cstring>
#include <functional>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "api/plan_codec.h"
#include "api/tile_codec.h"
#include "clawplan/claw/pose_planner.h"
#include "clawplan/tiling/tiled_discriminator.h"
#include "core/claw/claw_test_walls.h"
#include "support/wall_requests.h"

namespace clawplan::api {
namespace {

using grasp::v1::AnalyzeRequest;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Bad {
  std::string name;
  std::function<void(AnalyzeRequest&)> edit;
  std::string message;
};

void SetRect(grasp::v1::Rect* r, double x0, double x1, double y0, double y1) {
  r->set_x_min_m(x0);
  r->set_x_max_m(x1);
  r->set_y_min_m(y0);
  r->set_y_max_m(y1);
}

TEST(RequestCodec, BadFieldsAreInvalidArgumentNamingTheField) {
  const AnalyzeRequest good = test_support::AnalyzeRequestFor(test_support::RoughWall(8, 8));
  ASSERT_TRUE(DecodeAnalyzeRequest(good, RequestLimits()).ok());
  const std::vector<Bad> cases = {
      {"footprint NaN",
       [](AnalyzeRequest& r) {
         SetRect(r.mutable_discriminator()->mutable_footprint(), kNaN, 1, 0, 1);
       },
       "discriminator.footprint: bounds must be finite"},
      {"footprint inverted",
       [](AnalyzeRequest& r) {
         SetRect(r.mutable_discriminator()->mutable_footprint(), 1, 0, 0, 1);
       },
       "discriminator.footprint: need x_min_m < x_max_m and y_min_m < y_max_m"},
      {"crop infinite", [](AnalyzeRequest& r) { SetRect(r.mutable_crop(), 0, kInf, 0, 1); },
       "crop: bounds must be finite"},
      {"origin NaN", [](AnalyzeRequest& r) { r.mutable_cloud()->mutable_origin_m()->set_y(kNaN); },
       "cloud.origin_m must be finite"},
      {"up zero",
       [](AnalyzeRequest& r) {
         r.mutable_wall_frame()->set_estimate(true);
         r.mutable_wall_frame()->mutable_up()->set_x(0);
       },
       "wall_frame.up must be finite and non-zero"},
      {"up infinite",
       [](AnalyzeRequest& r) {
         r.mutable_wall_frame()->set_estimate(true);
         r.mutable_wall_frame()->mutable_up()->set_z(kInf);
       },
       "wall_frame.up must be finite and non-zero"},
      {"gaussian cutoff negative",
       [](AnalyzeRequest& r) { r.mutable_roughness()->set_gaussian_cutoff_m(-1e-3); },
       "roughness.gaussian_cutoff_m must be finite and >= 0 (got -0.001)"},
      {"gaussian cutoff NaN",
       [](AnalyzeRequest& r) { r.mutable_roughness()->set_gaussian_cutoff_m(kNaN); },
       "roughness.gaussian_cutoff_m must be finite and >= 0"},
  };
  for (const Bad& b : cases) {
    AnalyzeRequest request = good;
    b.edit(request);
    Result<AnalysisJob> job = DecodeAnalyzeRequest(request, RequestLimits());
    ASSERT_FALSE(job.ok()) << b.name;
    EXPECT_EQ(job.status().code(), StatusCode::kInvalidArgument) << b.name;
    EXPECT_NE(job.status().message().find(b.message), std::string::npos)
        << b.name << ": " << job.status().message();
  }
}

TEST(RequestCodec, TileRequestsRefuseCropAndClaw) {
  const PointPatch wall = test_support::RoughWall(20, 20);
  TilingOptions t;
  auto plan = PlanTiles(wall.points, DiscriminatorOptions(), t);
  ASSERT_TRUE(plan.ok());
  const AnalyzeRequest tile = EncodeTileRequest(wall.points, wall.origin, *plan, 0);
  ASSERT_TRUE(DecodeAnalyzeRequest(tile, RequestLimits()).ok());
  AnalyzeRequest with_crop = tile;
  SetRect(with_crop.mutable_crop(), -1, 1, -1, 1);
  auto r = DecodeAnalyzeRequest(with_crop, RequestLimits());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("tile: cannot be combined with crop"), std::string::npos);
  AnalyzeRequest with_claw = tile;
  with_claw.mutable_claw()->set_stroke_m(0.01);
  r = DecodeAnalyzeRequest(with_claw, RequestLimits());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("tile: cannot be combined with claw"), std::string::npos);
}

TEST(RequestCodec, ArmOffsetMustBeFinite) {
  grasp::v1::ClawModel claw;
  claw.mutable_left()->mutable_offset_m()->set_u(kInf);
  auto job = DecodePlanJob(claw, grasp::v1::PoseSearch());
  ASSERT_FALSE(job.ok());
  EXPECT_EQ(job.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(job.status().message().find("claw.left.offset_m must be finite"), std::string::npos)
      << job.status().message();
}

TEST(TileCodec, ContactsOutOfOrderAreDataLoss) {
  ContactSet two;
  two.contacts.push_back(Contact{{1, 2, 3}, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1)});
  two.contacts.push_back(Contact{{0, 1, 2}, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1)});
  two.contactable_triangle_count = 2;
  grasp::v1::TileContacts wire;
  EncodeTileContacts(two, &wire);
  auto r = DecodeTileContacts(wire, 4);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(r.status().message().find("tile_contacts: contact 1 is out of order"),
            std::string::npos)
      << r.status().message();
}

// --- Fine patches (AnalyzeRequest.fine_patches) ---

using ::testing::HasSubstr;
using ::testing::StartsWith;

// A request for a 10 x 10 rough wall with fine patches of n points each
// (rough walls of 4 x 4 or more, or the first n points of a 4 x 4 one),
// named as given, in doubles.
AnalyzeRequest WithFinePatches(const std::vector<std::string>& names, std::size_t n = 16) {
  AnalyzeRequest r = test_support::AnalyzeRequestFor(test_support::RoughWall(10, 10));
  std::vector<NamedFinePatch> patches;
  for (std::size_t i = 0; i < names.size(); ++i) {
    PointPatch p = test_support::RoughWall(4, 4, 30 + i);
    p.points.resize(n, Eigen::Vector3d::Zero());
    p.width = p.height = 0;
    patches.push_back({names[i], std::move(p)});
  }
  AddFinePatches(patches, /*use_float=*/false, &r);
  return r;
}

TEST(RequestCodecFinePatches, BadFinePatchesAreInvalidArgumentNamingThePatchAndField) {
  ASSERT_TRUE(
      DecodeAnalyzeRequest(WithFinePatches({"right arm", "left arm"}), RequestLimits()).ok());
  const std::vector<Bad> cases = {
      {"NaN in float xyz of the second, named",
       [](AnalyzeRequest& r) {
         grasp::v1::PointCloud* c = r.mutable_fine_patches(1)->mutable_cloud();
         for (double v : c->xyz_f64()) c->add_xyz(static_cast<float>(v));
         c->clear_xyz_f64();
         c->set_xyz(3 * 3 + 1, std::numeric_limits<float>::quiet_NaN());
       },
       "fine_patches[1] ('left arm').cloud.xyz: point 3 has a non-finite coordinate"},
      {"Inf in xyz_f64",
       [](AnalyzeRequest& r) {
         r.mutable_fine_patches(0)->mutable_cloud()->set_xyz_f64(3 * 5 + 2, kInf);
       },
       "fine_patches[0] ('right arm').cloud.xyz_f64: point 5 has a non-finite coordinate"},
      {"unnamed and empty",
       [](AnalyzeRequest& r) {
         r.mutable_fine_patches(1)->set_name("");
         r.mutable_fine_patches(1)->mutable_cloud()->clear_xyz_f64();
       },
       "fine_patches[1].cloud: empty (cloud.xyz and cloud.xyz_f64 hold no points)"},
      {"length not a multiple of 3",
       [](AnalyzeRequest& r) { r.mutable_fine_patches(0)->mutable_cloud()->add_xyz_f64(0); },
       "fine_patches[0] ('right arm').cloud.xyz_f64: length 49 is not a multiple of 3"},
      {"both precisions",
       [](AnalyzeRequest& r) { r.mutable_fine_patches(0)->mutable_cloud()->add_xyz(0); },
       "fine_patches[0] ('right arm').cloud: give the points in cloud.xyz or cloud.xyz_f64"},
      {"two points",
       [](AnalyzeRequest& r) {
         r.mutable_fine_patches(1)->mutable_cloud()->mutable_xyz_f64()->Truncate(6);
       },
       "fine_patches[1] ('left arm').cloud: 2 points; the discriminator needs at least 3"},
      {"width x height not the point count",
       [](AnalyzeRequest& r) {
         r.mutable_fine_patches(0)->mutable_cloud()->set_width(5);
         r.mutable_fine_patches(0)->mutable_cloud()->set_height(3);
       },
       "fine_patches[0] ('right arm').cloud.width * cloud.height = 5 * 3 = 15 does not match 16"},
      {"origin NaN",
       [](AnalyzeRequest& r) {
         r.mutable_fine_patches(1)->mutable_cloud()->mutable_origin_m()->set_x(kNaN);
       },
       "fine_patches[1] ('left arm').cloud.origin_m must be finite"},
      {"SENSOR patch of a WALL cloud",
       [](AnalyzeRequest& r) {
         r.mutable_fine_patches(1)->mutable_cloud()->mutable_frame()->set_kind(
             grasp::v1::FRAME_KIND_SENSOR);
       },
       "fine_patches[1] ('left arm').cloud.frame.kind: FRAME_KIND_SENSOR does not match "
       "cloud.frame.kind FRAME_KIND_WALL"},
      {"WALL patch of a SENSOR cloud",
       [](AnalyzeRequest& r) {
         r.mutable_cloud()->mutable_frame()->set_kind(grasp::v1::FRAME_KIND_SENSOR);
       },
       "fine_patches[0] ('right arm').cloud.frame.kind: FRAME_KIND_WALL does not match "
       "cloud.frame.kind FRAME_KIND_SENSOR"},
      {"unknown frame kind",
       [](AnalyzeRequest& r) {
         r.mutable_fine_patches(0)->mutable_cloud()->mutable_frame()->set_kind(
             static_cast<grasp::v1::FrameKind>(7));
       },
       "fine_patches[0] ('right arm').cloud.frame.kind: unknown value 7"},
  };
  for (const Bad& b : cases) {
    AnalyzeRequest request = WithFinePatches({"right arm", "left arm"});
    b.edit(request);
    Result<AnalysisJob> job = DecodeAnalyzeRequest(request, RequestLimits());
    ASSERT_FALSE(job.ok()) << b.name;
    EXPECT_EQ(job.status().code(), StatusCode::kInvalidArgument) << b.name;
    EXPECT_THAT(job.status().message(), StartsWith(b.message)) << b.name;
  }
}

TEST(RequestCodecFinePatches, UnspecifiedFrameKindIsTheWallFrame) {
  AnalyzeRequest request = WithFinePatches({"a"});
  request.mutable_fine_patches(0)->mutable_cloud()->mutable_frame()->set_kind(
      grasp::v1::FRAME_KIND_UNSPECIFIED);
  EXPECT_TRUE(DecodeAnalyzeRequest(request, RequestLimits()).ok());
  request.mutable_cloud()->mutable_frame()->set_kind(grasp::v1::FRAME_KIND_UNSPECIFIED);
  request.mutable_fine_patches(0)->mutable_cloud()->mutable_frame()->set_kind(
      grasp::v1::FRAME_KIND_WALL);
  EXPECT_TRUE(DecodeAnalyzeRequest(request, RequestLimits()).ok());
}

TEST(RequestCodecFinePatches, NotWithATile) {
  const PointPatch wall = test_support::RoughWall(20, 20);
  auto plan = PlanTiles(wall.points, DiscriminatorOptions(), TilingOptions());
  ASSERT_TRUE(plan.ok());
  AnalyzeRequest tile = EncodeTileRequest(wall.points, wall.origin, *plan, 0);
  ASSERT_TRUE(DecodeAnalyzeRequest(tile, RequestLimits()).ok());
  AddFinePatches({{"a", test_support::RoughWall(4, 4)}}, false, &tile);
  Result<AnalysisJob> job = DecodeAnalyzeRequest(tile, RequestLimits());
  ASSERT_FALSE(job.ok());
  EXPECT_EQ(job.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(job.status().message(), StartsWith("fine_patches: not with tile"));
}

TEST(RequestCodecFinePatches, MaxPointsCountsTheCloudAndEveryFinePatch) {
  // 100 cloud points + 2 x 16.
  RequestLimits limits;
  limits.max_points = 132;
  Result<AnalysisJob> job = DecodeAnalyzeRequest(WithFinePatches({"a", "b"}), limits);
  ASSERT_TRUE(job.ok()) << job.status().ToString();
  ASSERT_EQ(job->fine_patches.size(), 2u);
  limits.max_points = 131;
  job = DecodeAnalyzeRequest(WithFinePatches({"a", "b"}), limits);
  ASSERT_FALSE(job.ok());
  EXPECT_EQ(job.status().code(), StatusCode::kResourceExhausted);
  EXPECT_THAT(job.status().message(),
              StartsWith("fine_patches[1] ('b'): the cloud and the fine patches hold more than "
                         "the limit of 131 points"));
  // The first patch alone over what the cloud left.
  limits.max_points = 110;
  job = DecodeAnalyzeRequest(WithFinePatches({"", "b"}), limits);
  ASSERT_FALSE(job.ok());
  EXPECT_EQ(job.status().code(), StatusCode::kResourceExhausted);
  EXPECT_THAT(job.status().message(), StartsWith("fine_patches[0]: the cloud and the fine"));
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(RequestCodecFinePatches, AddFinePatchesRoundTripsThroughDecode) {
  PointPatch cloud = test_support::RoughWall(10, 10);
  cloud.origin = {0.1, -0.2, 0.3};
  AnalysisOptions options;
  options.estimate_wall_frame = true;  // a SENSOR cloud: the patches follow its kind
  PointPatch left = test_support::RoughWall(6, 5, 3);  // organized 6 x 5
  left.origin = {0.1234567891234, -0.2, 0.3 + 1e-7};
  for (Eigen::Vector3d& p : left.points) p *= 1.0 + 1.0 / 3;  // no short binary fractions
  PointPatch right = test_support::RoughWall(4, 4, 4);
  right.width = right.height = 0;  // unorganized
  right.origin = {-0.5, 1e-9, 2};
  const std::vector<NamedFinePatch> patches = {{"left arm", left}, {"", right}};

  for (bool use_float : {false, true}) {
    SCOPED_TRACE(use_float ? "float" : "double");
    AnalyzeRequest request = EncodeAnalyzeRequest(cloud, options, {}, use_float);
    AddFinePatches(patches, use_float, &request);
    ASSERT_EQ(request.fine_patches_size(), 2);
    EXPECT_EQ(request.fine_patches(0).name(), "left arm");
    EXPECT_EQ(request.fine_patches(1).name(), "");
    for (const grasp::v1::FinePatch& fp : request.fine_patches()) {
      EXPECT_EQ(fp.cloud().frame().kind(), grasp::v1::FRAME_KIND_SENSOR);
      EXPECT_EQ(fp.cloud().xyz_size() > 0, use_float);
      EXPECT_EQ(fp.cloud().xyz_f64_size() > 0, !use_float);
    }
    Result<AnalysisJob> job = DecodeAnalyzeRequest(request, RequestLimits());
    ASSERT_TRUE(job.ok()) << job.status().ToString();
    ASSERT_EQ(job->fine_patches.size(), 2u);
    for (std::size_t k = 0; k < patches.size(); ++k) {
      const PointPatch& sent = patches[k].patch;
      const PointPatch& got = job->fine_patches[k].patch;
      EXPECT_EQ(job->fine_patches[k].name, patches[k].name);
      // The origin goes as doubles either way.
      for (int a = 0; a < 3; ++a) EXPECT_TRUE(SameBits(got.origin[a], sent.origin[a])) << k;
      EXPECT_EQ(got.width, sent.width);
      EXPECT_EQ(got.height, sent.height);
      ASSERT_EQ(got.size(), sent.size());
      for (std::size_t i = 0; i < sent.size(); ++i) {
        for (int a = 0; a < 3; ++a) {
          const double want = use_float ? static_cast<float>(sent.points[i][a]) : sent.points[i][a];
          ASSERT_TRUE(SameBits(got.points[i][a], want))
              << "patch " << k << " point " << i << " axis " << a << ": " << got.points[i][a]
              << " vs " << want;
        }
      }
    }
  }
}

// A real multi-scale plan (claw-scale flat grid + texture patch, SmallClaw
// with a 60 µm stroke) through EncodePosePlan and DecodePosePlan: every
// field comes back, positions up to the rounding of origin + x - origin and
// angles up to that of degrees.
TEST(PlanCodecFinePatches, MultiScalePlanRoundTrips) {
  const PointPatch coarse = claw_test_walls::FlatClawScale(43, 24e-6);
  const PointPatch fine = claw_test_walls::FineTexture(22);
  ClawModel claw = claw_test_walls::SmallClaw();
  claw.stroke_m = 60e-6;
  PlanningScene scene;
  scene.claw_scale = coarse.points;
  scene.fine_patches.push_back({"texture", fine.points});
  PosePlannerOptions o;
  o.num_threads = 2;
  o.return_infeasible = true;
  o.nms_min_distance_m = kNoMinimumSeparation;
  o.top_k = 20;
  Result<PosePlan> plan = PlanClawPoses(scene, claw, o);
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  ASSERT_FALSE(plan->poses.empty());

  const Eigen::Vector3d origin(0.5, -0.25, 0.125);
  google::protobuf::RepeatedPtrField<grasp::v1::ClawPose> wire;
  std::string reason;
  grasp::v1::PlanSummary summary;
  EncodePosePlan(*plan, origin, /*contacts_reused=*/true, &wire, &reason, &summary);
  EXPECT_TRUE(summary.contacts_reused());
  EXPECT_EQ(summary.origin_m().y(), -0.25);
  Result<PosePlan> back = DecodePosePlan(wire, reason, summary);
  ASSERT_TRUE(back.ok()) << back.status().ToString();

  constexpr double kPos = 1e-15;  // metres: (0.5 + x) - 0.5
  constexpr double kAngle = 1e-14;
  std::set<CatchSource> sources;
  ASSERT_EQ(back->poses.size(), plan->poses.size());
  for (std::size_t i = 0; i < plan->poses.size(); ++i) {
    SCOPED_TRACE("pose " + std::to_string(i));
    const ClawPose& a = plan->poses[i];
    const ClawPose& b = back->poses[i];
    EXPECT_NEAR(b.x_m, a.x_m, kPos);
    EXPECT_NEAR(b.y_m, a.y_m, kPos);
    EXPECT_NEAR(b.yaw_rad, a.yaw_rad, kAngle);
    EXPECT_EQ(b.column, a.column);
    EXPECT_EQ(b.row, a.row);
    EXPECT_EQ(b.yaw_index, a.yaw_index);
    EXPECT_EQ(b.feasible, a.feasible);
    EXPECT_EQ(b.partial_coverage, a.partial_coverage);
    EXPECT_EQ(b.claws_catching, a.claws_catching);
    EXPECT_EQ(b.caught_hooks, a.caught_hooks);
    EXPECT_EQ(b.min_stroke_reserve_m, a.min_stroke_reserve_m);
    EXPECT_NEAR(b.min_angle_margin_rad, a.min_angle_margin_rad, kAngle);
    EXPECT_EQ(b.holding.holding_force_n, a.holding.holding_force_n);
    EXPECT_EQ(b.holding.up_n, a.holding.up_n);
    EXPECT_EQ(b.holding.down_n, a.holding.down_n);
    EXPECT_EQ(b.holding.weight_n, a.holding.weight_n);
    EXPECT_EQ(b.holding.max_wall_acceleration_mps2, a.holding.max_wall_acceleration_mps2);
    EXPECT_EQ(b.holding.claw_force_n, a.holding.claw_force_n);
    EXPECT_EQ(b.infeasible_reason, a.infeasible_reason);
    EXPECT_EQ(b.feasible_probability, a.feasible_probability);
    EXPECT_EQ(b.estimated_hooks, a.estimated_hooks);
    for (int k = 0; k < kSecondaryClawCount; ++k) {
      const SecondaryClawResult& ca = a.claws[static_cast<std::size_t>(k)];
      const SecondaryClawResult& cb = b.claws[static_cast<std::size_t>(k)];
      EXPECT_EQ(cb.id, ca.id);
      EXPECT_EQ(cb.drag_wall, ca.drag_wall);
      EXPECT_EQ(cb.caught_hooks, ca.caught_hooks);
      EXPECT_EQ(cb.locking_hooks, ca.locking_hooks);
      EXPECT_EQ(cb.holding_force_n, ca.holding_force_n);
      EXPECT_EQ(cb.expected_caught_hooks, ca.expected_caught_hooks);
      EXPECT_EQ(cb.enough_hooks_probability, ca.enough_hooks_probability);
      EXPECT_EQ(cb.any_hook_probability, ca.any_hook_probability);
      ASSERT_EQ(cb.hooks.size(), ca.hooks.size());
      for (std::size_t h = 0; h < ca.hooks.size(); ++h) {
        SCOPED_TRACE(std::string(SecondaryClawName(k)) + " hook " + std::to_string(h));
        const HookResult& ha = ca.hooks[h];
        const HookResult& hb = cb.hooks[h];
        sources.insert(ha.source);
        EXPECT_EQ(hb.hook, ha.hook);
        EXPECT_NEAR(hb.rest_xy.x(), ha.rest_xy.x(), kPos);
        EXPECT_NEAR(hb.rest_xy.y(), ha.rest_xy.y(), kPos);
        EXPECT_EQ(hb.path_covered, ha.path_covered);
        EXPECT_EQ(hb.source, ha.source);
        EXPECT_EQ(hb.fine_patch, ha.fine_patch);
        EXPECT_EQ(hb.catch_probability, ha.catch_probability);
        EXPECT_EQ(hb.catch_probability_low, ha.catch_probability_low);
        EXPECT_EQ(hb.catch_probability_high, ha.catch_probability_high);
        EXPECT_EQ(hb.locking_share, ha.locking_share);
        EXPECT_EQ(hb.model_travel_m, ha.model_travel_m);
        EXPECT_EQ(hb.extrapolated, ha.extrapolated);
        EXPECT_EQ(hb.contact.caught, ha.contact.caught);
        EXPECT_EQ(hb.contact.travel_m, ha.contact.travel_m);
        EXPECT_EQ(hb.contact.lateral_offset_m, ha.contact.lateral_offset_m);
        EXPECT_NEAR(hb.contact.theta_rad, ha.contact.theta_rad, kAngle);
        EXPECT_EQ(hb.contact.triangle, ha.contact.triangle);
        EXPECT_LT((hb.contact.contact_centre - ha.contact.contact_centre).norm(), kPos)
            << hb.contact.contact_centre.transpose() << " vs "
            << ha.contact.contact_centre.transpose();
        EXPECT_EQ(hb.contact.contact_normal, ha.contact.contact_normal);
        EXPECT_EQ(hb.stroke_reserve_m, ha.stroke_reserve_m);
        EXPECT_NEAR(hb.angle_margin_rad, ha.angle_margin_rad, kAngle);
        EXPECT_EQ(hb.self_locking, ha.self_locking);
      }
    }
  }
  // The plan exercised what multi-scale adds: exact fine-patch answers and
  // estimated ones.
  EXPECT_TRUE(sources.count(CatchSource::kFinePatch));
  EXPECT_TRUE(sources.count(CatchSource::kModel));

  const PosePlannerSummary& s = plan->summary;
  const PosePlannerSummary& t = back->summary;
  EXPECT_EQ(t.contacts, s.contacts);
  EXPECT_EQ(t.poses_searched, s.poses_searched);
  EXPECT_EQ(t.poses_covered, s.poses_covered);
  EXPECT_EQ(t.poses_evaluated, s.poses_evaluated);
  EXPECT_EQ(t.feasible_poses, s.feasible_poses);
  EXPECT_EQ(t.yaws, s.yaws);
  EXPECT_EQ(t.position_step_m, s.position_step_m);
  EXPECT_EQ(t.lateral_tolerance_m, s.lateral_tolerance_m);
  EXPECT_EQ(t.nms_min_distance_m, s.nms_min_distance_m);
  EXPECT_EQ(t.fine_patches, 1u);
  EXPECT_EQ(t.fine_patches, s.fine_patches);
  EXPECT_EQ(t.fine_patch_points, fine.size());
  EXPECT_EQ(t.fine_patch_points, s.fine_patch_points);
  EXPECT_EQ(t.fine_patch_contacts, s.fine_patch_contacts);
  EXPECT_GT(t.fine_patch_contacts, 0u);
  EXPECT_EQ(t.fine_patch_cell_m, s.fine_patch_cell_m);
  EXPECT_EQ(t.catch_model.patches, s.catch_model.patches);
  EXPECT_EQ(t.catch_model.targets, s.catch_model.targets);
  EXPECT_EQ(t.catch_model.targets_without_slope, s.catch_model.targets_without_slope);
  EXPECT_EQ(t.catch_model.lane_width_m, s.catch_model.lane_width_m);
  EXPECT_EQ(t.catch_model.min_effective_sample_size, s.catch_model.min_effective_sample_size);
  EXPECT_EQ(t.catch_model.build_s, s.catch_model.build_s);
  EXPECT_EQ(t.fine_patches_s, s.fine_patches_s);
  EXPECT_EQ(t.catch_model_s, s.catch_model_s);
  EXPECT_EQ(t.contacts_s, s.contacts_s);
  EXPECT_EQ(t.grasp_s, s.grasp_s);
  EXPECT_EQ(t.sweep_s, s.sweep_s);
  EXPECT_EQ(t.total_s, s.total_s);
  EXPECT_EQ(t.reason, s.reason);
}

}  // namespace
}  // namespace clawplan::api
