// ServerConfig: grasp_server's settings from its flags and the environment.
//
// Every flag --some-name has an environment variable CLAWPLAN_SOME_NAME; a
// flag given on the command line wins over the variable, the variable over
// the built-in default. Flags are written `--name VALUE` or `--name=VALUE`
// (the grammar of flags/flag_parser.h; a flag may be given once).
// `--token` / `--token-file` are one setting: either given as a flag
// overrides both variables.
//
// Parsing only checks syntax and ranges; files named by flags (token, TLS)
// are read later, when the server is built (token_auth.h,
// server_credentials.h).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "clawplan/status.h"
#include "flags/environment.h"
#include "server/log_line.h"
#include "server/patch_analyzer.h"

namespace clawplan::service {

struct ServerConfig {
  // HOST:PORT to listen on; PORT 0 picks a free port (reported on stdout).
  std::string listen = "127.0.0.1:50051";
  // Compute threads the whole server runs (a ComputePool of this
  // capacity): each running analysis is one, and the rest are lent to the
  // analyses' parallel loops while free, so load never runs more compute
  // threads than this.
  int compute_threads = 1;  // default: the usable cores (UsableCores())
  // Niceness of the compute threads (0..19): below the threads that answer
  // the network in priority, so that refusals and health checks are
  // answered at once while analyses keep the cores busy.
  int compute_nice = 0;
  // Analyses that run at once (Analyze calls and stream patches alike).
  int workers = 1;  // default: compute_threads
  // Requests that may wait for a worker; beyond workers + queue a request
  // is RESOURCE_EXHAUSTED at once.
  // Default 2 * workers: a client's own pipelined requests (fan-out keeps
  // several tiles in flight per server) wait instead of being refused. Under
  // sustained overload a queue only adds latency (README, Service
  // benchmark): the compose and Kubernetes files set 0.
  int queue = 2;  // default: 2 * workers
  // The analyzer's settings; their defaults are AnalyzerSettings's
  // (patch_analyzer.h), the one place they are written.
  // The most compute threads one analysis may use; 0 = compute_threads.
  int threads_per_request = AnalyzerSettings{}.threads_per_request;
  // Points per request, as received and after resampling.
  std::size_t max_points = AnalyzerSettings{}.max_points;
  // Clouds of more points are discriminated in exact tiles of about this
  // many points, one after another on the compute threads; 0 = never tile.
  std::size_t tile_points = AnalyzerSettings{}.tile_points;
  // Receive limit of one message, bytes. Default: enough for max_points
  // double coordinates (24 bytes a point) plus 1 MiB, at least 128 MiB.
  int max_message_bytes = 128 << 20;
  // Bearer token every GraspPlanner call must carry; empty = no auth.
  std::string token;
  std::string token_file;
  // Server TLS (PEM files); tls_client_ca additionally requires and
  // verifies client certificates (mutual TLS).
  std::string tls_cert;
  std::string tls_key;
  std::string tls_client_ca;
  // spdlog level name: trace, debug, info, warn, error, critical, off.
  std::string log_level = "info";
  LogFormat log_format = LogFormat::kText;  // --log-format text|json
  // On SIGINT/SIGTERM: seconds in-flight calls get to finish before they
  // are cancelled.
  double shutdown_grace_s = 30;
  // StreamAnalyze: completed patches that may wait for analysis before the
  // server stops reading the stream (backpressure).
  int stream_pending = 2;
  // Connections: the server pings a client after keepalive_s without
  // traffic and drops it when the answer takes keepalive_timeout_s (dead
  // robots' streams end); clients may ping as often as every
  // keepalive_min_ping_s; a connection older than max_connection_age_s
  // (0: never) is asked to go away, its calls getting
  // max_connection_age_grace_s to finish, so that clients spread over new
  // replicas (Kubernetes).
  double keepalive_s = 30;
  double keepalive_timeout_s = 10;
  double keepalive_min_ping_s = 1;
  double max_connection_age_s = 0;
  double max_connection_age_grace_s = 30;
  // HOST:PORT serving Prometheus metrics at /metrics (service_metrics.h,
  // metrics_endpoint.h), apart from the gRPC port; empty = no metrics (the
  // default). PORT 0 picks a free port (reported on stdout).
  std::string metrics_listen;

  // --help was given: print Usage() and exit 0, nothing else is valid.
  bool help = false;

  bool tls() const { return !tls_cert.empty(); }
  bool auth_required() const { return !token.empty() || !token_file.empty(); }
};

// Parses `args` (without the program name) over `env` (tests pass
// flags::FixedEnvironment, grasp_server flags::ProcessEnvironment()).
// INVALID_ARGUMENT with a one-line message naming the flag, and the
// variable for a value from the environment ("CLAWPLAN_WORKERS
// (--workers): expected ..."), for: an unknown flag, a missing value, a
// flag given twice, a positional argument, a value that does not parse or
// is out of range (compute-threads 1..1024, compute-nice 0..19, workers 1..1024, queue 0..1000000, threads-per-request
// 0..1024, max-points 3..715827882, tile-points 0 or 16..715827882,
// max-message-bytes 1024..2147483647, shutdown-grace-s 0..3600,
// stream-pending 1..64), a bad --listen or --metrics-listen (not
// HOST:PORT, port 0..65535; --metrics-listen one address, empty = off), an
// unknown log level, --token together with --token-file, an empty token,
// --tls-cert without --tls-key (or the reverse), --tls-client-ca without
// --tls-cert. `cores` is what the defaults of compute-threads, workers and queue derive
// from (>= 1). With --help only the command line's syntax is checked (no
// value, no variable) and the result has just help set.
Result<ServerConfig> ParseServerConfig(const std::vector<std::string>& args,
                                       const flags::EnvLookup& env, int cores);

// The --help text: every flag, its variable, its meaning and its default
// (computed for `cores`), the exit codes.
std::string Usage(int cores);

// The default of --max-message-bytes for a given --max-points.
int DefaultMaxMessageBytes(std::size_t max_points);

}  // namespace clawplan::service
