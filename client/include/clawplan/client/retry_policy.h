// The retry rule of PlannerClient (see client_options.h), as pure functions
// so that it is testable without a server.
#pragma once

#include <chrono>

#include "clawplan/client/client_options.h"
#include "clawplan/status.h"

namespace clawplan::client {

// UNAVAILABLE, and RESOURCE_EXHAUSTED with retry_after() (the server is
// busy and said so with RetryInfo). A RESOURCE_EXHAUSTED without it is a
// limit (FAILED_PRECONDITION on the wire, or gRPC's message size limit):
// the same request would fail again.
bool IsRetryable(const Status& status);

// The sleep before retry `retry` (1 for the first retry):
// min(max_backoff, initial_backoff * multiplier^(retry-1)) * (1 + jitter * (2u - 1))
// for `unit_random` u in [0, 1); never negative.
std::chrono::milliseconds BackoffDelay(int retry, const ClientOptions& options, double unit_random);

// OK, or INVALID_ARGUMENT naming the first out-of-range field of `options`
// (the files are not looked at).
Status ValidateClientOptions(const ClientOptions& options);

}  // namespace clawplan::client
