// grasp_server's /metrics end to end: the real binary with
// --metrics-listen 127.0.0.1:0, a known set of calls through the generated
// stub, and the scraped counters compared with exactly those calls. Also
// the endpoint's errors (an address in use, IPv6) and metrics being off
// by default.
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "grpc_channels.h"
#include "http_get.h"
#include "prometheus_text.h"
#include "support/command_run.h"
#include "support/server_process.h"
#include "support/wall_requests.h"

namespace clawplan::test_support {
namespace {

using grasp::v1::AnalyzeRequest;
using grasp::v1::AnalyzeResponse;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string& ServerBinary() {
  static const std::string path = CLAWPLAN_GRASP_SERVER;
  return path;
}

constexpr char kToken[] = "metrics-test-token";
const std::string kBearer = std::string("Bearer ") + kToken;

PrometheusSamples Scrape(const ServerProcess& server) {
  const HttpResponse r = HttpGet(server.metrics_address(), "/metrics");
  EXPECT_EQ(r.status, 200) << r.error << r.headers;
  PrometheusSamples samples(r.body);
  EXPECT_TRUE(samples.ok()) << samples.error();
  return samples;
}

// Scrapes until `done` holds for the samples or `timeout` passes.
bool ScrapeUntil(const ServerProcess& server,
                 const std::function<bool(const PrometheusSamples&)>& done, milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (done(Scrape(server))) return true;
    std::this_thread::sleep_for(milliseconds(20));
  }
  return false;
}

// The change of sample (name, labels) from `before` to `after` (a sample
// not yet exported counts as 0 before).
double Delta(const PrometheusSamples& before, const PrometheusSamples& after,
             const std::string& name, const Labels& labels = {}) {
  const std::optional<double> b = before.Value(name, labels);
  const std::optional<double> a = after.Value(name, labels);
  EXPECT_TRUE(a.has_value()) << name << " missing after the calls";
  return a.value_or(0) - b.value_or(0);
}

grpc::Status CallAnalyze(grasp::v1::GraspPlanner::Stub& stub, const AnalyzeRequest& request,
                         AnalyzeResponse* response) {
  grpc::ClientContext context;
  SetTimeout(context, seconds(60));
  context.AddMetadata("authorization", kBearer);
  return stub.Analyze(&context, request, response);
}

grpc::Status CallServerInfo(grasp::v1::GraspPlanner::Stub& stub, bool with_token) {
  grpc::ClientContext context;
  SetTimeout(context, seconds(10));
  if (with_token) context.AddMetadata("authorization", kBearer);
  grasp::v1::ServerInfo info;
  return stub.GetServerInfo(&context, grasp::v1::GetServerInfoRequest(), &info);
}

AnalyzeRequest BadRadius(AnalyzeRequest request) {
  request.mutable_discriminator()->set_hook_radius_m(-1);
  return request;
}

// One stream of two one-chunk patches (the second one bad); the points
// analysed by the good one.
std::uint64_t StreamTwoPatches(grasp::v1::GraspPlanner::Stub& stub, const AnalyzeRequest& good) {
  grpc::ClientContext context;
  SetTimeout(context, seconds(60));
  context.AddMetadata("authorization", kBearer);
  auto stream = stub.StreamAnalyze(&context);
  const AnalyzeRequest requests[] = {good, BadRadius(good)};
  for (std::uint64_t seq = 0; seq < 2; ++seq) {
    grasp::v1::PatchChunk chunk;
    chunk.set_sequence_id(seq);
    chunk.set_last(true);
    *chunk.mutable_request() = requests[seq];
    EXPECT_TRUE(stream->Write(chunk));
  }
  stream->WritesDone();
  std::uint64_t analysed = 0;
  grasp::v1::PatchResult result;
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(stream->Read(&result));
    EXPECT_EQ(result.status_code(), i == 0 ? 0 : grpc::StatusCode::INVALID_ARGUMENT)
        << result.status_message();
    if (i == 0) analysed = result.response().points_analysed();
  }
  const grpc::Status end = stream->Finish();
  EXPECT_TRUE(end.ok()) << end.error_message();
  return analysed;
}

