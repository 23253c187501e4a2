// PlannerClient and AnalyzeStream against a real grasp_server on loopback:
// retries (unreachable server, a full queue), no retry where it is pointless,
// the total deadline, bearer tokens, and chunked streaming equal to Analyze
// (single patches and multi-scale planning units).
#include "clawplan/client/planner_client.h"

#include <signal.h>

#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include "api/plan_codec.h"
#include "api/request_codec.h"
#include "clawplan/claw/pose_planner.h"
#include "clawplan/client/analyze_stream.h"
#include "clawplan/pipeline/analysis.h"
#include "core/claw/claw_test_walls.h"
#include "support/server_process.h"
#include "support/temp_dir.h"
#include "support/test_certificates.h"
#include "support/wall_requests.h"
#include "unused_loopback_address.h"

namespace clawplan::client {
namespace {

using clawplan::test_support::AnalyzeRequestFor;
using clawplan::test_support::RoughWall;
using clawplan::test_support::ServerProcess;
using clawplan::test_support::UnusedLoopbackAddress;
using google::protobuf::util::MessageDifferencer;
using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

ClientOptions OptionsFor(const std::string& address) {
  ClientOptions o;
  o.address = address;
  o.deadline = std::chrono::seconds(60);
  o.initial_backoff = milliseconds(20);
  o.max_backoff = milliseconds(200);
  return o;
}

// `response` without its timings (Timings and each direction's grasp_s),
// for comparing two answers to the same request.
grasp::v1::AnalyzeResponse WithoutTimings(grasp::v1::AnalyzeResponse response) {
  response.clear_timings();
  for (grasp::v1::DirectionResult& d : *response.mutable_directions()) d.clear_grasp_s();
  return response;
}

std::unique_ptr<PlannerClient> MustConnect(const ClientOptions& o) {
  auto c = PlannerClient::Connect(o);
  EXPECT_TRUE(c.ok()) << c.status().ToString();
  return c.ok() ? std::move(c).value() : nullptr;
}

#define ASSERT_SERVER(server) ASSERT_TRUE((server).ok()) << (server).error()

TEST(PlannerClientRetryTest, UnreachableServerFailsUnavailableAfterMaxAttempts) {
  ClientOptions o = OptionsFor(UnusedLoopbackAddress());
  o.max_attempts = 4;
  o.initial_backoff = milliseconds(50);
  o.max_backoff = milliseconds(400);
  o.jitter = 0;
  o.deadline = std::chrono::seconds(5);
  auto client = MustConnect(o);
  ASSERT_NE(client, nullptr);
  const auto start = Clock::now();
  auto r = client->Analyze(AnalyzeRequestFor(RoughWall(10, 10, 3)));
  const double seconds = SecondsSince(start);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kUnavailable) << r.status().ToString();
  const ClientStats s = client->stats();
  EXPECT_EQ(s.calls, 1u);
  EXPECT_EQ(s.attempts, 4u);
  EXPECT_EQ(s.retries_unavailable, 3u);
  // Backoffs 50 + 100 + 200 ms were slept, and the whole is within the deadline.
  EXPECT_GE(seconds, 0.35);
  EXPECT_LT(seconds, 5.0);
}

TEST(PlannerClientRetryTest, TotalDeadlineBoundsTheRetries) {
  ClientOptions o = OptionsFor(UnusedLoopbackAddress());
  o.max_attempts = 1000;
  o.initial_backoff = milliseconds(50);
  o.max_backoff = milliseconds(100);
  o.deadline = milliseconds(800);
  auto client = MustConnect(o);
  ASSERT_NE(client, nullptr);
  const auto start = Clock::now();
  auto r = client->GetServerInfo();
  const double seconds = SecondsSince(start);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(r.status().code() == StatusCode::kUnavailable ||
              r.status().code() == StatusCode::kDeadlineExceeded)
      << r.status().ToString();
  EXPECT_LE(seconds, 0.8 + 0.25);
  EXPECT_GE(seconds, 0.5);  // it did keep trying for most of the budget
  EXPECT_LT(client->stats().attempts, 1000u);
  EXPECT_GT(client->stats().attempts, 3u);
}

TEST(PlannerClientRetryTest, InvalidArgumentIsNotRetried) {
  ServerProcess server(GRASP_SERVER, {"--workers", "1"});
  ASSERT_SERVER(server);
  ClientOptions o = OptionsFor(server.address());
  o.max_attempts = 10;
  o.initial_backoff = milliseconds(1000);  // a retry would show in the time
  auto client = MustConnect(o);
  ASSERT_NE(client, nullptr);
  grasp::v1::AnalyzeRequest request = AnalyzeRequestFor(RoughWall(10, 10, 3));
  request.mutable_cloud()->mutable_xyz_f64()->Truncate(6);  // two points
  const auto start = Clock::now();
  auto r = client->Analyze(request);
  ASSERT_FALSE(r.ok());
  EXPECT_LT(SecondsSince(start), 0.9);
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  // The server's message, unprefixed.
  EXPECT_EQ(r.status().message().rfind("cloud: 2 points", 0), 0u) << r.status().message();
  EXPECT_EQ(client->stats().attempts, 1u);
}

// A cloud beyond the server's max_points is a limit (FAILED_PRECONDITION),
// not a busy server: sent once, however many attempts are allowed.
TEST(PlannerClientRetryTest, OversizedCloudIsSentOnce) {
  ServerProcess server(GRASP_SERVER, {"--workers", "1", "--max-points", "100"});
  ASSERT_SERVER(server);
  ClientOptions o = OptionsFor(server.address());
  o.max_attempts = 4;
  o.initial_backoff = milliseconds(1);
  auto client = MustConnect(o);
  ASSERT_NE(client, nullptr);
  auto r = client->Analyze(AnalyzeRequestFor(RoughWall(20, 20, 3)));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kResourceExhausted);  // as --local says
  EXPECT_FALSE(r.status().retry_after());
  EXPECT_EQ(r.status().message().rfind("cloud: 400 points", 0), 0u) << r.status().message();
  EXPECT_EQ(client->stats().attempts, 1u);
  // The server saw one request, and said why it refused it.
  const auto until = Clock::now() + std::chrono::seconds(10);
  while (server.Logs().find("rpc=Analyze") == std::string::npos && Clock::now() < until) {
    std::this_thread::sleep_for(milliseconds(20));
  }
  const std::string logs = server.Logs();
  std::size_t calls = 0;
  for (std::size_t at = logs.find("rpc=Analyze"); at != std::string::npos;
       at = logs.find("rpc=Analyze", at + 1)) {
    ++calls;
  }
  EXPECT_EQ(calls, 1u) << logs;
  EXPECT_NE(logs.find("status=FAILED_PRECONDITION"), std::string::npos) << logs;
}

