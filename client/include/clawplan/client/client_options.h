// ClientOptions: how a PlannerClient reaches a grasp_server and how hard it
// tries. Every field has a usable default except `address`.
//
// Deadline and retries
//   `deadline` is the TOTAL time one call may take, all attempts and the
//   backoff sleeps between them included (not a per-attempt budget): each
//   attempt runs with the call's remaining time as its gRPC deadline, and no
//   retry is started whose backoff would end past the deadline. So a caller
//   that says 5 s gets an answer or an error within about 5 s, whatever
//   max_attempts is.
//   A call is retried only when the server (or the channel) answered
//   UNAVAILABLE (not reachable yet, restarting, connection lost) or
//   RESOURCE_EXHAUSTED with RetryInfo (its queue is full: retry_after() of
//   the returned Status), up to max_attempts attempts in all. Every other
//   code (INVALID_ARGUMENT, FAILED_PRECONDITION for a request beyond the
//   server's limits, a RESOURCE_EXHAUSTED without RetryInfo, which is
//   gRPC's message size limit, DEADLINE_EXCEEDED, UNAUTHENTICATED, ...) is
//   returned at once, so an oversized cloud is sent once. The sleep before
//   retry k (k = 1, 2, ...) is the server's RetryInfo delay when it sent
//   one, else min(max_backoff, initial_backoff * multiplier^(k-1)) scaled
//   by a uniform random factor in [1 - jitter, 1 + jitter]; a server that
//   sends trailing metadata "grpc-retry-pushback-ms: N" gets N ms instead
//   (a negative N: no retry).
//   Streams (AnalyzeStream) are never retried: their state is the caller's.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace clawplan::client {

struct ClientOptions {
  // "host:port" (IPv6: "[::1]:port"), any gRPC target string: several
  // servers as "ipv4:10.0.0.5:50051,10.0.0.6:50051", or every address of a
  // DNS name as "dns:///planner.lab:50051" (a Kubernetes headless Service).
  std::string address;

  // gRPC's load-balancing policy over the addresses `address` resolves to:
  // "round_robin" spreads calls over every server that is up (what
  // FanOutAnalysis wants); "" or "pick_first" uses one server at a time.
  std::string load_balancing;

  // Total time of one unary call, retries included; 0 = no deadline.
  std::chrono::milliseconds deadline{30'000};

  // Attempts per unary call, >= 1 (1 = no retry).
  int max_attempts = 4;
  std::chrono::milliseconds initial_backoff{100};
  std::chrono::milliseconds max_backoff{2'000};
  double backoff_multiplier = 2.0;  // >= 1
  double jitter = 0.2;              // in [0, 1]

  // Sent as metadata "authorization: Bearer <token>" on every call when not
  // empty. Prefer TLS: over plaintext the token travels in the clear.
  std::string token;

  // TLS. `tls` is implied by any of the files below. An empty root CA file
  // with TLS uses the system's roots. The client certificate and key (both
  // or neither) are for servers that require client authentication.
  bool tls = false;
  std::string tls_root_ca_file;
  std::string tls_client_cert_file;
  std::string tls_client_key_file;
  // Name to check the server's certificate against instead of the host of
  // `address` (e.g. "localhost" when dialling 127.0.0.1). Empty: the host.
  std::string tls_server_name;

  // Largest message sent or received, bytes. 128 MiB holds a 1e6-point
  // patch in double precision (24 MB) with its full answer many times over.
  std::size_t max_message_bytes = std::size_t{128} << 20;

  // HTTP/2 keepalive while calls are open: a ping after `keepalive_time`
  // without traffic, and the connection declared dead when its answer
  // takes longer than `keepalive_timeout`. So a half-open link (a server
  // that froze, a cable pulled) fails the open calls with UNAVAILABLE
  // within about keepalive_time + keepalive_timeout instead of waiting for
  // TCP (minutes) or a deadline. grasp_server accepts pings as often as
  // every second (--keepalive-min-ping-s); 0 turns pings off.
  std::chrono::milliseconds keepalive_time{10'000};
  std::chrono::milliseconds keepalive_timeout{5'000};
};

}  // namespace clawplan::client
