#include "server/admission_control.h"

#include <chrono>
#include <string>

namespace clawplan::service {

AdmissionControl::Slot& AdmissionControl::Slot::operator=(Slot&& other) noexcept {
  if (this != &other) {
    Release();
    owner_ = other.owner_;
    other.owner_ = nullptr;
  }
  return *this;
}

void AdmissionControl::Slot::Release() {
  if (owner_ != nullptr) {
    owner_->ReleaseOne();
    owner_ = nullptr;
  }
}

AdmissionControl::AdmissionControl(int workers, int queue, ComputePool* pool)
    : workers_(workers < 1 ? 1 : workers), queue_(queue < 0 ? 0 : queue), pool_(pool) {}

int AdmissionControl::running() const {
  std::lock_guard<std::mutex> lock(mu_);
  return running_;
}

int AdmissionControl::waiting() const {
  std::lock_guard<std::mutex> lock(mu_);
  return static_cast<int>(waiters_.size());
}

void AdmissionControl::ReleaseOne() {
  std::lock_guard<std::mutex> lock(mu_);
  if (!waiters_.empty()) {
    // Hand the slot straight to the oldest waiter: running_ stays the same.
    waiters_.front()->granted = true;
    waiters_.pop_front();
    cv_.notify_all();
  } else {
    --running_;
  }
}

Result<AdmissionControl::Slot> AdmissionControl::Acquire(
    const std::function<bool()>& should_abandon, double* queue_s, int poll_interval_ms) {
  const auto start = std::chrono::steady_clock::now();
  auto report_wait = [&] {
    if (queue_s != nullptr) {
      *queue_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  };
  std::unique_lock<std::mutex> lock(mu_);
  if (running_ < workers_ && waiters_.empty()) {
    ++running_;
    report_wait();
    return Slot(this);
  }
  if (static_cast<int>(waiters_.size()) >= queue_) {
    return ResourceExhausted("server busy: " + std::to_string(running_) + " analyses running and " +
                             std::to_string(waiters_.size()) + " waiting (--workers " +
                             std::to_string(workers_) + ", --queue " + std::to_string(queue_) +
                             "); retry later")
        .WithRetryAfter(kBusyRetryAfter);
  }
  Waiter self;
  const auto me = waiters_.insert(waiters_.end(), &self);
  const auto interval = std::chrono::milliseconds(poll_interval_ms < 1 ? 1 : poll_interval_ms);
  while (true) {
    if (cv_.wait_for(lock, interval, [&] { return self.granted; })) break;
    lock.unlock();
    const bool abandon = should_abandon && should_abandon();
    lock.lock();
    if (self.granted) break;  // granted meanwhile: take it
    if (abandon) {
      waiters_.erase(me);
      report_wait();
      return Cancelled("cancelled while waiting for a worker");
    }
  }
  report_wait();
  return Slot(this);
}

}  // namespace clawplan::service