// A busy server's refusal says when to come back (100 ms pushback) and the
// client waits that long before each retry, even with no backoff of its own.
TEST(PlannerClientRetryTest, BusyRefusalsArePushedBackAndTheClientWaits) {
  ServerProcess server(GRASP_SERVER,
                       {"--workers", "1", "--queue", "0", "--threads-per-request", "1"});
  ASSERT_SERVER(server);
  // Occupies the only worker for seconds. The request is built first, so
  // that on a loaded machine the probes below wait only for its analysis.
  const grasp::v1::AnalyzeRequest large = AnalyzeRequestFor(RoughWall(700, 700, 3));
  std::atomic<bool> occupant_done{false};
  std::thread occupant([&] {
    ClientOptions o = OptionsFor(server.address());
    // A probe below may hold the only worker when the occupant arrives: it
    // then waits out the pushback and comes back, until it gets in.
    o.max_attempts = 20;
    auto client = PlannerClient::Connect(o);
    if (client.ok()) (void)(*client)->Analyze(large);
    occupant_done = true;
  });
  // Joined on every way out, failed assertions included.
  struct Joiner {
    std::thread& t;
    ~Joiner() {
      if (t.joinable()) t.join();
    }
  } joiner{occupant};
  const grasp::v1::AnalyzeRequest small = AnalyzeRequestFor(RoughWall(10, 10, 3));
  ClientOptions probe_options = OptionsFor(server.address());
  probe_options.max_attempts = 1;
  auto probe = MustConnect(probe_options);
  ASSERT_NE(probe, nullptr);
  bool busy = false;
  for (const auto until = Clock::now() + std::chrono::seconds(60);
       !busy && !occupant_done && Clock::now() < until;) {
    auto r = probe->Analyze(small);
    busy = !r.ok() && r.status().code() == StatusCode::kResourceExhausted;
    if (busy) {
      EXPECT_EQ(r.status().retry_after(), milliseconds(100));
    } else {
      std::this_thread::sleep_for(milliseconds(5));
    }
  }
  ASSERT_TRUE(busy) << "the occupant never filled the server (its analysis "
                    << (occupant_done ? "ended first)" : "did not start in 60 s)");

  ClientOptions o = OptionsFor(server.address());
  o.max_attempts = 3;
  o.initial_backoff = milliseconds(0);  // only the server's pushback can delay a retry
  o.max_backoff = milliseconds(0);
  o.jitter = 0;
  auto client = MustConnect(o);
  ASSERT_NE(client, nullptr);
  const auto start = Clock::now();
  auto r = client->Analyze(small);
  const double elapsed = SecondsSince(start);
  const ClientStats stats = client->stats();
  EXPECT_GE(stats.attempts, 2u) << r.status().ToString();
  EXPECT_EQ(stats.retries_resource_exhausted, stats.attempts - 1);
  EXPECT_GE(elapsed, 0.1 * static_cast<double>(stats.attempts - 1) - 0.005);
  if (!r.ok()) {
    EXPECT_EQ(r.status().code(), StatusCode::kResourceExhausted);
    EXPECT_TRUE(r.status().retry_after());
  }
  occupant.join();
}

