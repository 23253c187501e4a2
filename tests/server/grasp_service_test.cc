// grasp_server end to end: the real binary on a loopback port
// (ServerProcess), called through the generated stub.
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/request_codec.h"
#include "clawplan/discriminator/discriminator_3d.h"
#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "grpc_channels.h"
#include "health_reflection_calls.h"
#include "local_answer.h"
#include "process_cpu_time.h"
#include "support/command_run.h"
#include "support/server_process.h"
#include "support/temp_dir.h"
#include "support/test_certificates.h"
#include "support/wall_requests.h"

namespace clawplan::test_support {
namespace {

using grasp::v1::AnalyzeRequest;
using grasp::v1::AnalyzeResponse;
using grasp::v1::PatchChunk;
using grasp::v1::PatchResult;
using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = std::chrono::steady_clock;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The grasp_server binary under test (CMake passes its path).
const std::string& ServerBinary() {
  static const std::string path = CLAWPLAN_GRASP_SERVER;
  return path;
}

#define START_SERVER(var, ...)                    \
  ServerProcess var(ServerBinary(), __VA_ARGS__); \
  ASSERT_TRUE(var.ok()) << var.error()

grpc::Status CallAnalyze(grasp::v1::GraspPlanner::Stub& stub, const AnalyzeRequest& request,
                         AnalyzeResponse* response, milliseconds timeout = seconds(60),
                         const std::string& authorization = "") {
  grpc::ClientContext context;
  SetTimeout(context, timeout);
  if (!authorization.empty()) context.AddMetadata("authorization", authorization);
  return stub.Analyze(&context, request, response);
}

grpc::Status CallServerInfo(grasp::v1::GraspPlanner::Stub& stub, grasp::v1::ServerInfo* info,
                            const std::string& authorization = "",
                            milliseconds timeout = seconds(10)) {
  grpc::ClientContext context;
  SetTimeout(context, timeout);
  if (!authorization.empty()) context.AddMetadata("authorization", authorization);
  return stub.GetServerInfo(&context, grasp::v1::GetServerInfoRequest(), info);
}

std::string Diff(const AnalyzeResponse& a, const AnalyzeResponse& b) {
  google::protobuf::util::MessageDifferencer differ;
  std::string report;
  differ.ReportDifferencesToString(&report);
  return differ.Compare(a, b) ? "" : report.substr(0, 2000);
}

// Waits until `predicate(server logs)` holds or `timeout` passes.
bool WaitForLogs(const ServerProcess& server,
                 const std::function<bool(const std::string&)>& predicate, milliseconds timeout) {
  const auto end = Clock::now() + timeout;
  while (Clock::now() < end) {
    if (predicate(server.Logs())) return true;
    std::this_thread::sleep_for(milliseconds(20));
  }
  return predicate(server.Logs());
}

int Count(const std::string& haystack, const std::string& needle) {
  int n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos;
       at = haystack.find(needle, at + 1)) {
    ++n;
  }
  return n;
}

// ---------------------------------------------------------------------------
// Analyze

TEST(ServiceAnalyze, RemoteEqualsLocalOnARoughWall) {
  START_SERVER(server, {"--max-points", "20000"});
  auto stub = Stub(PlainChannel(server.address()));
  const PointPatch wall = RoughWall(120, 120);
  AnalysisOptions options;
  options.discriminator.drag_directions = ClawDragDirections();
  grasp::v1::ResultDetail detail;
  detail.set_triangles(true);
  detail.set_point_coordinates(true);

  AnalyzeResponse remote;
  const grpc::Status status = CallAnalyze(*stub, AnalyzeRequestFor(wall, options, detail), &remote);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_GT(remote.timings().decode_s(), 0);
  EXPECT_GT(remote.timings().encode_s(), 0);
  EXPECT_GE(remote.timings().queue_s(), 0);
  EXPECT_GT(remote.timings().total_s(), 0);
  ASSERT_EQ(remote.directions_size(), 4);
  std::uint64_t graspable = 0;
  for (const auto& d : remote.directions()) graspable += d.graspable_point_count();
  EXPECT_GT(graspable, 0u) << "a wall without graspable points tests little";

  std::optional<AnalyzeResponse> local = LocalAnswer(wall, options, detail);
  ASSERT_TRUE(local.has_value());
  ClearRunDependentFields(remote);
  ClearRunDependentFields(*local);
  EXPECT_EQ(Diff(remote, *local), "");
}

TEST(ServiceAnalyze, RemoteEqualsLocalWithFrameCropAndResample) {
  START_SERVER(server, {});
  auto stub = Stub(PlainChannel(server.address()));
  const PointPatch wall = RoughWall(100, 100, 11);
  AnalysisOptions options;
  options.estimate_wall_frame = true;
  options.crop = Rect{-150e-6, 150e-6, -150e-6, 150e-6};
  ResampleOptions resample;
  resample.spacing_m = 5e-6;
  options.resample = resample;
  options.discriminator.hook_radius_m = 20e-6;
  options.discriminator.theta_min_rad = 30 * M_PI / 180;
  grasp::v1::ResultDetail detail;
  detail.set_analysed_cloud(true);

  AnalyzeResponse remote;
  const grpc::Status status = CallAnalyze(*stub, AnalyzeRequestFor(wall, options, detail), &remote);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_TRUE(remote.has_wall_frame());
  EXPECT_TRUE(remote.has_resample());
  std::optional<AnalyzeResponse> local = LocalAnswer(wall, options, detail);
  ASSERT_TRUE(local.has_value());
  ClearRunDependentFields(remote);
  ClearRunDependentFields(*local);
  EXPECT_EQ(Diff(remote, *local), "");
}

struct BadCase {
  std::string name;
  std::function<void(AnalyzeRequest&)> mutate;
  grpc::StatusCode code;
  std::vector<std::string> message_parts;  // each must appear in the message
};

TEST(ServiceAnalyze, BadInputsGiveTheirCodeAndNameTheField) {
  START_SERVER(server, {"--max-points", "20000"});
  auto stub = Stub(PlainChannel(server.address()));
  const AnalyzeRequest base = AnalyzeRequestFor(RoughWall(20, 20));  // 400 points
  using C = grpc::StatusCode;
  auto cloud = [](AnalyzeRequest& r) { return r.mutable_cloud(); };
  auto disc = [](AnalyzeRequest& r) { return r.mutable_discriminator(); };
  const std::vector<BadCase> cases = {
      {"empty cloud",
       [&](AnalyzeRequest& r) { cloud(r)->clear_xyz_f64(); },
       C::INVALID_ARGUMENT,
       {"cloud", "empty"}},
      {"two points",
       [&](AnalyzeRequest& r) {
         cloud(r)->mutable_xyz_f64()->Truncate(6);
         cloud(r)->set_width(0);
         cloud(r)->set_height(0);
       },
       C::INVALID_ARGUMENT,
       {"cloud", "at least 3"}},
      {"NaN coordinate",
       [&](AnalyzeRequest& r) { cloud(r)->set_xyz_f64(3 * 5 + 1, kNaN); },
       C::INVALID_ARGUMENT,
       {"cloud.xyz_f64", "point 5"}},
      {"Inf coordinate",
       [&](AnalyzeRequest& r) { cloud(r)->set_xyz_f64(3 * 7 + 2, kInf); },
       C::INVALID_ARGUMENT,
       {"cloud.xyz_f64", "point 7"}},
      {"float NaN",
       [&](AnalyzeRequest& r) {
         for (double v : r.cloud().xyz_f64()) cloud(r)->add_xyz(static_cast<float>(v));
         cloud(r)->clear_xyz_f64();
         cloud(r)->set_xyz(3 * 9, std::numeric_limits<float>::quiet_NaN());
       },
       C::INVALID_ARGUMENT,
       {"cloud.xyz", "point 9"}},
      {"length not a multiple of 3",
       [&](AnalyzeRequest& r) { cloud(r)->add_xyz_f64(0.0); },
       C::INVALID_ARGUMENT,
       {"cloud.xyz_f64", "multiple of 3"}},
      {"both precisions",
       [&](AnalyzeRequest& r) {
         for (int i = 0; i < 9; ++i) cloud(r)->add_xyz(0);
       },
       C::INVALID_ARGUMENT,
       {"cloud.xyz", "not both"}},
      {"organized size mismatch",
       [&](AnalyzeRequest& r) { cloud(r)->set_width(19); },
       C::INVALID_ARGUMENT,
       {"cloud.width", "cloud.height"}},
      {"hook radius 0",
       [&](AnalyzeRequest& r) { disc(r)->set_hook_radius_m(0); },
       C::INVALID_ARGUMENT,
       {"discriminator.hook_radius_m"}},
      {"hook radius < 0",
       [&](AnalyzeRequest& r) { disc(r)->set_hook_radius_m(-1e-5); },
       C::INVALID_ARGUMENT,
       {"discriminator.hook_radius_m"}},
      {"hook radius NaN",
       [&](AnalyzeRequest& r) { disc(r)->set_hook_radius_m(kNaN); },
       C::INVALID_ARGUMENT,
       {"discriminator.hook_radius_m"}},
      {"theta_min 90",
       [&](AnalyzeRequest& r) { disc(r)->set_theta_min_deg(90); },
       C::INVALID_ARGUMENT,
       {"discriminator.theta_min_deg"}},
      {"theta_min < 0",
       [&](AnalyzeRequest& r) { disc(r)->set_theta_min_deg(-1); },
       C::INVALID_ARGUMENT,
       {"discriminator.theta_min_deg"}},
      {"theta_min NaN",
       [&](AnalyzeRequest& r) { disc(r)->set_theta_min_deg(kNaN); },
       C::INVALID_ARGUMENT,
       {"discriminator.theta_min_deg"}},
      {"zero direction",
       [&](AnalyzeRequest& r) {
         disc(r)->clear_drag_directions();
         disc(r)->add_drag_directions();
       },
       C::INVALID_ARGUMENT,
       {"discriminator.drag_directions[0]"}},
      {"non-finite direction",
       [&](AnalyzeRequest& r) {
         grasp::v1::Vec3* d = disc(r)->add_drag_directions();
         d->set_x(kInf);
       },
       C::INVALID_ARGUMENT,
       {"discriminator.drag_directions[1]"}},
      {"tolerance too large",
       [&](AnalyzeRequest& r) { disc(r)->set_tolerance(1); },
       C::INVALID_ARGUMENT,
       {"discriminator.tolerance"}},
      {"inverted crop",
       [&](AnalyzeRequest& r) {
         r.mutable_crop()->set_x_min_m(1);
         r.mutable_crop()->set_x_max_m(0);
         r.mutable_crop()->set_y_max_m(1);
       },
       C::INVALID_ARGUMENT,
       {"crop"}},
      {"resample spacing 0",
       [&](AnalyzeRequest& r) { r.mutable_resample()->set_spacing_m(0); },
       C::INVALID_ARGUMENT,
       {"resample.spacing_m"}},
      {"resample spacing < 0",
       [&](AnalyzeRequest& r) { r.mutable_resample()->set_spacing_m(-4e-6); },
       C::INVALID_ARGUMENT,
       {"resample.spacing_m"}},
      {"resample beyond the point limit",
       [&](AnalyzeRequest& r) { r.mutable_resample()->set_spacing_m(1e-8); },
       C::FAILED_PRECONDITION,
       {"resample"}},
      {"more points than the limit",
       [&](AnalyzeRequest& r) { r = AnalyzeRequestFor(RoughWall(150, 150)); },
       C::FAILED_PRECONDITION,
       {"22500", "20000"}},
      {"unknown resample method",
       [&](AnalyzeRequest& r) {
         r.mutable_resample()->set_spacing_m(5e-6);
         r.mutable_resample()->set_method(static_cast<grasp::v1::ResampleMethod>(42));
       },
       C::INVALID_ARGUMENT,
       {"resample.method", "42"}},
      {"unknown frame kind",
       [&](AnalyzeRequest& r) {
         cloud(r)->mutable_frame()->set_kind(static_cast<grasp::v1::FrameKind>(9));
       },
       C::INVALID_ARGUMENT,
       {"cloud.frame.kind", "9"}},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    AnalyzeRequest request = base;
    c.mutate(request);
    AnalyzeResponse response;
    const grpc::Status status = CallAnalyze(*stub, request, &response, seconds(30));
    EXPECT_EQ(status.error_code(), c.code) << status.error_message();
    for (const std::string& part : c.message_parts) {
      EXPECT_NE(status.error_message().find(part), std::string::npos)
          << "'" << part << "' not in: " << status.error_message();
    }
    // google.rpc.Status details: one BadRequest field violation naming the
    // field the message starts with; no RetryInfo (retrying cannot help).
    google::rpc::Status details;
    ASSERT_TRUE(details.ParseFromString(status.error_details())) << status.error_message();
    EXPECT_EQ(details.code(), static_cast<int>(c.code));
    EXPECT_EQ(details.message(), status.error_message());
    ASSERT_EQ(details.details_size(), 1) << status.error_message();
    google::rpc::BadRequest bad;
    ASSERT_TRUE(details.details(0).UnpackTo(&bad)) << details.details(0).type_url();
    ASSERT_EQ(bad.field_violations_size(), 1);
    const std::string& field = bad.field_violations(0).field();
    EXPECT_FALSE(field.empty());
    EXPECT_EQ(status.error_message().rfind(field, 0), 0u)
        << field << " / " << status.error_message();
    EXPECT_EQ(bad.field_violations(0).description(), status.error_message());
  }
  // The server logged each one and still answers.
  AnalyzeResponse ok;
  EXPECT_TRUE(CallAnalyze(*stub, base, &ok).ok());
  EXPECT_GE(Count(server.Logs(), "status=INVALID_ARGUMENT"), 20);
}

TEST(ServiceAnalyze, DeadlineStopsTheWorkPromptly) {
  START_SERVER(server, {});
  auto stub = Stub(PlainChannel(server.address()));
  // Few bytes, much work: 62,500 points (1.5 MB, quick to send even on a
  // loaded machine) with a 40 µm hook tip on a 4 µm grid (r/s = 10: about
  // 5 s of analysis on two cores).
  AnalyzeRequest request = AnalyzeRequestFor(RoughWall(250, 250));
  request.mutable_discriminator()->set_hook_radius_m(40e-6);
  // 50 ms: expires while the request is still in transit or decoding;
  // 1 s: expires in the middle of the analysis.
  for (const milliseconds deadline : {milliseconds(50), milliseconds(1000)}) {
    SCOPED_TRACE(deadline.count());
    const auto start = Clock::now();
    AnalyzeResponse response;
    const grpc::Status status = CallAnalyze(*stub, request, &response, deadline);
    const auto elapsed = Clock::now() - start;
    EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << status.error_message();
    EXPECT_LT(elapsed, deadline + milliseconds(500));

    // A server that kept working would burn about 1 CPU-second in the next
    // 0.5 s (two analysis threads). One that stops still finishes the step
    // it is in (copying a tile, building its radius grid: up to ~0.2 s of
    // CPU on a loaded machine) before its next cancellation poll.
    const double cpu0 = ProcessCpuSeconds(server.pid());
    std::this_thread::sleep_for(milliseconds(500));
    const double cpu1 = ProcessCpuSeconds(server.pid());
    ASSERT_GE(cpu0, 0);
    EXPECT_LE(cpu1 - cpu0, 0.3) << "the server kept working after the deadline";
  }
  // The analysis that had started stopped part-way and logged it. Which of
  // the two the server saw first is a race it cannot control: its own
  // deadline (DEADLINE_EXCEEDED) or the client's cancellation when the
  // client's deadline fired (CANCELLED). The header carries the remaining
  // time rounded up and the server counts from when the headers arrived, so
  // on a loaded machine the client's clock can run out first.
  EXPECT_TRUE(WaitForLogs(
      server,
      [](const std::string& logs) {
        std::istringstream lines(logs);
        for (std::string line; std::getline(lines, line);) {
          if (line.find("rpc=Analyze") == std::string::npos) continue;
          const bool stopped = line.find("status=DEADLINE_EXCEEDED") != std::string::npos ||
                               line.find("status=CANCELLED") != std::string::npos;
          if (stopped && line.find("cancelled during") != std::string::npos) return true;
        }
        return false;
      },
      seconds(3)))
      << server.Logs();
}

// A hostile frame_id (terminal escapes, 1 MB) reaches the log escaped and
// bounded; --log-format json gives one JSON object a line, times in UTC.
TEST(ServiceLog, ClientStringsAreEscapedAndJsonLinesParse) {
  for (const std::string format : {"text", "json"}) {
    SCOPED_TRACE(format);
    START_SERVER(server, {"--log-format", format});
    auto stub = Stub(PlainChannel(server.address()));
    AnalyzeRequest request = AnalyzeRequestFor(RoughWall(20, 20));
    request.mutable_cloud()->mutable_frame()->set_frame_id("\x1b]0;owned\x07\x1b[2J\r\n" +
                                                           std::string(1 << 20, 'f'));
    AnalyzeResponse response;
    ASSERT_TRUE(CallAnalyze(*stub, request, &response).ok());
    ASSERT_TRUE(WaitForLogs(
        server, [](const std::string& logs) { return logs.find("Analyze") != std::string::npos; },
        seconds(10)));
    const std::string logs = server.Logs();
    EXPECT_EQ(logs.find('\x1b'), std::string::npos);
    EXPECT_EQ(logs.find('\x07'), std::string::npos);
    EXPECT_EQ(logs.find('\r'), std::string::npos);
    EXPECT_LT(logs.size(), 8192u);  // not the megabyte
    EXPECT_NE(logs.find("more bytes)"), std::string::npos);
    std::istringstream lines(logs);
    int records = 0;
    for (std::string line; std::getline(lines, line);) {
      if (format == "json") {
        const nlohmann::json j = nlohmann::json::parse(line);  // throws (fails) if not JSON
        const std::string time = j["time"];
        EXPECT_EQ(time.back(), 'Z') << line;
        if (j.contains("rpc")) {
          ++records;
          EXPECT_EQ(j["rpc"], "Analyze");
          EXPECT_EQ(j["status"], "OK");
          EXPECT_EQ(j["points"], 400);
        } else {
          EXPECT_TRUE(j.contains("message")) << line;
        }
      } else {
        // 2026-12-17T07:30:00.123Z info ...
        ASSERT_GT(line.size(), 24u);
        EXPECT_EQ(line[23], 'Z') << line;
        if (line.find("rpc=Analyze") != std::string::npos) ++records;
      }
    }
    EXPECT_EQ(records, 1) << logs;
  }
}

TEST(ServiceAnalyze, FloodIsRefusedWhileHealthStaysServing) {
  START_SERVER(server, {"--workers", "1", "--queue", "1", "--threads-per-request", "1"});
  auto channel = PlainChannel(server.address());
  auto stub = Stub(channel);
  const AnalyzeRequest request = AnalyzeRequestFor(RoughWall(300, 300));
  constexpr int kCalls = 8;
  std::vector<grpc::Status> statuses(kCalls);
  std::vector<std::string> pushback(kCalls);
  std::vector<std::thread> callers;
  for (int i = 0; i < kCalls; ++i) {
    callers.emplace_back([&, i] {
      AnalyzeResponse response;
      grpc::ClientContext context;
      SetTimeout(context, seconds(60));
      statuses[i] = stub->Analyze(&context, request, &response);
      const auto& trailers = context.GetServerTrailingMetadata();
      if (auto it = trailers.find("grpc-retry-pushback-ms"); it != trailers.end()) {
        pushback[i] = std::string(it->second.data(), it->second.size());
      }
    });
  }
  std::this_thread::sleep_for(milliseconds(150));
  grpc::Status health_status;
  EXPECT_EQ(HealthCheck(channel, "", &health_status), 1) << health_status.error_message();
  for (std::thread& t : callers) t.join();
  int ok = 0, exhausted = 0;
  for (int i = 0; i < kCalls; ++i) {
    const grpc::Status& s = statuses[i];
    if (s.ok()) ++ok;
    if (s.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED) {
      ++exhausted;
      EXPECT_NE(s.error_message().find("--workers 1"), std::string::npos) << s.error_message();
      // Retryable, and the server says when: RetryInfo and the pushback
      // trailer (100 ms, kBusyRetryAfter), no field violation.
      EXPECT_EQ(pushback[i], "100");
      google::rpc::Status details;
      ASSERT_TRUE(details.ParseFromString(s.error_details()));
      ASSERT_EQ(details.details_size(), 1);
      google::rpc::RetryInfo retry;
      ASSERT_TRUE(details.details(0).UnpackTo(&retry)) << details.details(0).type_url();
      EXPECT_EQ(retry.retry_delay().seconds(), 0);
      EXPECT_EQ(retry.retry_delay().nanos(), 100'000'000);
    } else {
      EXPECT_EQ(pushback[i], "");
    }
  }
  EXPECT_GE(ok, 1);
  EXPECT_GE(exhausted, 1);
  EXPECT_EQ(ok + exhausted, kCalls);
  EXPECT_EQ(HealthCheck(channel), 1);
}

TEST(ServiceAnalyze, SigtermLetsInFlightCallsFinish) {
  START_SERVER(server, {"--workers", "2", "--threads-per-request", "1", "--log-level", "debug"});
  auto stub = Stub(PlainChannel(server.address()));
  const AnalyzeRequest request = AnalyzeRequestFor(RoughWall(300, 300));
  std::vector<grpc::Status> statuses(2);
  std::vector<AnalyzeResponse> responses(2);
  std::vector<std::thread> callers;
  for (int i = 0; i < 2; ++i) {
    callers.emplace_back([&, i] { statuses[i] = CallAnalyze(*stub, request, &responses[i]); });
  }
  ASSERT_TRUE(WaitForLogs(
      server, [](const std::string& logs) { return Count(logs, "admitted=yes rpc=Analyze") >= 2; },
      seconds(20)))
      << server.Logs();
  const int exit_status = server.SignalAndWait(SIGTERM, seconds(30));
  for (std::thread& t : callers) t.join();
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(statuses[i].ok()) << statuses[i].error_message();
    EXPECT_EQ(responses[i].points_analysed(), 90000u);
  }
  ASSERT_NE(exit_status, -1) << "the server did not exit";
  EXPECT_TRUE(WIFEXITED(exit_status));
  EXPECT_EQ(WEXITSTATUS(exit_status), 0);
  EXPECT_NE(server.Logs().find("shutting down"), std::string::npos);
}

