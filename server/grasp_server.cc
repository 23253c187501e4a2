#include "server/grasp_server.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include "clawplan/number_text.h"
#include "flags/exit_codes.h"
#include "flags/token_file.h"
#include "server/admission_control.h"
#include "server/grasp_service.h"
#include "server/log_line.h"
#include "server/metrics_endpoint.h"
#include "server/server_credentials.h"
#include "server/service_metrics.h"
#include "server/shutdown_signal.h"
#include "server/token_auth.h"

namespace clawplan::service {
namespace {

constexpr char kServiceName[] = "grasp.v1.GraspPlanner";

void Fail(const std::string& message) {
  std::fprintf(stderr, "grasp_server: %s\n", message.c_str());
}

// "HOST:PORT" with PORT replaced by the bound one.
std::string BoundAddress(const std::string& listen, int port) {
  return listen.substr(0, listen.rfind(':')) + ":" + std::to_string(port);
}

}  // namespace

int RunGraspServer(const ServerConfig& config) {
  SetUpServerLogging(config.log_format, config.log_level);

  TokenAuth auth;
  if (!config.token.empty()) {
    auth = TokenAuth(config.token);
  } else if (!config.token_file.empty()) {
    Result<std::string> token = flags::ReadTokenFile(config.token_file, "--token-file");
    if (!token.ok()) {
      Fail(token.status().message());
      return flags::kExitUsage;
    }
    auth = TokenAuth(std::move(token).value());
  }
  Result<std::shared_ptr<grpc::ServerCredentials>> credentials = MakeServerCredentials(config);
  if (!credentials.ok()) {
    Fail(credentials.status().message());
    return flags::kExitUsage;
  }

  ShutdownSignal signals;
  if (Status installed = signals.Install(); !installed.ok()) {
    Fail(installed.message());
    return flags::kExitInternal;  // cannot start
  }

  std::atomic<bool> stopping{false};
  ComputePool compute(ComputePool::Options{config.compute_threads, config.compute_nice});
  AdmissionControl admission(config.workers, config.queue, &compute);
  // Metrics (off unless --metrics-listen): bound before the gRPC port, so
  // that a bad metrics address stops the start before "listening on".
  std::unique_ptr<ServiceMetrics> metrics;
  std::unique_ptr<MetricsEndpoint> metrics_endpoint;
  if (!config.metrics_listen.empty()) {
    metrics = std::make_unique<ServiceMetrics>(ServerVersion(), [&admission, &compute] {
      return WorkLoad{admission.running(),        admission.waiting(), admission.workers(),
                      admission.queue_capacity(), compute.threads(),   compute.threads_lent()};
    });
    Result<std::unique_ptr<MetricsEndpoint>> endpoint =
        MetricsEndpoint::Start(config.metrics_listen, *metrics);
    if (!endpoint.ok()) {
      Fail(endpoint.status().message());
      return flags::kExitInternal;  // cannot start
    }
    metrics_endpoint = std::move(endpoint).value();
  }
  GraspService service(config, &auth, &admission, &stopping, metrics.get());

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(config.listen, *credentials, &port);
  builder.SetMaxReceiveMessageSize(config.max_message_bytes);
  // A second server on the same port must fail, not share its connections.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  const auto ms = [](double s) { return static_cast<int>(std::llround(s * 1e3)); };
  if (config.keepalive_s > 0) {
    builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, ms(config.keepalive_s));
    builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, ms(config.keepalive_timeout_s));
  }
  // Clients' keepalive pings (client_options.h: every 10 s by default, the
  // adapter's every 2 s) are welcome while they have calls open, data or
  // not; pings more often than the minimum are strikes (gRPC's own rule).
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS,
                             ms(config.keepalive_min_ping_s));
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MAX_PINGS_WITHOUT_DATA, 0);
  if (config.max_connection_age_s > 0) {
    builder.AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_MS, ms(config.max_connection_age_s));
    builder.AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_GRACE_MS,
                               ms(config.max_connection_age_grace_s));
  }
  builder.RegisterService(&service);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (server == nullptr || port == 0) {
    Fail("cannot listen on " + config.listen +
         " (address in use or invalid, or TLS material rejected: see gRPC's log above)");
    return flags::kExitInternal;  // cannot start
  }
  grpc::HealthCheckServiceInterface* health = server->GetHealthCheckService();
  if (health != nullptr) {
    health->SetServingStatus(true);
    health->SetServingStatus(kServiceName, true);
  }

  const std::string address = BoundAddress(config.listen, port);
  std::printf("listening on %s\n", address.c_str());
  // The second line, written with the first in one flush (a reader that
  // stops after the first line leaves no write of ours pending).
  if (metrics_endpoint != nullptr) {
    std::printf("metrics on http://%s/metrics\n", metrics_endpoint->address().c_str());
  }
  std::fflush(stdout);
  LogMessage(
      false,
      fmt::format("serving {} version={} compute_threads={} compute_nice={} workers={} queue={} "
                  "threads_per_request={} "
                  "max_points={} tile_points={} max_message_bytes={} auth={} tls={} mutual_tls={} "
                  "metrics={}",
                  address, ServerVersion(), config.compute_threads, config.compute_nice,
                  config.workers, config.queue, config.threads_per_request, config.max_points,
                  config.tile_points, config.max_message_bytes, auth.required() ? "token" : "none",
                  config.tls() ? "yes" : "no", config.tls_client_ca.empty() ? "no" : "yes",
                  metrics_endpoint != nullptr ? metrics_endpoint->address() : "off"));

  // The signal watcher: first signal -> graceful Shutdown (on its own
  // thread, it blocks); a second -> stop every call now.
  std::thread watcher([&] {
    const int first = signals.Wait();
    if (first == 0) return;
    LogMessage(false, fmt::format("signal {}: shutting down, in-flight calls get {} s (running={} "
                                  "waiting={})",
                                  first, NumberText(config.shutdown_grace_s), admission.running(),
                                  admission.waiting()));
    if (health != nullptr) health->SetServingStatus(false);
    const auto grace = std::chrono::duration_cast<std::chrono::system_clock::duration>(
        std::chrono::duration<double>(config.shutdown_grace_s));
    std::thread shutdown(
        [&server, grace] { server->Shutdown(std::chrono::system_clock::now() + grace); });
    const int second = signals.Wait();
    if (second != 0) {
      LogMessage(true, fmt::format("signal {}: cancelling the calls in flight", second));
      stopping.store(true);
    }
    shutdown.join();
  });

  const auto serve_start = std::chrono::steady_clock::now();
  server->Wait();  // returns once Shutdown is done
  signals.Wake();  // releases the watcher's second Wait
  watcher.join();
  LogMessage(
      false,
      fmt::format(
          "stopped after {:.1f} s of service",
          std::chrono::duration<double>(std::chrono::steady_clock::now() - serve_start).count()));
  server.reset();
  spdlog::default_logger()->flush();
  return flags::kExitOk;
}

}  // namespace clawplan::service