TEST(PlannerClientRetryTest, FullQueueIsRetriedUntilEveryRequestSucceeds) {
  ServerProcess server(GRASP_SERVER, {"--workers", "1", "--queue", "0"});
  ASSERT_SERVER(server);
  const grasp::v1::AnalyzeRequest request = AnalyzeRequestFor(RoughWall(60, 60, 3));
  constexpr int kThreads = 6, kRequests = 3;

  // Flood(max_attempts): per thread, its own client; returns the successes
  // and adds up the clients' counters.
  auto flood = [&](int max_attempts, ClientStats& total) {
    std::atomic<int> ok{0}, exhausted{0};
    std::mutex mutex;
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
      threads.emplace_back([&] {
        ClientOptions o = OptionsFor(server.address());
        o.max_attempts = max_attempts;
        o.initial_backoff = milliseconds(10);
        o.max_backoff = milliseconds(100);
        auto client = PlannerClient::Connect(o);
        if (!client.ok()) return;
        for (int i = 0; i < kRequests; ++i) {
          auto r = (*client)->Analyze(request);
          if (r.ok())
            ++ok;
          else if (r.status().code() == StatusCode::kResourceExhausted)
            ++exhausted;
        }
        std::lock_guard<std::mutex> lock(mutex);
        const ClientStats s = (*client)->stats();
        total.attempts += s.attempts;
        total.retries_resource_exhausted += s.retries_resource_exhausted;
      });
    }
    for (auto& t : threads) t.join();
    return std::make_pair(ok.load(), exhausted.load());
  };

  ClientStats without_retries;
  const auto [ok1, exhausted1] = flood(1, without_retries);
  EXPECT_GT(exhausted1, 0) << "the flood did not fill the server";
  EXPECT_EQ(ok1 + exhausted1, kThreads * kRequests);

  ClientStats with_retries;
  const auto [ok2, exhausted2] = flood(200, with_retries);
  EXPECT_EQ(ok2, kThreads * kRequests);
  EXPECT_EQ(exhausted2, 0);
  EXPECT_GT(with_retries.retries_resource_exhausted, 0u);
  EXPECT_EQ(with_retries.attempts, kThreads * kRequests + with_retries.retries_resource_exhausted);
}

TEST(PlannerClientTest, BearerTokenIsSent) {
  ServerProcess server(GRASP_SERVER, {"--token", "s3cret"});
  ASSERT_SERVER(server);
  ClientOptions o = OptionsFor(server.address());
  auto anonymous = MustConnect(o);
  ASSERT_NE(anonymous, nullptr);
  auto refused = anonymous->Analyze(AnalyzeRequestFor(RoughWall(10, 10, 3)));
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(anonymous->stats().attempts, 1u) << "UNAUTHENTICATED must not be retried";

  o.token = "s3cret";
  auto client = MustConnect(o);
  ASSERT_NE(client, nullptr);
  auto r = client->Analyze(AnalyzeRequestFor(RoughWall(10, 10, 3)));
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  auto info = client->GetServerInfo();
  ASSERT_TRUE(info.ok()) << info.status().ToString();
  EXPECT_TRUE(info->auth_required());
}