// A long analysis (1e6 points on one thread: seconds) in flight when the
// server is signalled; returns the call's status and the seconds from the
// first signal to the call's end. `signals` are sent in order.
struct Interrupted {
  grpc::Status status;
  double seconds_after_signal = 0;
  int exit_status = -1;
};
Interrupted InterruptLongCall(const std::vector<std::string>& args,
                              const std::vector<int>& signals) {
  Interrupted out;
  std::vector<std::string> all = {"--threads-per-request", "1", "--log-level", "debug"};
  all.insert(all.end(), args.begin(), args.end());
  ServerProcess server(ServerBinary(), all);
  EXPECT_TRUE(server.ok()) << server.error();
  if (!server.ok()) return out;
  auto stub = Stub(PlainChannel(server.address()));
  const AnalyzeRequest request = AnalyzeRequestFor(RoughWall(1000, 1000));
  Clock::time_point ended;
  std::thread caller([&] {
    AnalyzeResponse response;
    out.status = CallAnalyze(*stub, request, &response);
    ended = Clock::now();
  });
  EXPECT_TRUE(WaitForLogs(
      server, [](const std::string& logs) { return Count(logs, "admitted=yes rpc=Analyze") >= 1; },
      seconds(20)));
  const auto signalled = Clock::now();
  for (std::size_t i = 0; i + 1 < signals.size(); ++i) {
    kill(server.pid(), signals[i]);
    std::this_thread::sleep_for(milliseconds(100));
  }
  out.exit_status = server.SignalAndWait(signals.back(), seconds(30));
  caller.join();
  out.seconds_after_signal = std::chrono::duration<double>(ended - signalled).count();
  return out;
}

