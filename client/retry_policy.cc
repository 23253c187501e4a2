#include "clawplan/client/retry_policy.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace clawplan::client {

bool IsRetryable(const Status& status) {
  return status.code() == StatusCode::kUnavailable ||
         (status.code() == StatusCode::kResourceExhausted && status.retry_after().has_value());
}

std::chrono::milliseconds BackoffDelay(int retry, const ClientOptions& options,
                                       double unit_random) {
  const double initial = static_cast<double>(options.initial_backoff.count());
  const double cap = static_cast<double>(options.max_backoff.count());
  const double multiplier = std::max(1.0, options.backoff_multiplier);
  // Exponent capped: beyond ~60 doublings the cap has long been reached.
  const double exponent = std::min(std::max(retry - 1, 0), 60);
  const double base = std::min(cap, initial * std::pow(multiplier, exponent));
  const double jitter = std::clamp(options.jitter, 0.0, 1.0);
  const double u = std::clamp(unit_random, 0.0, 1.0);
  const double ms = std::max(0.0, base * (1.0 + jitter * (2.0 * u - 1.0)));
  return std::chrono::milliseconds(static_cast<std::int64_t>(std::llround(ms)));
}

Status ValidateClientOptions(const ClientOptions& o) {
  if (o.address.empty()) return InvalidArgument("address: empty (expected host:port)");
  if (o.deadline.count() < 0) {
    return InvalidArgument("deadline must be >= 0 (0 = none), got " +
                           std::to_string(o.deadline.count()) + " ms");
  }
  if (o.max_attempts < 1) {
    return InvalidArgument("max_attempts must be >= 1, got " + std::to_string(o.max_attempts));
  }
  if (o.initial_backoff.count() < 0 || o.max_backoff.count() < 0) {
    return InvalidArgument("initial_backoff and max_backoff must be >= 0");
  }
  if (!(o.backoff_multiplier >= 1) || !std::isfinite(o.backoff_multiplier)) {
    return InvalidArgument("backoff_multiplier must be finite and >= 1");
  }
  if (!(o.jitter >= 0 && o.jitter <= 1)) return InvalidArgument("jitter must be in [0, 1]");
  if (o.keepalive_time.count() < 0 || o.keepalive_timeout.count() < 0) {
    return InvalidArgument("keepalive_time and keepalive_timeout must be >= 0 (0: no pings)");
  }
  if (o.tls_client_cert_file.empty() != o.tls_client_key_file.empty()) {
    return InvalidArgument("tls_client_cert_file and tls_client_key_file: give both or neither");
  }
  if (!o.load_balancing.empty() && o.load_balancing != "pick_first" &&
      o.load_balancing != "round_robin") {
    return InvalidArgument("load_balancing: unknown policy '" + o.load_balancing +
                           "' (pick_first or round_robin)");
  }
  if (o.max_message_bytes < 1024 || o.max_message_bytes > std::size_t{2047} << 20) {
    return InvalidArgument("max_message_bytes must be in [1 KiB, 2047 MiB], got " +
                           std::to_string(o.max_message_bytes));
  }
  return Status::Ok();
}

}  // namespace clawplan::client