TEST(PlannerClientTest, ServerInfoHealthAndAnalyzeEqualToLocal) {
  ServerProcess server(GRASP_SERVER, {"--workers", "2", "--queue", "3"});
  ASSERT_SERVER(server);
  auto client = MustConnect(OptionsFor(server.address()));
  ASSERT_NE(client, nullptr);

  auto info = client->GetServerInfo();
  ASSERT_TRUE(info.ok()) << info.status().ToString();
  EXPECT_FALSE(info->version().empty());
  EXPECT_EQ(info->worker_threads(), 2u);
  EXPECT_EQ(info->queue_capacity(), 3u);
  auto healthy = client->CheckHealth();
  ASSERT_TRUE(healthy.ok()) << healthy.status().ToString();
  EXPECT_TRUE(*healthy);

  const PointPatch wall = RoughWall(30, 30, 3);
  AnalysisOptions options;
  options.discriminator.drag_directions = ClawDragDirections();
  grasp::v1::ResultDetail detail;
  detail.set_triangles(true);
  auto remote = client->Analyze(api::EncodeAnalyzeRequest(wall, options, detail));
  ASSERT_TRUE(remote.ok()) << remote.status().ToString();
  auto local = RunAnalysis(wall, options);
  ASSERT_TRUE(local.ok()) << local.status().ToString();
  ASSERT_EQ(remote->directions_size(), 4);
  EXPECT_EQ(remote->contactable_triangle_count(),
            local->discrimination.summary.contactable_triangles);
  for (int k = 0; k < 4; ++k) {
    const auto& points = local->discrimination.directions[k].graspable_points;
    EXPECT_EQ(std::vector<std::uint32_t>(remote->directions(k).graspable_point_indices().begin(),
                                         remote->directions(k).graspable_point_indices().end()),
              points);
  }
}

TEST(PlannerClientTest, TlsAndMutualTls) {
  const clawplan::test_support::TempDir dir;
  const clawplan::test_support::TestCertificates pki =
      clawplan::test_support::MakeTestCertificates(dir.path());
  if (pki.openssl_missing) GTEST_SKIP() << pki.error;
  ASSERT_TRUE(pki.error.empty()) << pki.error;
  {
    ServerProcess server(GRASP_SERVER,
                         {"--tls-cert", pki.server_cert, "--tls-key", pki.server_key});
    ASSERT_SERVER(server);
    ClientOptions o = OptionsFor(server.address());
    o.max_attempts = 1;
    o.deadline = std::chrono::seconds(5);
    auto plaintext = MustConnect(o);
    EXPECT_FALSE(plaintext->GetServerInfo().ok()) << "plaintext client on a TLS port";
    o.tls_root_ca_file = pki.ca_cert;
    auto tls = MustConnect(o);
    auto info = tls->GetServerInfo();
    ASSERT_TRUE(info.ok()) << info.status().ToString();
    EXPECT_TRUE(info->tls());
    auto analysed = tls->Analyze(AnalyzeRequestFor(RoughWall(10, 10, 3)));
    EXPECT_TRUE(analysed.ok()) << analysed.status().ToString();
    o.tls_server_name = "localhost";  // the certificate names both
    EXPECT_TRUE(MustConnect(o)->CheckHealth().ok());
  }
  {
    ServerProcess server(GRASP_SERVER, {"--tls-cert", pki.server_cert, "--tls-key", pki.server_key,
                                        "--tls-client-ca", pki.ca_cert});
    ASSERT_SERVER(server);
    ClientOptions o = OptionsFor(server.address());
    o.max_attempts = 1;
    o.deadline = std::chrono::seconds(5);
    o.tls_root_ca_file = pki.ca_cert;
    EXPECT_FALSE(MustConnect(o)->GetServerInfo().ok()) << "no client certificate";
    o.tls_client_cert_file = pki.client_cert;
    o.tls_client_key_file = pki.client_key;
    auto info = MustConnect(o)->GetServerInfo();
    EXPECT_TRUE(info.ok()) << info.status().ToString();
  }
}