TEST(ServiceAnalyze, ShutdownGraceExpiryCancelsAndExitsZero) {
  const Interrupted r = InterruptLongCall({"--shutdown-grace-s", "0.3"}, {SIGTERM});
  EXPECT_FALSE(r.status.ok());
  EXPECT_LT(r.seconds_after_signal, 2.0);
  ASSERT_NE(r.exit_status, -1);
  EXPECT_TRUE(WIFEXITED(r.exit_status) && WEXITSTATUS(r.exit_status) == 0) << r.exit_status;
}

TEST(ServiceAnalyze, SecondSignalCancelsAtOnce) {
  const Interrupted r = InterruptLongCall({"--shutdown-grace-s", "60"}, {SIGTERM, SIGINT});
  EXPECT_EQ(r.status.error_code(), grpc::StatusCode::UNAVAILABLE) << r.status.error_message();
  EXPECT_LT(r.seconds_after_signal, 2.0);
  ASSERT_NE(r.exit_status, -1);
  EXPECT_TRUE(WIFEXITED(r.exit_status) && WEXITSTATUS(r.exit_status) == 0) << r.exit_status;
}

// ---------------------------------------------------------------------------
// GetServerInfo, health, reflection

TEST(ServiceInfo, ReportsTheFlags) {
  START_SERVER(server, {"--workers", "3", "--queue", "5", "--max-points", "123456",
                        "--max-message-bytes", "2000000", "--threads-per-request", "1"});
  auto stub = Stub(PlainChannel(server.address()));
  grasp::v1::ServerInfo info;
  const grpc::Status status = CallServerInfo(*stub, &info);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(info.version(), CLAWPLAN_EXPECTED_VERSION);
  EXPECT_EQ(info.max_points(), 123456u);
  EXPECT_EQ(info.max_message_bytes(), 2000000u);
  EXPECT_EQ(info.worker_threads(), 3u);
  EXPECT_EQ(info.queue_capacity(), 5u);
  EXPECT_FALSE(info.auth_required());
  EXPECT_FALSE(info.tls());
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(
      info.defaults(), api::DefaultDiscriminatorParams()));
  EXPECT_EQ(info.defaults().theta_min_deg(), 40);
}

