// The wire-format decoders without a server: every check of
// api::DecodeAnalyzeRequest / DecodePlanJob that the end-to-end tables in
// tests/service do not reach gives its code and names its field (rows of
// tests/BAD_INPUTS.md, "Handled but not tested" until these tests).
#include "api/request_codec.h"

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "api/plan_codec.h"
#include "api/tile_codec.h"
#include "clawplan/tiling/tiled_discriminator.h"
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

}  // namespace
}  // namespace clawplan::api