TEST(PlannerClientTest, OversizedRequestFailsAtOnceWithoutACall) {
  ClientOptions o = OptionsFor(UnusedLoopbackAddress());
  o.max_message_bytes = 64 * 1024;
  auto client = MustConnect(o);
  ASSERT_NE(client, nullptr);
  auto r = client->Analyze(AnalyzeRequestFor(RoughWall(100, 100, 3)));  // 240 kB of doubles
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kResourceExhausted);
  EXPECT_NE(r.status().message().find("max_message_bytes"), std::string::npos);
  EXPECT_EQ(client->stats().attempts, 0u);
}

TEST(AnalyzeStreamTest, ChunkedPatchGivesTheSameAnswerAsAnalyze) {
  ServerProcess server(GRASP_SERVER, {"--workers", "1"});
  ASSERT_SERVER(server);
  auto client = MustConnect(OptionsFor(server.address()));
  ASSERT_NE(client, nullptr);
  const PointPatch wall = RoughWall(448, 448, 3);  // 200,704 points
  grasp::v1::ResultDetail detail;
  detail.set_triangles(true);
  const grasp::v1::AnalyzeRequest request = AnalyzeRequestFor(wall, AnalysisOptions(), detail);

  auto direct = client->Analyze(request);
  ASSERT_TRUE(direct.ok()) << direct.status().ToString();

  StreamOptions so;
  so.chunk_points = 50'000;
  auto stream = client->OpenStream(so);
  ASSERT_TRUE(stream.ok()) << stream.status().ToString();
  ASSERT_TRUE((*stream)->Send(42, request).ok());
  EXPECT_EQ((*stream)->chunks_sent(), 5u);  // 4 x 50,000 + 704
  auto result = (*stream)->Receive();
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_EQ(result->sequence_id(), 42u);
  ASSERT_TRUE(PatchStatus(*result).ok()) << PatchStatus(*result).ToString();
  EXPECT_EQ(result->response().points_received(), wall.size());
  std::string diff;
  MessageDifferencer differencer;
  differencer.ReportDifferencesToString(&diff);
  EXPECT_TRUE(
      differencer.Compare(WithoutTimings(direct.value()), WithoutTimings(result->response())))
      << diff;
  EXPECT_TRUE((*stream)->Finish().ok());
  auto end = (*stream)->Receive();
  EXPECT_EQ(end.status().code(), StatusCode::kOutOfRange);
}

