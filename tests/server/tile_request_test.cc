// Tiles in and on grasp_server:
//  - in-server tiling (--tile-points) answers exactly what the untiled
//    pipeline answers, on the core's randomized oracle cases and on a
//    40,000-point wall;
//  - a request that is itself a tile (AnalyzeRequest.tile) gets its owned
//    contacts, and every malformed tile request or tile answer is refused
//    with a message that names the problem.
#include <string>
#include <vector>

#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include "api/request_codec.h"
#include "api/tile_codec.h"
#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/units.h"
#include "core/discriminator/oracle_cases.h"
#include "grpc_channels.h"
#include "local_answer.h"
#include "support/server_process.h"
#include "support/wall_requests.h"

namespace clawplan::test_support {
namespace {

using grasp::v1::AnalyzeRequest;
using grasp::v1::AnalyzeResponse;

std::string Diff(AnalyzeResponse want, AnalyzeResponse got) {
  ClearRunDependentFields(want);
  ClearRunDependentFields(got);
  // Work counters of a tiled run are sums over tiles (halos included).
  want.clear_stats();
  got.clear_stats();
  google::protobuf::util::MessageDifferencer differ;
  std::string report;
  differ.ReportDifferencesToString(&report);
  return differ.Compare(want, got) ? "" : report.substr(0, 2000);
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

grpc::Status Analyze(grasp::v1::GraspPlanner::Stub& stub, const AnalyzeRequest& request,
                     AnalyzeResponse* response) {
  grpc::ClientContext context;
  SetTimeout(context, std::chrono::seconds(60));
  return stub.Analyze(&context, request, response);
}

const CaseKind kKinds[] = {CaseKind::kGriddedRough, CaseKind::kJitteredRough, CaseKind::kFlatPlane,
                           CaseKind::kTiltedPlane,  CaseKind::kDuplicates,    CaseKind::kCluster,
                           CaseKind::kLedge,        CaseKind::kOverhang,      CaseKind::kCrest};

TEST(InServerTiling, EqualsUntiledOnTheCoresRandomizedCases) {
  // Tiles of about 16 points (the smallest allowed), two at a time: every
  // oracle case (~100-200 points) is split into many tiles.
  ServerProcess server(CLAWPLAN_GRASP_SERVER,
                       {"--workers", "1", "--threads-per-request", "2", "--tile-points", "16"});
  ASSERT_TRUE(server.ok()) << server.error();
  auto stub = Stub(PlainChannel(server.address()));
  grasp::v1::ResultDetail detail;
  detail.set_triangles(true);
  detail.set_triangle_details(true);
  struct P {
    double r, theta;
    bool include_boundary;
  };
  const P params[] = {{10e-6, 40, false}, {14e-6, 50, false}, {7e-6, 23, true}};
  std::size_t compared = 0, nonvacuous = 0;
  for (CaseKind kind : kKinds) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const OracleCase c = MakeOracleCase(kind, seed);
      PointPatch patch;
      patch.points = c.points;
      for (const P& p : params) {
        AnalysisOptions o;
        o.discriminator.hook_radius_m = p.r;
        o.discriminator.theta_min_rad = DegToRad(p.theta);
        o.discriminator.include_boundary = p.include_boundary;
        o.discriminator.drag_directions = ClawDragDirections();
        o.compute_roughness = false;
        const std::optional<AnalyzeResponse> want = LocalAnswer(patch, o, detail);
        ASSERT_TRUE(want.has_value());
        AnalyzeResponse got;
        const grpc::Status s = Analyze(*stub, AnalyzeRequestFor(patch, o, detail), &got);
        ASSERT_TRUE(s.ok()) << s.error_message();
        EXPECT_EQ(Diff(*want, got), "") << c.name << " r=" << p.r;
        nonvacuous += want->contact_count() > 0;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 9u * 5 * 3);
  EXPECT_GE(nonvacuous, compared * 9 / 10);
  // Every one of them was tiled on the server.
  EXPECT_EQ(Count(server.Logs(), " tiles="), compared);
}

TEST(InServerTiling, EqualsUntiledOnA40000PointWall) {
  ServerProcess tiled(CLAWPLAN_GRASP_SERVER, {"--workers", "1", "--tile-points", "5000"});
  ServerProcess untiled(CLAWPLAN_GRASP_SERVER, {"--workers", "1", "--tile-points", "0"});
  ASSERT_TRUE(tiled.ok() && untiled.ok());
  const PointPatch wall = RoughWall(200, 200, 5);
  AnalysisOptions o;
  o.discriminator.drag_directions = ClawDragDirections();
  grasp::v1::ResultDetail detail;
  detail.set_triangles(true);
  AnalyzeResponse want, got;
  ASSERT_TRUE(
      Analyze(*Stub(PlainChannel(untiled.address())), AnalyzeRequestFor(wall, o, detail), &want)
          .ok());
  ASSERT_TRUE(
      Analyze(*Stub(PlainChannel(tiled.address())), AnalyzeRequestFor(wall, o, detail), &got).ok());
  ASSERT_GT(want.directions(0).graspable_triangle_count(), 1000u);
  EXPECT_EQ(Diff(want, got), "");
  EXPECT_EQ(Count(tiled.Logs(), " tiles="), 1u);
  EXPECT_EQ(Count(untiled.Logs(), " tiles="), 0u);
}

// A tile request made by the client library's encoder for tile 0 of a 2x2
// split of `wall`.
struct TileCase {
  PointPatch wall = RoughWall(40, 40, 3);
  TilePlan plan;
  AnalyzeRequest request;
  TileCase() {
    DiscriminatorOptions o;
    TilingOptions t;
    t.tile_count_x = t.tile_count_y = 2;
    plan = *PlanTiles(wall.points, o, t);
    request = api::EncodeTileRequest(wall.points, wall.origin, plan, 0);
  }
};

TEST(TileRequest, AnswersTheOwnedContactsOfItsTile) {
  ServerProcess server(CLAWPLAN_GRASP_SERVER, {"--workers", "1"});
  ASSERT_TRUE(server.ok());
  auto stub = Stub(PlainChannel(server.address()));
  const TileCase tc;
  AnalyzeResponse got;
  ASSERT_TRUE(Analyze(*stub, tc.request, &got).ok());
  const TilePoints& tile = tc.plan.tiles[0];
  std::vector<Eigen::Vector3d> local;
  for (std::uint32_t g : tile.global) local.push_back(tc.wall.points[g]);
  auto want = FindOwnedContacts(local, tile.core, tc.plan.tile_options);
  ASSERT_TRUE(want.ok());
  ASSERT_GT(want->contacts.size(), 50u);
  auto decoded = api::DecodeTileContacts(got.tile_contacts(), tile.global.size());
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  ASSERT_EQ(decoded->contacts.size(), want->contacts.size());
  for (std::size_t i = 0; i < want->contacts.size(); ++i) {
    EXPECT_EQ(decoded->contacts[i].triangle, want->contacts[i].triangle);
    EXPECT_EQ(decoded->contacts[i].centre, want->contacts[i].centre);
    EXPECT_EQ(decoded->contacts[i].normal, want->contacts[i].normal);
  }
  EXPECT_EQ(decoded->contactable_triangle_count, want->contactable_triangle_count);
  EXPECT_FALSE(got.has_roughness());
  EXPECT_NE(server.Logs().find("tile=yes"), std::string::npos);
}

TEST(TileRequest, MalformedTileRequestsAreInvalidArgumentNamingTheField) {
  ServerProcess server(CLAWPLAN_GRASP_SERVER, {"--workers", "1"});
  ASSERT_TRUE(server.ok());
  auto stub = Stub(PlainChannel(server.address()));
  const TileCase tc;
  struct Bad {
    std::string name;
    std::function<void(AnalyzeRequest&)> edit;
    std::string message;
  };
  const std::size_t n = tc.plan.tiles[0].global.size();
  const std::vector<Bad> cases = {
      {"short mask", [](AnalyzeRequest& r) { r.mutable_tile()->mutable_core_mask()->pop_back(); },
       "tile.core_mask: " + std::to_string((n + 7) / 8 - 1) + " bytes for " + std::to_string(n) +
           " points"},
      {"no core point",
       [](AnalyzeRequest& r) {
         std::string& m = *r.mutable_tile()->mutable_core_mask();
         m.assign(m.size(), '\0');
       },
       "tile.core_mask: no core point"},
      {"bit past the end",
       [n](AnalyzeRequest& r) {
         if (n % 8 == 0)
           r.mutable_tile()->mutable_core_mask()->push_back('\x01');
         else
           r.mutable_tile()->mutable_core_mask()->back() |= static_cast<char>(0x80);
       },
       "is set but the cloud has"},
      {"no footprint", [](AnalyzeRequest& r) { r.mutable_discriminator()->clear_footprint(); },
       "tile: needs discriminator.footprint"},
      {"with resample", [](AnalyzeRequest& r) { r.mutable_resample()->set_spacing_m(4e-6); },
       "tile: cannot be combined with resample"},
      {"with wall frame", [](AnalyzeRequest& r) { r.mutable_wall_frame()->set_estimate(true); },
       "tile: cannot be combined with wall_frame"},
      {"with plan", [](AnalyzeRequest& r) { r.mutable_plan(); },
       "tile: cannot be combined with plan"},
  };
  for (const Bad& b : cases) {
    AnalyzeRequest request = tc.request;
    b.edit(request);
    AnalyzeResponse response;
    const grpc::Status s = Analyze(*stub, request, &response);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << b.name;
    EXPECT_NE(s.error_message().find(b.message), std::string::npos)
        << b.name << ": " << s.error_message();
  }
  grasp::v1::PlanGraspRequest plan;
  *plan.mutable_analysis() = tc.request;
  grasp::v1::PlanGraspResponse plan_response;
  grpc::ClientContext context;
  SetTimeout(context, std::chrono::seconds(30));
  const grpc::Status s = stub->PlanGrasp(&context, plan, &plan_response);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(s.error_message().find("analysis.tile"), std::string::npos) << s.error_message();
}

// A server's answer is checked before the client merges it.
TEST(TileRequest, MalformedTileAnswersAreDataLoss) {
  ContactSet one;
  one.contacts.push_back(
      Contact{{0, 1, 2}, Eigen::Vector3d(1e-6, 0, 5e-6), Eigen::Vector3d(0, 0, 1)});
  one.contactable_triangle_count = 1;
  grasp::v1::TileContacts good;
  api::EncodeTileContacts(one, &good);
  ASSERT_TRUE(api::DecodeTileContacts(good, 3).ok());

  struct Bad {
    std::string name;
    std::function<void(grasp::v1::TileContacts&)> edit;
    std::size_t points;
    std::string message;
  };
  const std::vector<Bad> cases = {
      {"index past the tile", [](grasp::v1::TileContacts&) {}, 2, "need a < b < c < 2"},
      {"unsorted triangle", [](grasp::v1::TileContacts& t) { t.set_triangles(0, 2); }, 3,
       "need a < b < c"},
      {"short centre", [](grasp::v1::TileContacts& t) { t.mutable_centre_m()->RemoveLast(); }, 3,
       "need 3 of each per contact"},
      {"NaN normal",
       [](grasp::v1::TileContacts& t) {
         t.set_normal(1, std::numeric_limits<double>::quiet_NaN());
       },
       3, "non-finite"},
      {"wrong count", [](grasp::v1::TileContacts& t) { t.set_contactable_triangle_count(2); }, 3,
       "contactable_triangle_count 2 but 1"},
  };
  for (const Bad& b : cases) {
    grasp::v1::TileContacts t = good;
    b.edit(t);
    auto r = api::DecodeTileContacts(t, b.points);
    ASSERT_FALSE(r.ok()) << b.name;
    EXPECT_EQ(r.status().code(), StatusCode::kDataLoss) << b.name;
    EXPECT_NE(r.status().message().find(b.message), std::string::npos)
        << b.name << ": " << r.status().message();
  }
}

}  // namespace
}  // namespace clawplan::test_support
