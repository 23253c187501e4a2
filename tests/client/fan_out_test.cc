// FanOutAnalysis against three real grasp_servers on loopback behind
// gRPC's client-side round_robin: a scan fanned out
// in tiles returns exactly what one server answers for the whole scan, the
// tiles spread over all three servers, and killing one server mid-run costs
// retries, not exactness.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include "api/request_codec.h"
#include "api/response_codec.h"
#include "clawplan/client/fan_out_analysis.h"
#include "clawplan/discriminator/discriminator_3d.h"
#include "support/server_process.h"
#include "support/wall_requests.h"

namespace clawplan::client {
namespace {

using clawplan::test_support::AnalyzeRequestFor;
using clawplan::test_support::RoughWall;
using clawplan::test_support::ServerProcess;
using google::protobuf::util::MessageDifferencer;

// Everything but timings and the work counters (which a fan-out sums over
// tiles, halos included): counts, every direction's points, triangles,
// details and coordinates, roughness, effective parameters.
grasp::v1::AnalyzeResponse Comparable(grasp::v1::AnalyzeResponse r) {
  r.clear_timings();
  r.clear_stats();
  r.clear_threads();
  for (grasp::v1::DirectionResult& d : *r.mutable_directions()) d.clear_grasp_s();
  return r;
}

std::string Diff(const grasp::v1::AnalyzeResponse& want, const grasp::v1::AnalyzeResponse& got) {
  std::string report;
  MessageDifferencer d;
  d.ReportDifferencesToString(&report);
  d.Compare(Comparable(want), Comparable(got));
  return report.substr(0, 2000);
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

struct Fixture {
  PointPatch wall = RoughWall(300, 300, 11);  // 90,000 points, 1.2 x 1.2 mm
  AnalysisOptions options;
  grasp::v1::ResultDetail detail;
  Fixture() {
    options.discriminator.drag_directions = ClawDragDirections();
    detail.set_point_coordinates(true);
    detail.set_triangles(true);
    detail.set_triangle_details(true);
  }
};

ClientOptions RoundRobin(const std::vector<const ServerProcess*>& servers) {
  ClientOptions o;
  o.address = "ipv4:";
  for (std::size_t i = 0; i < servers.size(); ++i) {
    o.address += (i ? "," : "") + servers[i]->address();
  }
  o.load_balancing = "round_robin";
  o.deadline = std::chrono::seconds(120);
  o.initial_backoff = std::chrono::milliseconds(20);
  o.max_backoff = std::chrono::milliseconds(200);
  return o;
}

grasp::v1::AnalyzeResponse OneServer(const ServerProcess& server, const Fixture& f) {
  ClientOptions o;
  o.address = server.address();
  auto client = PlannerClient::Connect(o);
  EXPECT_TRUE(client.ok());
  auto r = (*client)->Analyze(AnalyzeRequestFor(f.wall, f.options, f.detail));
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  return r.ok() ? *r : grasp::v1::AnalyzeResponse();
}

TEST(FanOutTest, ThreeServersRoundRobinEqualOneServerOnTheWholeScan) {
  const Fixture f;
  ServerProcess a(GRASP_SERVER, {"--workers", "1"}), b(GRASP_SERVER, {"--workers", "1"}),
      c(GRASP_SERVER, {"--workers", "1"});
  ASSERT_TRUE(a.ok() && b.ok() && c.ok()) << a.error() << b.error() << c.error();
  const grasp::v1::AnalyzeResponse want = OneServer(a, f);
  ASSERT_GT(want.directions(0).graspable_point_count(), 1000u);
  ASSERT_TRUE(want.has_roughness());

  auto client = PlannerClient::Connect(RoundRobin({&a, &b, &c}));
  ASSERT_TRUE(client.ok());
  FanOutOptions fan;
  fan.tile_points = 5000;  // ~18 tiles
  fan.max_in_flight = 3;
  FanOutSummary summary;
  auto report = FanOutAnalysis(**client, f.wall, f.options, fan, &summary);
  ASSERT_TRUE(report.ok()) << report.status().ToString();
  grasp::v1::AnalyzeResponse got;
  api::EncodeAnalyzeResponse(*report, f.options, f.detail, &got);
  EXPECT_EQ(Diff(want, got), "");
  EXPECT_EQ(got.contact_count(), want.contact_count());

  EXPECT_GE(summary.tiles, 12);
  EXPECT_GT(summary.tile_points, f.wall.size());  // halos
  EXPECT_EQ(summary.tiles_by_server.size(), 3u);
  int answered = 0;
  for (const auto& [peer, tiles] : summary.tiles_by_server) {
    EXPECT_GE(tiles, 2) << peer;
    answered += tiles;
  }
  EXPECT_EQ(answered, summary.tiles);
  // And from the servers' side: each logged tile calls (a call is logged
  // just after its answer is sent: give the last ones a moment).
  for (const ServerProcess* s : {&a, &b, &c}) {
    const std::string peer = "ipv4:" + s->address();
    const std::size_t want_calls = static_cast<std::size_t>(summary.tiles_by_server[peer]);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (Count(s->Logs(), "tile=yes") < want_calls && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_EQ(Count(s->Logs(), "tile=yes"), want_calls) << s->address();
  }
  std::printf("fan-out: %d tiles, %zu points sent for %zu, %.3f s, retries %llu\n", summary.tiles,
              summary.tile_points, f.wall.size(), summary.contacts_s,
              static_cast<unsigned long long>(summary.retries));
}

TEST(FanOutTest, KillingOneOfThreeServersMidRunKeepsTheResultExact) {
  const Fixture f;
  ServerProcess a(GRASP_SERVER, {"--workers", "1"}), b(GRASP_SERVER, {"--workers", "1"});
  // The victim logs "admitted" (debug) when a call starts, so the test can
  // kill it while it is working on a tile.
  ServerProcess victim(GRASP_SERVER, {"--workers", "1", "--log-level", "debug"});
  ASSERT_TRUE(a.ok() && b.ok() && victim.ok());
  const grasp::v1::AnalyzeResponse want = OneServer(a, f);

  auto client = PlannerClient::Connect(RoundRobin({&a, &b, &victim}));
  ASSERT_TRUE(client.ok());
  FanOutOptions fan;
  fan.tile_points = 2500;  // ~36 tiles
  fan.max_in_flight = 3;

  std::atomic<bool> stop{false}, killed{false};
  std::thread killer([&] {
    while (!stop) {
      const std::string logs = victim.Logs();
      // Two tiles answered, and another one admitted and not yet answered.
      // (The server logs a call before its answer reaches the client: after
      // one logged tile the client may not have that answer yet; by the
      // second, the first one's has long arrived.)
      const std::size_t started = Count(logs, "admitted=yes rpc=Analyze");
      const std::size_t finished = Count(logs, "tile=yes");
      if (finished >= 2 && started > finished) {
        victim.SignalAndWait(SIGKILL, std::chrono::seconds(5));
        killed = true;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  FanOutSummary summary;
  auto report = FanOutAnalysis(**client, f.wall, f.options, fan, &summary);
  stop = true;
  killer.join();
  ASSERT_TRUE(killed) << "the victim never had a tile in flight";
  ASSERT_TRUE(report.ok()) << report.status().ToString();
  grasp::v1::AnalyzeResponse got;
  api::EncodeAnalyzeResponse(*report, f.options, f.detail, &got);
  EXPECT_EQ(Diff(want, got), "");
  EXPECT_GE(summary.retries, 1u);
  int answered = 0;
  for (const auto& [peer, tiles] : summary.tiles_by_server) answered += tiles;
  EXPECT_EQ(answered, summary.tiles);
  EXPECT_EQ(summary.tiles_by_server.count("ipv4:" + victim.address()) == 1, true);
  std::printf("killed one of three: %d tiles, retries %llu, by server:", summary.tiles,
              static_cast<unsigned long long>(summary.retries));
  for (const auto& [peer, tiles] : summary.tiles_by_server)
    std::printf(" %s=%d", peer.c_str(), tiles);
  std::printf("\n");
}

TEST(FanOutTest, ATileThatKeepsFailingFailsTheWholeAnalysisNamingTheTile) {
  const Fixture f;
  ServerProcess only(GRASP_SERVER, {"--workers", "1", "--max-points", "3000"});
  ASSERT_TRUE(only.ok());
  ClientOptions o = RoundRobin({&only});
  // The tiles arrive together at one worker: some are refused as busy
  // first, which is retried; the limit never is, so it is what remains.
  o.max_attempts = 4;
  auto client = PlannerClient::Connect(o);
  ASSERT_TRUE(client.ok());
  FanOutOptions fan;
  fan.tile_points = 20000;  // tiles larger than the server's --max-points
  auto report = FanOutAnalysis(**client, f.wall, f.options, fan);
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.status().code(), StatusCode::kResourceExhausted);
  EXPECT_NE(report.status().message().find("tile "), std::string::npos)
      << report.status().message();
  EXPECT_NE(report.status().message().find("more than the limit of 3000"), std::string::npos)
      << report.status().message();
}

TEST(FanOutTest, BadFanOutOptionsAreRejectedBeforeAnyCall) {
  ClientOptions o;
  o.address = "127.0.0.1:1";
  auto client = PlannerClient::Connect(o);
  ASSERT_TRUE(client.ok());
  const Fixture f;
  FanOutOptions small;
  small.tile_points = 10;
  auto r = FanOutAnalysis(**client, f.wall, f.options, small);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("tile_points"), std::string::npos);
  FanOutOptions none;
  none.max_in_flight = 0;
  r = FanOutAnalysis(**client, f.wall, f.options, none);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("max_in_flight"), std::string::npos);
  o.load_balancing = "least_loaded";
  auto bad = PlannerClient::Connect(o);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("load_balancing"), std::string::npos);
}

}  // namespace
}  // namespace clawplan::client