TEST(ServerMetrics, CountersMoveByExactlyTheCallsMade) {
  // One worker and no queue, so that a second analysis is refused as busy.
  ServerProcess server(ServerBinary(),
                       {"--metrics-listen", "127.0.0.1:0", "--token", kToken, "--workers", "1",
                        "--queue", "0", "--compute-threads", "2"});
  ASSERT_TRUE(server.ok()) << server.error();
  ASSERT_NE(server.metrics_address(), server.address());
  auto stub = Stub(PlainChannel(server.address()));

  const PrometheusSamples before = Scrape(server);
  EXPECT_EQ(before.Value("clawplan_build_info", {{"version", CLAWPLAN_EXPECTED_VERSION}}), 1);
  EXPECT_EQ(before.Value("clawplan_workers"), 1);
  EXPECT_EQ(before.Value("clawplan_queue_capacity"), 0);
  EXPECT_EQ(before.Value("clawplan_compute_threads"), 2);
  EXPECT_EQ(before.Value("clawplan_compute_threads_lent"), 0);

  const AnalyzeRequest small = AnalyzeRequestFor(RoughWall(20, 20));  // 400 points
  const AnalyzeRequest tiny = AnalyzeRequestFor(RoughWall(10, 10));   // 100 points
  std::uint64_t analysed = 0;
  for (int i = 0; i < 3; ++i) {
    AnalyzeResponse response;
    const grpc::Status s = CallAnalyze(*stub, small, &response);
    ASSERT_TRUE(s.ok()) << s.error_message();
    analysed += response.points_analysed();
  }
  for (int i = 0; i < 2; ++i) {
    AnalyzeResponse response;
    EXPECT_EQ(CallAnalyze(*stub, BadRadius(tiny), &response).error_code(),
              grpc::StatusCode::INVALID_ARGUMENT);
  }
  EXPECT_TRUE(CallServerInfo(*stub, true).ok());
  EXPECT_EQ(CallServerInfo(*stub, false).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  analysed += StreamTwoPatches(*stub, tiny);

  // Busy: a long analysis (62,500 points, r/s = 10: seconds of work) holds
  // the one worker, seen through the in-flight gauge; a second is refused;
  // then the long one is cancelled.
  AnalyzeRequest slow = AnalyzeRequestFor(RoughWall(250, 250));
  slow.mutable_discriminator()->set_hook_radius_m(40e-6);
  grpc::ClientContext slow_context;
  SetTimeout(slow_context, seconds(120));
  slow_context.AddMetadata("authorization", kBearer);
  grpc::Status slow_status;
  std::thread slow_call([&] {
    AnalyzeResponse response;
    slow_status = stub->Analyze(&slow_context, slow, &response);
  });
  const bool holding = ScrapeUntil(
      server,
      [](const PrometheusSamples& s) { return s.Value("clawplan_analyses_in_flight") == 1; },
      seconds(30));
  EXPECT_TRUE(holding) << "the long analysis never showed in clawplan_analyses_in_flight";
  if (holding) {
    AnalyzeResponse response;
    const grpc::Status busy = CallAnalyze(*stub, small, &response);
    EXPECT_EQ(busy.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << busy.error_message();
  }
  slow_context.TryCancel();
  slow_call.join();
  EXPECT_EQ(slow_status.error_code(), grpc::StatusCode::CANCELLED) << slow_status.error_message();
  // The server counts the cancelled call once its analysis has stopped.
  EXPECT_TRUE(ScrapeUntil(
      server,
      [](const PrometheusSamples& s) {
        return s.Value("clawplan_requests_total", {{"method", "Analyze"}, {"code", "CANCELLED"}})
                   .value_or(0) == 1;
      },
      seconds(20)));

  const PrometheusSamples after = Scrape(server);
  const auto requests = [&](const char* method, const char* code) {
    return Delta(before, after, "clawplan_requests_total", {{"method", method}, {"code", code}});
  };
  EXPECT_EQ(requests("Analyze", "OK"), 3);
  EXPECT_EQ(requests("Analyze", "INVALID_ARGUMENT"), 2);
  EXPECT_EQ(requests("Analyze", "RESOURCE_EXHAUSTED"), 1);
  EXPECT_EQ(requests("Analyze", "CANCELLED"), 1);
  EXPECT_EQ(requests("GetServerInfo", "OK"), 1);
  EXPECT_EQ(requests("GetServerInfo", "UNAUTHENTICATED"), 1);
  EXPECT_EQ(requests("StreamAnalyzePatch", "OK"), 1);
  EXPECT_EQ(requests("StreamAnalyzePatch", "INVALID_ARGUMENT"), 1);
  EXPECT_EQ(requests("StreamAnalyze", "OK"), 1);
  // Nothing else was counted (the scrapes and the health service are not).
  EXPECT_EQ(after.Sum("clawplan_requests_total") - before.Sum("clawplan_requests_total"), 12);

  const auto refusals = [&](const char* reason) {
    return Delta(before, after, "clawplan_refusals_total", {{"reason", reason}});
  };
  EXPECT_EQ(refusals("busy"), 1);
  EXPECT_EQ(refusals("auth"), 1);
  EXPECT_EQ(refusals("shutdown"), 0);
  EXPECT_EQ(refusals("limit"), 0);

  const auto calls = [&](const char* method) {
    return Delta(before, after, "clawplan_request_duration_seconds_count", {{"method", method}});
  };
  EXPECT_EQ(calls("Analyze"), 7);
  EXPECT_EQ(calls("GetServerInfo"), 2);
  EXPECT_EQ(calls("StreamAnalyzePatch"), 2);
  EXPECT_EQ(calls("StreamAnalyze"), 1);
  EXPECT_EQ(calls("PlanGrasp"), 0);

  // Stages: 8 requests were admitted and decoded (3 + 2 Analyze, the long
  // one, 2 patches), 5 analysed (the bad radius fails in decoding), 4 OK
  // answers encoded; the busy refusal never waited in a queue.
  const auto stage = [&](const char* name) {
    return Delta(before, after, "clawplan_stage_duration_seconds_count", {{"stage", name}});
  };
  EXPECT_EQ(stage("queue"), 8);
  EXPECT_EQ(stage("decode"), 8);
  EXPECT_EQ(stage("analysis"), 5);
  EXPECT_EQ(stage("encode"), 4);
  EXPECT_EQ(stage("discriminate"), 4);
  EXPECT_EQ(stage("plan"), 0);

  // Points: every request read (3 x 400, 2 x 100, 2 x 100 in the stream,
  // 62,500 and the refused 400), and those the OK answers analysed.
  EXPECT_EQ(Delta(before, after, "clawplan_points_received_total"), 64'500);
  EXPECT_EQ(Delta(before, after, "clawplan_points_analysed_total"), analysed);
  EXPECT_EQ(analysed, 3u * 400 + 100);

  EXPECT_EQ(after.Value("clawplan_analyses_in_flight"), 0);
  EXPECT_EQ(after.Value("clawplan_requests_queued"), 0);
}

TEST(ServerMetrics, ServesOnlyMetricsAsPrometheusText) {
  ServerProcess server(ServerBinary(), {"--metrics-listen", "127.0.0.1:0"});
  ASSERT_TRUE(server.ok()) << server.error();
  const HttpResponse metrics = HttpGet(server.metrics_address(), "/metrics");
  ASSERT_EQ(metrics.status, 200) << metrics.error;
  EXPECT_NE(metrics.headers.find("Content-Type: text/plain"), std::string::npos) << metrics.headers;
  EXPECT_NE(metrics.body.find("# TYPE clawplan_requests_total counter"), std::string::npos);
  EXPECT_EQ(HttpGet(server.metrics_address(), "/").status, 404);
  EXPECT_EQ(HttpGet(server.metrics_address(), "/../etc/passwd").status / 100, 4);
  EXPECT_NE(server.Logs().find("metrics=" + server.metrics_address()), std::string::npos)
      << server.Logs();
}

// civetweb's listener polls in 2 s quanta (a scrape starts a new one);
// MetricsEndpoint wakes it, so a SIGTERM right after a scrape still exits
// in well under that.
TEST(ServerMetrics, StopsPromptlyAfterAScrape) {
  ServerProcess server(ServerBinary(), {"--metrics-listen", "127.0.0.1:0"});
  ASSERT_TRUE(server.ok()) << server.error();
  ASSERT_EQ(HttpGet(server.metrics_address(), "/metrics").status, 200);
  const auto start = std::chrono::steady_clock::now();
  const int status = server.SignalAndWait(SIGTERM, seconds(10));
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_LT(took, 1.0);
}

TEST(ServerMetrics, OffByDefault) {
  ServerProcess server(ServerBinary(), {});
  ASSERT_TRUE(server.ok()) << server.error();
  EXPECT_TRUE(server.metrics_address().empty());
  EXPECT_NE(server.Logs().find("metrics=off"), std::string::npos) << server.Logs();
}

// A metrics address that cannot be served stops the start, before the
// gRPC port opens: exit 1 naming the flag, nothing on stdout.
TEST(ServerMetrics, AnAddressThatCannotBeServedIsAStartError) {
  ServerProcess first(ServerBinary(), {"--metrics-listen", "127.0.0.1:0"});
  ASSERT_TRUE(first.ok()) << first.error();
  const auto start = [](const std::string& metrics) {
    // `timeout`: a server that wrongly started is stopped, not waited for.
    return RunCommand("timeout 20 '" + ServerBinary() +
                      "' --listen 127.0.0.1:0 --metrics-listen '" + metrics + "'");
  };
  CommandRun r = start(first.metrics_address());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("grasp_server: --metrics-listen: cannot serve metrics on " +
                       first.metrics_address()),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("in use"), std::string::npos) << r.err;

  r = start("[::1]:0");  // Debian 12's civetweb has no IPv6
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("--metrics-listen: cannot serve metrics on [::1]:0: IPv6"),
            std::string::npos)
      << r.err;

  r = start("192.0.2.1:9090");  // TEST-NET-1: no interface of this machine
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("--metrics-listen: cannot serve metrics on 192.0.2.1:9090: cannot bind"),
            std::string::npos)
      << r.err;

  r = RunCommand("'" + ServerBinary() + "' --metrics-listen 9090");  // syntax: exit 2
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--metrics-listen: '9090' is not HOST:PORT"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace clawplan::test_support
