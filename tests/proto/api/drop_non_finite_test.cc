// PointCloud.drop_non_finite through the codecs without a server: decoded
// into AnalysisOptions::drop_non_finite, analysed, and every index of the
// answer (graspable points, triangles, analysed_cloud, plan triangles)
// numbered as the points were sent; the option off is unchanged; its
// errors name the field.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "api/plan_codec.h"
#include "api/request_codec.h"
#include "api/response_codec.h"
#include "api/status_codec.h"
#include "clawplan/pipeline/analysis.h"
#include "support/wall_requests.h"

namespace clawplan::api {
namespace {

using grasp::v1::AnalyzeRequest;
using grasp::v1::AnalyzeResponse;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A 12 x 10 organized rough wall with NaN holes (as PCL marks missing
// points) at `holes`; `kept` receives the indices of the finite points.
PointPatch Holey(const std::vector<std::size_t>& holes, std::vector<std::uint32_t>* kept) {
  PointPatch wall = test_support::RoughWall(12, 10, 5);
  for (std::size_t i : holes) wall.points[i] = Eigen::Vector3d(kNaN, kNaN, kNaN);
  if (kept != nullptr) {
    kept->clear();
    for (std::size_t i = 0; i < wall.size(); ++i) {
      if (wall.points[i].allFinite()) kept->push_back(static_cast<std::uint32_t>(i));
    }
  }
  return wall;
}

PointPatch FiniteOnly(const PointPatch& wall) {
  PointPatch out;
  out.origin = wall.origin;
  out.source = wall.source;
  for (const Eigen::Vector3d& p : wall.points) {
    if (p.allFinite()) out.points.push_back(p);
  }
  return out;
}

// What the server does with `request`: decode, analyse, encode.
AnalyzeResponse Answer(const AnalyzeRequest& request) {
  Result<AnalysisJob> job = DecodeAnalyzeRequest(request, RequestLimits());
  EXPECT_TRUE(job.ok()) << job.status().ToString();
  AnalyzeResponse response;
  if (!job.ok()) return response;
  Result<AnalysisReport> report = RunAnalysis(job->patch, job->options);
  EXPECT_TRUE(report.ok()) << report.status().ToString();
  if (report.ok()) EncodeAnalyzeResponse(*report, job->options, job->detail, &response);
  return response;
}

std::vector<std::uint32_t> Ints(const google::protobuf::RepeatedField<std::uint32_t>& r) {
  return {r.begin(), r.end()};
}

const std::vector<std::size_t> kHoles = {0, 1, 2, 13, 30, 31, 44, 45, 46, 58, 77, 90, 119};

TEST(DropNonFiniteCodec, AnswerIsTheFiniteSubsetsInTheNumberingSent) {
  std::vector<std::uint32_t> kept;
  const PointPatch wall = Holey(kHoles, &kept);
  AnalysisOptions options;
  options.discriminator.drag_directions = ClawDragDirections();
  options.drop_non_finite = true;
  grasp::v1::ResultDetail detail;
  detail.set_triangles(true);
  detail.set_point_coordinates(true);
  detail.set_analysed_cloud(true);
  for (bool use_float : {false, true}) {
    SCOPED_TRACE(use_float ? "xyz" : "xyz_f64");
    const AnalyzeRequest request = EncodeAnalyzeRequest(wall, options, detail, use_float);
    EXPECT_TRUE(request.cloud().drop_non_finite());
    EXPECT_EQ(request.cloud().width(), 12u);  // the grid as sent
    const AnalyzeResponse with_holes = Answer(request);

    AnalysisOptions plain = options;
    plain.drop_non_finite = false;
    const AnalyzeRequest finite_request =
        EncodeAnalyzeRequest(FiniteOnly(wall), plain, detail, use_float);
    EXPECT_FALSE(finite_request.cloud().drop_non_finite());
    const AnalyzeResponse alone = Answer(finite_request);

    EXPECT_EQ(with_holes.points_received(), wall.size());
    EXPECT_EQ(with_holes.dropped_non_finite_points(), kHoles.size());
    EXPECT_EQ(with_holes.points_analysed(), kept.size());
    EXPECT_EQ(alone.dropped_non_finite_points(), 0u);
    EXPECT_EQ(with_holes.organized_width(), 0u);  // unorganized once points are gone
    EXPECT_EQ(with_holes.contactable_triangle_count(), alone.contactable_triangle_count());
    ASSERT_EQ(with_holes.directions_size(), 4);
    ASSERT_EQ(alone.directions_size(), 4);
    std::size_t graspable = 0;
    for (int k = 0; k < 4; ++k) {
      const auto& d = with_holes.directions(k);
      const auto& a = alone.directions(k);
      std::vector<std::uint32_t> mapped;
      for (std::uint32_t i : a.graspable_point_indices()) mapped.push_back(kept[i]);
      EXPECT_EQ(Ints(d.graspable_point_indices()), mapped) << k;
      std::vector<std::uint32_t> triangles;
      for (std::uint32_t i : a.graspable_triangles()) triangles.push_back(kept[i]);
      EXPECT_EQ(Ints(d.graspable_triangles()), triangles) << k;
      // Coordinates are of the same points.
      ASSERT_EQ(d.graspable_point_xyz_m_size(), a.graspable_point_xyz_m_size());
      for (int j = 0; j < d.graspable_point_xyz_m_size(); ++j) {
        EXPECT_EQ(d.graspable_point_xyz_m(j), a.graspable_point_xyz_m(j));
      }
      graspable += mapped.size();
    }
    EXPECT_GT(graspable, 0u);
    // analysed_cloud in the numbering of the indices: NaN where dropped.
    const grasp::v1::PointCloud& cloud = with_holes.analysed_cloud();
    ASSERT_EQ(cloud.xyz_f64_size(), static_cast<int>(3 * wall.size()));
    std::size_t nan = 0;
    for (std::size_t i = 0; i < wall.size(); ++i) {
      const double x = cloud.xyz_f64(static_cast<int>(3 * i));
      if (std::isnan(x)) {
        ++nan;
        continue;
      }
      const Eigen::Vector3d received(x, cloud.xyz_f64(static_cast<int>(3 * i + 1)),
                                     cloud.xyz_f64(static_cast<int>(3 * i + 2)));
      if (!use_float) EXPECT_EQ(received, wall.points[i]) << i;
    }
    EXPECT_EQ(nan, kHoles.size());
  }
}

TEST(DropNonFiniteCodec, WithoutTheOptionTheRequestIsRefusedAsBefore) {
  const PointPatch wall = Holey({5, 9}, nullptr);
  const AnalyzeRequest request = EncodeAnalyzeRequest(wall, AnalysisOptions(), {});
  EXPECT_FALSE(request.cloud().drop_non_finite());
  Result<AnalysisJob> job = DecodeAnalyzeRequest(request, RequestLimits());
  ASSERT_FALSE(job.ok());
  EXPECT_EQ(job.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(job.status().message(), "cloud.xyz_f64: point 5 has a non-finite coordinate");

  // A finite cloud with the option answers exactly as without it.
  const PointPatch finite = test_support::RoughWall(8, 8, 2);
  AnalysisOptions dropping;
  dropping.drop_non_finite = true;
  AnalyzeResponse a = Answer(EncodeAnalyzeRequest(finite, dropping, {}));
  AnalyzeResponse b = Answer(EncodeAnalyzeRequest(finite, AnalysisOptions(), {}));
  a.clear_timings();
  b.clear_timings();
  for (auto* r : {&a, &b}) {
    for (auto& d : *r->mutable_directions()) d.clear_grasp_s();
  }
  EXPECT_EQ(a.SerializeAsString(), b.SerializeAsString());
  EXPECT_EQ(a.organized_width(), 8u);
}

TEST(DropNonFiniteCodec, ErrorsNameTheField) {
  std::vector<std::size_t> all_but_two;
  for (std::size_t i = 0; i < 120; ++i) {
    if (i != 7 && i != 70) all_but_two.push_back(i);
  }
  AnalysisOptions dropping;
  dropping.drop_non_finite = true;
  const RequestTypes analyze = {AnalyzeRequest::descriptor()};
  {
    Result<AnalysisJob> job = DecodeAnalyzeRequest(
        EncodeAnalyzeRequest(Holey(all_but_two, nullptr), dropping, {}), RequestLimits());
    ASSERT_FALSE(job.ok());
    EXPECT_EQ(job.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(job.status().message(),
              "cloud: 2 finite points of 120 after dropping non-finite ones "
              "(cloud.drop_non_finite); the discriminator needs at least 3");
    EXPECT_EQ(FieldNamedBy(job.status().message(), analyze), "cloud");
  }
  {
    // max_points counts the points sent, dropped ones included.
    RequestLimits limits;
    limits.max_points = 110;
    Result<AnalysisJob> job =
        DecodeAnalyzeRequest(EncodeAnalyzeRequest(Holey(kHoles, nullptr), dropping, {}), limits);
    ASSERT_FALSE(job.ok());
    EXPECT_EQ(job.status().code(), StatusCode::kResourceExhausted);
  }
  {
    AnalyzeRequest tile = EncodeAnalyzeRequest(Holey(kHoles, nullptr), dropping, {});
    tile.mutable_tile()->set_core_mask(std::string(15, '\xff'));
    Result<AnalysisJob> job = DecodeAnalyzeRequest(tile, RequestLimits());
    ASSERT_FALSE(job.ok());
    EXPECT_EQ(
        job.status().message().rfind("tile: cannot be combined with cloud.drop_non_finite", 0), 0u)
        << job.status().message();
  }
  {
    AnalyzeRequest request = EncodeAnalyzeRequest(test_support::RoughWall(8, 8), {}, {});
    request.mutable_plan();
    NamedFinePatch fp;
    fp.name = "speck";
    fp.patch = test_support::RoughWall(6, 6, 9);
    AddFinePatches({fp}, false, &request);
    request.mutable_fine_patches(0)->mutable_cloud()->set_drop_non_finite(true);
    Result<AnalysisJob> job = DecodeAnalyzeRequest(request, RequestLimits());
    ASSERT_FALSE(job.ok());
    EXPECT_EQ(job.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(
        job.status().message().rfind(
            "fine_patches[0] ('speck').cloud.drop_non_finite: only for the analysed cloud", 0),
        0u)
        << job.status().message();
    EXPECT_EQ(FieldNamedBy(job.status().message(), analyze),
              "fine_patches[0].cloud.drop_non_finite");
  }
}

TEST(DropNonFiniteCodec, PlanTrianglesOfTheScanAreMappedFinePatchOnesAreNot) {
  PosePlan plan;
  ClawPose pose;
  SecondaryClawResult claw;
  HookResult scan, fine;
  scan.source = CatchSource::kScan;
  scan.contact.caught = true;
  scan.contact.triangle = {0, 1, 4};
  fine.source = CatchSource::kFinePatch;
  fine.fine_patch = 0;
  fine.contact.caught = true;
  fine.contact.triangle = {0, 1, 4};
  claw.hooks = {scan, fine};
  pose.claws = {claw, claw, claw, claw};
  plan.poses = {pose};
  const std::vector<std::uint32_t> received = {3, 5, 6, 8, 20};
  google::protobuf::RepeatedPtrField<grasp::v1::ClawPose> wire;
  EncodePosePlan(plan, Eigen::Vector3d::Zero(), false, &wire, nullptr, nullptr, received);
  ASSERT_EQ(wire.size(), 1);
  const auto& hooks = wire[0].claws(0).hooks();
  ASSERT_EQ(hooks.size(), 2);
  EXPECT_EQ(Ints(hooks[0].triangle()), (std::vector<std::uint32_t>{3, 5, 20}));
  EXPECT_EQ(Ints(hooks[1].triangle()), (std::vector<std::uint32_t>{0, 1, 4}));
  google::protobuf::RepeatedPtrField<grasp::v1::ClawPose> unmapped;
  EncodePosePlan(plan, Eigen::Vector3d::Zero(), false, &unmapped, nullptr, nullptr);
  EXPECT_EQ(Ints(unmapped[0].claws(0).hooks(0).triangle()), (std::vector<std::uint32_t>{0, 1, 4}));
}

}  // namespace
}  // namespace clawplan::api