TEST(AnalyzeStreamTest, AnswersComeInOrderAndAPatchErrorDoesNotEndTheStream) {
  ServerProcess server(GRASP_SERVER, {"--workers", "2"});
  ASSERT_SERVER(server);
  auto client = MustConnect(OptionsFor(server.address()));
  ASSERT_NE(client, nullptr);
  std::mutex mutex;
  std::vector<grasp::v1::PatchResult> results;
  StreamOptions so;
  so.chunk_points = 300;
  auto stream = client->OpenStream(so, [&](grasp::v1::PatchResult r) {
    std::lock_guard<std::mutex> lock(mutex);
    results.push_back(std::move(r));
  });
  ASSERT_TRUE(stream.ok());
  std::map<std::uint64_t, std::uint64_t> expected_points;
  for (std::uint64_t id = 1; id <= 5; ++id) {
    const PointPatch wall = RoughWall(20 + id, 20, id);
    grasp::v1::AnalyzeRequest request =
        api::EncodeAnalyzeRequest(wall, AnalysisOptions(), {}, /*use_float=*/id == 4);
    if (id == 3) request.mutable_cloud()->mutable_xyz_f64()->Truncate(6);
    expected_points[id] = id == 3 ? 2 : wall.size();
    ASSERT_TRUE((*stream)->Send(id, std::move(request)).ok());
  }
  // Malformed locally: refused before anything is sent; the stream goes on.
  grasp::v1::AnalyzeRequest bad;
  bad.mutable_cloud()->add_xyz_f64(1.0);
  const std::uint64_t chunks_before = (*stream)->chunks_sent();
  EXPECT_EQ((*stream)->Send(6, bad).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ((*stream)->chunks_sent(), chunks_before);

  ASSERT_TRUE((*stream)->Finish().ok());
  ASSERT_EQ(results.size(), 5u);
  for (std::uint64_t id = 1; id <= 5; ++id) {
    const grasp::v1::PatchResult& r = results[id - 1];
    EXPECT_EQ(r.sequence_id(), id);
    if (id == 3) {
      EXPECT_EQ(PatchStatus(r).code(), StatusCode::kInvalidArgument);
      EXPECT_NE(r.status_message().find("2 points"), std::string::npos) << r.status_message();
    } else {
      EXPECT_TRUE(PatchStatus(r).ok()) << PatchStatus(r).ToString();
      EXPECT_EQ(r.response().points_received(), expected_points[id]);
    }
  }
  EXPECT_EQ((*stream)->Send(7, AnalyzeRequestFor(RoughWall(10, 10, 3))).code(),
            StatusCode::kUnavailable);
}

TEST(AnalyzeStreamTest, ServerGoneEndsTheStreamWithUnavailable) {
  auto server = std::make_unique<ServerProcess>(GRASP_SERVER, std::vector<std::string>{});
  ASSERT_SERVER(*server);
  auto client = MustConnect(OptionsFor(server->address()));
  ASSERT_NE(client, nullptr);
  auto stream = client->OpenStream(StreamOptions());
  ASSERT_TRUE(stream.ok());
  ASSERT_TRUE((*stream)->Send(1, AnalyzeRequestFor(RoughWall(10, 10, 3))).ok());
  auto first = (*stream)->Receive();
  ASSERT_TRUE(first.ok()) << first.status().ToString();
  server->SignalAndWait(SIGKILL, std::chrono::seconds(5));
  // Writes may still be buffered; the stream's end says what happened.
  for (std::uint64_t id = 2; id < 50; ++id) {
    if (!(*stream)->Send(id, AnalyzeRequestFor(RoughWall(10, 10, 3))).ok()) break;
  }
  const Status final_status = (*stream)->Finish();
  EXPECT_EQ(final_status.code(), StatusCode::kUnavailable) << final_status.ToString();
  EXPECT_EQ((*stream)->Send(99, AnalyzeRequestFor(RoughWall(10, 10, 3))).code(),
            StatusCode::kUnavailable);
}

TEST(AnalyzeStreamTest, MillionPointPatchPassesTheDefaultMessageLimits) {
  // 1e6 points (24 MB of doubles) in one Analyze message and as a stream of
  // chunks, cropped on the server to a small window so the analysis is quick.
  ServerProcess server(GRASP_SERVER, {"--workers", "1"});
  ASSERT_SERVER(server);
  auto client = MustConnect(OptionsFor(server.address()));
  ASSERT_NE(client, nullptr);
  const PointPatch wall = RoughWall(1000, 1000, 3);
  AnalysisOptions options;
  options.crop = Rect{-40e-6, 40e-6, -40e-6, 40e-6};
  options.compute_roughness = false;
  const grasp::v1::AnalyzeRequest request = api::EncodeAnalyzeRequest(wall, options, {});
  auto r = client->Analyze(request);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->points_received(), 1'000'000u);
  EXPECT_LT(r->points_analysed(), 1000u);

  auto stream = client->OpenStream(StreamOptions());
  ASSERT_TRUE(stream.ok());
  ASSERT_TRUE((*stream)->Send(1, request).ok());
  auto s = (*stream)->Receive();
  ASSERT_TRUE(s.ok()) << s.status().ToString();
  ASSERT_TRUE(PatchStatus(*s).ok()) << PatchStatus(*s).ToString();
  EXPECT_EQ(s->response().points_received(), 1'000'000u);
  EXPECT_EQ(s->response().points_analysed(), r->points_analysed());
  EXPECT_TRUE((*stream)->Finish().ok());
}

// A multi-scale planning unit (tests/core/claw/multiscale_planner_test.cc's
// scene): a flat 1 mm claw-scale grid at 24 µm (1849 points) with the plan
// option for SmallClaw (60 µm stroke), and a 97 x 97 texture patch at 4 µm
// (9409 points) in its middle; the cloud in floats or doubles, the patch in
// doubles.
grasp::v1::AnalyzeRequest PlanningUnit(bool cloud_float = false) {
  AnalysisOptions analysis;
  analysis.compute_roughness = false;
  PointPatch coarse = claw_test_walls::FlatClawScale(43, 24e-6);
  coarse.origin = {0.25, 0.5, 0.0625};
  PointPatch fine = claw_test_walls::FineTexture(22);
  fine.origin = coarse.origin;
  grasp::v1::AnalyzeRequest r = api::EncodeAnalyzeRequest(coarse, analysis, {}, cloud_float);
  api::AddFinePatches({{"texture", std::move(fine)}}, /*use_float=*/false, &r);
  ClawModel claw = claw_test_walls::SmallClaw();
  claw.stroke_m = 60e-6;
  PosePlannerOptions search;
  search.top_k = 12;
  search.return_infeasible = true;
  search.nms_min_distance_m = kNoMinimumSeparation;
  *r.mutable_claw() = api::EncodeClawModel(claw);
  *r.mutable_plan() = api::EncodePoseSearch(search);
  return r;
}

