#include "server/call_cancellation.h"

namespace clawplan::service {
namespace {

constexpr auto kPollInterval = std::chrono::milliseconds(2);

}  // namespace

CallCancellation::CallCancellation(const grpc::ServerContext* context,
                                   const std::atomic<bool>* server_stopping)
    : context_(context),
      server_stopping_(server_stopping),
      deadline_(context != nullptr ? context->deadline()
                                   : std::chrono::system_clock::time_point::max()) {}

bool CallCancellation::DeadlinePassed() const {
  return deadline_ != std::chrono::system_clock::time_point::max() &&
         std::chrono::system_clock::now() >= deadline_;
}

bool CallCancellation::ShouldStop() {
  if (stopped_.load(std::memory_order_relaxed)) return true;
  if ((server_stopping_ != nullptr && server_stopping_->load(std::memory_order_relaxed)) ||
      DeadlinePassed()) {
    stopped_.store(true, std::memory_order_relaxed);
    return true;
  }
  if (context_ == nullptr) return false;
  std::unique_lock<std::mutex> lock(poll_mu_, std::try_to_lock);
  if (!lock.owns_lock()) return false;  // another thread is asking right now
  const auto now = std::chrono::steady_clock::now();
  if (now - last_poll_ < kPollInterval) return false;
  last_poll_ = now;
  if (context_->IsCancelled()) stopped_.store(true, std::memory_order_relaxed);
  return stopped_.load(std::memory_order_relaxed);
}

Status CallCancellation::Explain(const Status& status) const {
  if (status.code() != StatusCode::kCancelled) return status;
  if (DeadlinePassed()) {
    return Status(StatusCode::kDeadlineExceeded, "deadline exceeded: " + status.message());
  }
  if (server_stopping_ != nullptr && server_stopping_->load(std::memory_order_relaxed)) {
    return Status(StatusCode::kUnavailable, "server shutting down: " + status.message())
        .WithRetryAfter(kShutdownRetryAfter);
  }
  return status;
}

}  // namespace clawplan::service
