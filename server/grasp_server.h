// RunGraspServer: grasp_server's life, from a parsed config to its exit
// code.
//
//  - Logging: spdlog to stderr at config.log_level (stdout carries only the
//    "listening on" line).
//  - Serves GraspService, the standard health service
//    (grpc.health.v1.Health: "" and "grasp.v1.GraspPlanner" SERVING) and
//    server reflection, on config.listen with the credentials of
//    server_credentials.h; receive limit config.max_message_bytes.
//  - Prints "listening on HOST:PORT" with the port actually bound (so
//    port 0 works) as the first stdout line, flushed; with
//    config.metrics_listen, "metrics on http://HOST:PORT/metrics" as the
//    second, flushed with it.
//  - Metrics: with config.metrics_listen, ServiceMetrics served by a
//    MetricsEndpoint on that address (bound first: a failure stops the
//    start before the gRPC port is opened), until the function returns
//    (scrapes go on through the shutdown grace).
//  - On the first SIGINT/SIGTERM: health NOT_SERVING, stop accepting calls,
//    let in-flight calls finish for config.shutdown_grace_s seconds, then
//    cancel the rest (their analyses stop within milliseconds). A second
//    signal cancels them at once (UNAVAILABLE).
#pragma once

#include "server/server_config.h"

namespace clawplan::service {

// Runs until a signal has shut the server down. Returns the exit codes
// every tool shares (flags/exit_codes.h): flags::kExitOk then,
// flags::kExitUsage if a file named by a flag cannot be used,
// flags::kExitInternal (1) if the server cannot be built or bound (address
// in use, the metrics address too, TLS material rejected); the reason goes
// to stderr as one line.
int RunGraspServer(const ServerConfig& config);

}  // namespace clawplan::service