TEST(AnalyzeStreamTest, ChunkedPlanningUnitGivesTheSamePosesAsAnalyze) {
  ServerProcess server(GRASP_SERVER, {"--workers", "1", "--threads-per-request", "2"});
  ASSERT_SERVER(server);
  auto client = MustConnect(OptionsFor(server.address()));
  ASSERT_NE(client, nullptr);
  const grasp::v1::AnalyzeRequest request = PlanningUnit();
  auto direct = client->Analyze(request);
  ASSERT_TRUE(direct.ok()) << direct.status().ToString();
  ASSERT_GT(direct->poses_size(), 0);
  ASSERT_EQ(direct->plan_summary().fine_patches(), 1u);

  StreamOptions so;
  so.chunk_points = 1000;
  auto stream = client->OpenStream(so);
  ASSERT_TRUE(stream.ok()) << stream.status().ToString();
  ASSERT_TRUE((*stream)->Send(5, request).ok());
  EXPECT_EQ((*stream)->chunks_sent(), 2u + 10u);  // 1849 cloud points, 9409 patch points
  auto result = (*stream)->Receive();
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_EQ(result->sequence_id(), 5u);
  ASSERT_TRUE(PatchStatus(*result).ok()) << PatchStatus(*result).ToString();
  const grasp::v1::AnalyzeResponse& streamed = result->response();
  EXPECT_EQ(streamed.points_received(), 1849u);
  ASSERT_EQ(streamed.poses_size(), direct->poses_size());
  for (int i = 0; i < direct->poses_size(); ++i) {
    std::string diff;
    MessageDifferencer differencer;
    differencer.ReportDifferencesToString(&diff);
    EXPECT_TRUE(differencer.Compare(direct->poses(i), streamed.poses(i))) << "pose " << i << diff;
  }
  EXPECT_EQ(streamed.no_pose_reason(), direct->no_pose_reason());
  const grasp::v1::PlanSummary& s = streamed.plan_summary();
  EXPECT_EQ(s.fine_patches(), 1u);
  EXPECT_EQ(s.fine_patch_points(), 9409u);
  EXPECT_EQ(s.fine_patch_contacts(), direct->plan_summary().fine_patch_contacts());
  EXPECT_EQ(s.feasible_poses(), direct->plan_summary().feasible_poses());
  EXPECT_TRUE((*stream)->Finish().ok());
}

TEST(AnalyzeStreamTest, MixedPrecisionPlanningUnitIsRefusedBySend) {
  ServerProcess server(GRASP_SERVER, {"--workers", "1"});
  ASSERT_SERVER(server);
  auto client = MustConnect(OptionsFor(server.address()));
  ASSERT_NE(client, nullptr);
  auto stream = client->OpenStream(StreamOptions());
  ASSERT_TRUE(stream.ok()) << stream.status().ToString();
  const Status refused = (*stream)->Send(1, PlanningUnit(/*cloud_float=*/true));
  EXPECT_EQ(refused.code(), StatusCode::kInvalidArgument) << refused.ToString();
  EXPECT_EQ(refused.message().rfind("fine_patches[0].cloud: points in double but the planning "
                                    "unit started in float",
                                    0),
            0u)
      << refused.message();
  EXPECT_EQ((*stream)->chunks_sent(), 0u);
  // The stream goes on.
  ASSERT_TRUE((*stream)->Send(2, AnalyzeRequestFor(RoughWall(10, 10, 3))).ok());
  auto result = (*stream)->Receive();
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_EQ(result->sequence_id(), 2u);
  EXPECT_TRUE(PatchStatus(*result).ok()) << PatchStatus(*result).ToString();
  EXPECT_TRUE((*stream)->Finish().ok());
}

}  // namespace
}  // namespace clawplan::client
