// CallCancellation: "should this call stop working?" for one gRPC call.
//
// The answer becomes true, and stays true, when the client cancelled (or
// went away), the call's deadline passed, the server is being stopped at
// once (a second signal), or Cancel() was called. ShouldStop() is what the
// core's DiscriminatorOptions::should_stop and the admission queue poll: it
// may be called from many threads at once and is cheap (the context itself
// is asked at most once every couple of milliseconds, by one thread at a
// time).
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>

#include <grpcpp/server_context.h>

#include "clawplan/status.h"

namespace clawplan::service {

// The wait advised to a call cut short by the server's shutdown before it
// tries again (another replica behind the same address, or this one
// restarted).
inline constexpr std::chrono::milliseconds kShutdownRetryAfter{200};

class CallCancellation {
 public:
  // `context` must outlive this object. `server_stopping` (optional) is a
  // server-wide flag that cancels every call when set.
  CallCancellation(const grpc::ServerContext* context, const std::atomic<bool>* server_stopping);

  bool ShouldStop();
  void Cancel() { stopped_.store(true, std::memory_order_relaxed); }

  // The call's deadline has passed (false for a call without one).
  bool DeadlinePassed() const;

  // `status` with a core CANCELLED turned into what the client should see:
  // DEADLINE_EXCEEDED ("deadline exceeded ...") when the deadline passed,
  // UNAVAILABLE with retry_after kShutdownRetryAfter when the server is
  // stopping, else CANCELLED. Other statuses are returned unchanged.
  Status Explain(const Status& status) const;

 private:
  const grpc::ServerContext* context_;
  const std::atomic<bool>* server_stopping_;
  const std::chrono::system_clock::time_point deadline_;
  std::atomic<bool> stopped_{false};
  std::mutex poll_mu_;  // one thread asks the context at a time
  std::chrono::steady_clock::time_point last_poll_{};
};

}  // namespace clawplan::service