TEST(ServiceInfo, MessageLimitIsEnforced) {
  START_SERVER(server, {"--max-message-bytes", "100000"});
  auto stub = Stub(PlainChannel(server.address()));
  AnalyzeResponse response;
  const grpc::Status status = CallAnalyze(*stub, AnalyzeRequestFor(RoughWall(100, 100)), &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << status.error_message();
}

TEST(ServiceInfo, HealthAndReflectionAnswer) {
  START_SERVER(server, {});
  auto channel = PlainChannel(server.address());
  EXPECT_EQ(HealthCheck(channel, ""), 1);
  EXPECT_EQ(HealthCheck(channel, "grasp.v1.GraspPlanner"), 1);
  grpc::Status unknown;
  EXPECT_FALSE(HealthCheck(channel, "no.such.Service", &unknown).has_value());
  EXPECT_EQ(unknown.error_code(), grpc::StatusCode::NOT_FOUND);
  const std::string services = ReflectionListServices(channel);
  EXPECT_NE(services.find("grasp.v1.GraspPlanner"), std::string::npos);
  EXPECT_NE(services.find("grpc.health.v1.Health"), std::string::npos);
}

// ---------------------------------------------------------------------------
// Authentication and TLS

TEST(ServiceAuth, TokenIsRequiredOnEveryGraspPlannerCall) {
  START_SERVER(server, {"--token", "s3cret-token"});
  auto channel = PlainChannel(server.address());
  auto stub = Stub(channel);
  const AnalyzeRequest request = AnalyzeRequestFor(RoughWall(20, 20));
  for (const std::string& bad :
       {std::string(), std::string("Bearer wrong"), std::string("Bearer s3cret-toke"),
        std::string("Basic s3cret-token"), std::string("Bearer s3cret-token2")}) {
    SCOPED_TRACE("authorization: '" + bad + "'");
    AnalyzeResponse response;
    EXPECT_EQ(CallAnalyze(*stub, request, &response, seconds(10), bad).error_code(),
              grpc::StatusCode::UNAUTHENTICATED);
    grasp::v1::ServerInfo info;
    EXPECT_EQ(CallServerInfo(*stub, &info, bad).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  }
  AnalyzeResponse response;
  EXPECT_TRUE(CallAnalyze(*stub, request, &response, seconds(30), "bearer s3cret-token").ok());
  const grpc::Status ok =
      CallAnalyze(*stub, request, &response, seconds(30), "Bearer s3cret-token");
  EXPECT_TRUE(ok.ok()) << ok.error_message();
  EXPECT_EQ(response.points_analysed(), 400u);
  grasp::v1::ServerInfo info;
  ASSERT_TRUE(CallServerInfo(*stub, &info, "Bearer s3cret-token").ok());
  EXPECT_TRUE(info.auth_required());

  {  // StreamAnalyze too.
    grpc::ClientContext context;
    SetTimeout(context, seconds(10));
    auto stream = stub->StreamAnalyze(&context);
    PatchResult result;
    EXPECT_FALSE(stream->Read(&result));
    EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::UNAUTHENTICATED);
  }
  // Health checks are exempt on purpose (probes carry no credentials).
  EXPECT_EQ(HealthCheck(channel), 1);
}

TEST(ServiceAuth, TokenFromAFile) {
  TempDir dir;
  WriteFile(dir.File("token"), "from-a-file\n");
  START_SERVER(server, {"--token-file", dir.File("token")});
  auto stub = Stub(PlainChannel(server.address()));
  grasp::v1::ServerInfo info;
  EXPECT_EQ(CallServerInfo(*stub, &info).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_TRUE(CallServerInfo(*stub, &info, "Bearer from-a-file").ok());
}

class ServiceTls : public ::testing::Test {
 protected:
  void SetUp() override {
    pki_ = MakeTestCertificates(dir_.path());
    if (pki_.openssl_missing) GTEST_SKIP() << pki_.error;
    ASSERT_EQ(pki_.error, "");
    ca_ = ReadFile(pki_.ca_cert);
  }
  TempDir dir_;
  TestCertificates pki_;
  std::string ca_;
};

TEST_F(ServiceTls, TlsClientWorksPlaintextFails) {
  START_SERVER(server, {"--tls-cert", pki_.server_cert, "--tls-key", pki_.server_key});
  auto tls = Stub(TlsChannel(server.address(), ca_));
  grasp::v1::ServerInfo info;
  const grpc::Status ok = CallServerInfo(*tls, &info);
  ASSERT_TRUE(ok.ok()) << ok.error_message();
  EXPECT_TRUE(info.tls());
  AnalyzeResponse response;
  EXPECT_TRUE(CallAnalyze(*tls, AnalyzeRequestFor(RoughWall(20, 20)), &response).ok());

  auto plain = Stub(PlainChannel(server.address()));
  EXPECT_FALSE(CallServerInfo(*plain, &info, "", seconds(3)).ok());
}

TEST_F(ServiceTls, MutualTlsNeedsAClientCertificate) {
  START_SERVER(server, {"--tls-cert", pki_.server_cert, "--tls-key", pki_.server_key,
                        "--tls-client-ca", pki_.ca_cert});
  grasp::v1::ServerInfo info;
  auto anonymous = Stub(TlsChannel(server.address(), ca_));
  EXPECT_FALSE(CallServerInfo(*anonymous, &info, "", seconds(3)).ok());
  auto robot = Stub(
      TlsChannel(server.address(), ca_, ReadFile(pki_.client_cert), ReadFile(pki_.client_key)));
  const grpc::Status ok = CallServerInfo(*robot, &info);
  EXPECT_TRUE(ok.ok()) << ok.error_message();
}

// ---------------------------------------------------------------------------
// StreamAnalyze

using Stream = grpc::ClientReaderWriter<PatchChunk, PatchResult>;

// Sends `request` as patch `seq` in `chunks` chunks: chunk 0 carries the
// request without points, the points are split unevenly (not on point
// boundaries) across the chunks.
void WritePatch(Stream& stream, std::uint64_t seq, AnalyzeRequest request, int chunks) {
  const std::vector<double> xyz(request.cloud().xyz_f64().begin(), request.cloud().xyz_f64().end());
  request.mutable_cloud()->clear_xyz_f64();
  const std::size_t n = xyz.size();
  for (int i = 0; i < chunks; ++i) {
    PatchChunk chunk;
    chunk.set_sequence_id(seq);
    chunk.set_chunk_index(static_cast<std::uint32_t>(i));
    if (i == 0) *chunk.mutable_request() = request;
    const std::size_t lo = i == 0 ? 0 : n * i / chunks + 1;
    const std::size_t hi = i + 1 == chunks ? n : n * (i + 1) / chunks + 1;
    for (std::size_t k = lo; k < hi; ++k) chunk.add_xyz_f64(xyz[k]);
    chunk.set_last(i + 1 == chunks);
    ASSERT_TRUE(stream.Write(chunk));
  }
}

TEST(ServiceStream, FivePatchesAnsweredInOrderOneBad) {
  START_SERVER(server, {"--max-points", "20000"});
  auto stub = Stub(PlainChannel(server.address()));
  const std::vector<std::uint64_t> seqs = {100, 7, 42, 3, 55};
  std::vector<AnalyzeRequest> requests;
  std::vector<std::optional<AnalyzeResponse>> expected;
  AnalysisOptions options;
  options.discriminator.drag_directions = ClawDragDirections();
  for (std::size_t i = 0; i < seqs.size(); ++i) {
    const PointPatch wall = RoughWall(40, 40 + 5 * i, 100 + i);
    requests.push_back(AnalyzeRequestFor(wall, options));
    expected.push_back(LocalAnswer(wall, options));
  }
  requests[2].mutable_discriminator()->set_theta_min_deg(95);  // the bad one

  grpc::ClientContext context;
  SetTimeout(context, seconds(60));
  auto stream = stub->StreamAnalyze(&context);
  for (std::size_t i = 0; i < seqs.size(); ++i) {
    WritePatch(*stream, seqs[i], requests[i], 1 + static_cast<int>(i));
  }
  stream->WritesDone();
  for (std::size_t i = 0; i < seqs.size(); ++i) {
    SCOPED_TRACE(i);
    PatchResult result;
    ASSERT_TRUE(stream->Read(&result));
    EXPECT_EQ(result.sequence_id(), seqs[i]);
    if (i == 2) {
      EXPECT_EQ(result.status_code(), static_cast<int>(grpc::StatusCode::INVALID_ARGUMENT));
      EXPECT_NE(result.status_message().find("theta_min_deg"), std::string::npos)
          << result.status_message();
      EXPECT_FALSE(result.has_response());
      continue;
    }
    ASSERT_EQ(result.status_code(), 0) << result.status_message();
    ASSERT_TRUE(expected[i].has_value());
    AnalyzeResponse response = result.response();
    EXPECT_GT(response.timings().decode_s(), 0);
    ClearRunDependentFields(response);
    ClearRunDependentFields(*expected[i]);
    EXPECT_EQ(Diff(response, *expected[i]), "");
  }
  PatchResult extra;
  EXPECT_FALSE(stream->Read(&extra));
  const grpc::Status status = stream->Finish();
  EXPECT_TRUE(status.ok()) << status.error_message();
}

TEST(ServiceStream, ResultsArriveWhileTheClientKeepsSending) {
  START_SERVER(server, {});
  auto stub = Stub(PlainChannel(server.address()));
  grpc::ClientContext context;
  SetTimeout(context, seconds(60));
  auto stream = stub->StreamAnalyze(&context);
  for (std::uint64_t seq = 1; seq <= 3; ++seq) {
    WritePatch(*stream, seq, AnalyzeRequestFor(RoughWall(30, 30, seq)), 2);
    PatchResult result;  // before the next patch is sent, and without WritesDone
    ASSERT_TRUE(stream->Read(&result));
    EXPECT_EQ(result.sequence_id(), seq);
    EXPECT_EQ(result.status_code(), 0) << result.status_message();
    EXPECT_EQ(result.response().points_analysed(), 900u);
  }
  stream->WritesDone();
  EXPECT_TRUE(stream->Finish().ok());
}

TEST(ServiceStream, ProtocolErrorsFailOnlyTheirPatch) {
  START_SERVER(server, {"--max-points", "20000"});
  auto stub = Stub(PlainChannel(server.address()));
  grpc::ClientContext context;
  SetTimeout(context, seconds(60));
  auto stream = stub->StreamAnalyze(&context);
  const AnalyzeRequest small = AnalyzeRequestFor(RoughWall(20, 20));
  AnalyzeRequest metadata = small;
  metadata.mutable_cloud()->clear_xyz_f64();
  auto chunk = [](std::uint64_t seq, std::uint32_t index, bool last) {
    PatchChunk c;
    c.set_sequence_id(seq);
    c.set_chunk_index(index);
    c.set_last(last);
    return c;
  };
  // 1: chunk_index jumps from 0 to 2.
  PatchChunk c = chunk(1, 0, false);
  *c.mutable_request() = small;
  ASSERT_TRUE(stream->Write(c));
  ASSERT_TRUE(stream->Write(chunk(1, 2, false)));
  ASSERT_TRUE(stream->Write(chunk(1, 3, true)));
  // 2: unfinished when a chunk of 3 arrives; 3 itself is fine.
  c = chunk(2, 0, false);
  *c.mutable_request() = small;
  ASSERT_TRUE(stream->Write(c));
  c = chunk(3, 0, true);
  *c.mutable_request() = small;
  ASSERT_TRUE(stream->Write(c));
  // 4: 3 x 8000 points, over the limit of 20000 at chunk 3.
  c = chunk(4, 0, false);
  *c.mutable_request() = metadata;
  ASSERT_TRUE(stream->Write(c));
  for (std::uint32_t i = 1; i <= 3; ++i) {
    c = chunk(4, i, i == 3);
    c.mutable_xyz_f64()->Resize(24000, 1e-6);
    ASSERT_TRUE(stream->Write(c));
  }
  // 5: floats, then doubles.
  c = chunk(5, 0, false);
  *c.mutable_request() = metadata;
  for (int i = 0; i < 600; ++i) c.add_xyz(1e-6f * i);
  ASSERT_TRUE(stream->Write(c));
  c = chunk(5, 1, true);
  for (int i = 0; i < 600; ++i) c.add_xyz_f64(1e-6 * i);
  ASSERT_TRUE(stream->Write(c));
  // 6: a request in chunk 1.
  c = chunk(6, 0, false);
  *c.mutable_request() = small;
  ASSERT_TRUE(stream->Write(c));
  c = chunk(6, 1, true);
  *c.mutable_request() = small;
  ASSERT_TRUE(stream->Write(c));
  // 7: fine, after all that.
  WritePatch(*stream, 7, small, 3);
  // 8: never finished.
  c = chunk(8, 0, false);
  *c.mutable_request() = small;
  ASSERT_TRUE(stream->Write(c));
  stream->WritesDone();

  using C = grpc::StatusCode;
  const std::vector<std::pair<C, std::string>> expected = {{C::INVALID_ARGUMENT, "chunk_index"},
                                                           {C::INVALID_ARGUMENT, "sequence_id"},
                                                           {C::OK, ""},
                                                           {C::FAILED_PRECONDITION, "20000"},
                                                           {C::INVALID_ARGUMENT, "xyz_f64"},
                                                           {C::INVALID_ARGUMENT, "request"},
                                                           {C::OK, ""},
                                                           {C::INVALID_ARGUMENT, "stream ended"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE(i + 1);
    PatchResult result;
    ASSERT_TRUE(stream->Read(&result));
    EXPECT_EQ(result.sequence_id(), i + 1);
    EXPECT_EQ(result.status_code(), static_cast<int>(expected[i].first)) << result.status_message();
    // The same failure as a google.rpc.Status.
    EXPECT_EQ(result.status().code(), result.status_code());
    EXPECT_EQ(result.status().message(), result.status_message());
    EXPECT_NE(result.status_message().find(expected[i].second), std::string::npos)
        << result.status_message();
    if (expected[i].first == C::OK) {
      EXPECT_EQ(result.response().points_analysed(), 400u);
    }
  }
  EXPECT_TRUE(stream->Finish().ok());
}

// ---------------------------------------------------------------------------
// The binary's command line

TEST(ServiceBinary, BadFlagsExitTwoWithOneLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--workers abc", "--workers"},
      {"--workers 0", "--workers"},
      {"--queue -1", "--queue"},
      {"--threads-per-request x", "--threads-per-request"},
      {"--max-points 2", "--max-points"},
      {"--max-message-bytes 10", "--max-message-bytes"},
      {"--listen nonsense", "--listen"},
      {"--listen 127.0.0.1:70000", "--listen"},
      {"--log-level loud", "--log-level"},
      {"--shutdown-grace-s -1", "--shutdown-grace-s"},
      {"--token a --token-file b", "--token"},
      {"--tls-cert x", "--tls-key"},
      {"--tls-cert /nonexistent.crt --tls-key /nonexistent.key", "--tls-cert"},
      {"--token-file /nonexistent-token", "--token-file"},
      {"--bogus", "--bogus"},
      {"--workers", "--workers"},
      {"stray", "stray"},
  };
  for (const auto& [args, named] : cases) {
    SCOPED_TRACE(args);
    const CommandRun run = RunCommand("'" + ServerBinary() + "' " + args + " 2>&1");
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(Count(run.out, "\n"), 1) << run.out;
    EXPECT_NE(run.out.find(named), std::string::npos) << run.out;
  }
  const CommandRun run = RunCommand("CLAWPLAN_WORKERS=abc '" + ServerBinary() + "' 2>&1");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.out.find("CLAWPLAN_WORKERS"), std::string::npos) << run.out;
}

TEST(ServiceBinary, HelpListsEveryFlagWithItsVariable) {
  const CommandRun run = RunCommand("'" + ServerBinary() + "' --help 2>&1");
  EXPECT_EQ(run.exit_code, 0);
  const std::string& output = run.out;
  for (const char* flag : {"listen", "workers", "queue", "threads-per-request", "max-points",
                           "max-message-bytes", "token", "token-file", "tls-cert", "tls-key",
                           "tls-client-ca", "log-level", "shutdown-grace-s", "stream-pending"}) {
    std::string env = std::string("CLAWPLAN_") + flag;
    for (char& ch : env) ch = ch == '-' ? '_' : static_cast<char>(std::toupper(ch));
    EXPECT_NE(output.find(std::string("--") + flag + " "), std::string::npos) << flag;
    EXPECT_NE(output.find(env), std::string::npos) << env;
  }
  EXPECT_NE(output.find("default"), std::string::npos);
}

TEST(ServiceBinary, EnvironmentConfiguresAndFlagsWin) {
  setenv("CLAWPLAN_WORKERS", "3", 1);
  setenv("CLAWPLAN_QUEUE", "9", 1);
  setenv("CLAWPLAN_MAX_POINTS", "4321", 1);
  ServerProcess server(ServerBinary(), {"--queue", "7"});
  unsetenv("CLAWPLAN_WORKERS");
  unsetenv("CLAWPLAN_QUEUE");
  unsetenv("CLAWPLAN_MAX_POINTS");
  ASSERT_TRUE(server.ok()) << server.error();
  auto stub = Stub(PlainChannel(server.address()));
  grasp::v1::ServerInfo info;
  ASSERT_TRUE(CallServerInfo(*stub, &info).ok());
  EXPECT_EQ(info.worker_threads(), 3u);
  EXPECT_EQ(info.queue_capacity(), 7u);
  EXPECT_EQ(info.max_points(), 4321u);
}

TEST(ServiceBinary, PortInUseExitsOne) {
  START_SERVER(server, {});
  const CommandRun run =
      RunCommand("timeout 20 '" + ServerBinary() + "' --listen " + server.address() + " 2>&1");
  EXPECT_EQ(run.exit_code, 1) << run.out;
  EXPECT_NE(run.out.find("cannot listen on " + server.address()), std::string::npos) << run.out;
}

}  // namespace
}  // namespace clawplan::test_support
