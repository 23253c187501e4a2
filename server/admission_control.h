// AdmissionControl: a bounded work queue in front of the analyses.
//
// At most `workers` analyses hold a slot at once and at most `queue`
// requests wait for one, first come first served. A request arriving when
// both are full is refused at once (RESOURCE_EXHAUSTED with retry_after
// kBusyRetryAfter: RetryInfo on the wire), so a flood costs the server no
// more than workers + queue requests' memory and never delays the answers
// to the others. It also names the ComputePool the admitted analyses run on
// (compute_pool.h). Thread-safe.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <list>
#include <mutex>

#include "clawplan/compute/compute_pool.h"
#include "clawplan/status.h"

namespace clawplan::service {

// The wait a refused request is advised (RetryInfo, grpc-retry-pushback-ms)
// before it tries again: the client library's first backoff, long enough
// for a loaded server's queue to move on small patches, short against a
// large analysis's seconds (the client's own backoff grows from there).
inline constexpr std::chrono::milliseconds kBusyRetryAfter{100};

class AdmissionControl {
 public:
  // The right to run one analysis; gives the slot back when destroyed.
  class Slot {
   public:
    Slot() = default;
    Slot(Slot&& other) noexcept : owner_(other.owner_) { other.owner_ = nullptr; }
    Slot& operator=(Slot&& other) noexcept;
    ~Slot() { Release(); }

    // Gives the slot back early (idempotent).
    void Release();
    bool held() const { return owner_ != nullptr; }

   private:
    friend class AdmissionControl;
    explicit Slot(AdmissionControl* owner) : owner_(owner) {}
    AdmissionControl* owner_ = nullptr;
  };

  // workers >= 1, queue >= 0; `pool` (optional, not owned): where the
  // admitted analyses run.
  AdmissionControl(int workers, int queue, ComputePool* pool = nullptr);
  AdmissionControl(const AdmissionControl&) = delete;
  AdmissionControl& operator=(const AdmissionControl&) = delete;

  // A slot, at once if a worker is free, else after waiting in the queue.
  // While waiting, `should_abandon` is polled about every
  // `poll_interval_ms`; when it returns true the wait ends with CANCELLED
  // ("cancelled while waiting for a worker"). RESOURCE_EXHAUSTED at once
  // when all workers are busy and the queue is full; the message gives the
  // numbers and the flags. `queue_s` (optional) receives the seconds spent
  // waiting.
  Result<Slot> Acquire(const std::function<bool()>& should_abandon, double* queue_s = nullptr,
                       int poll_interval_ms = 10);

  int workers() const { return workers_; }
  // The pool the admitted analyses run on (nullptr: their callers' threads).
  ComputePool* compute_pool() const { return pool_; }
  int queue_capacity() const { return queue_; }
  // Snapshot of the analyses running and the requests waiting.
  int running() const;
  int waiting() const;

 private:
  struct Waiter {
    bool granted = false;
  };
  void ReleaseOne();

  const int workers_;
  const int queue_;
  ComputePool* const pool_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  int running_ = 0;
  std::list<Waiter*> waiters_;  // FIFO: the front is served first
};

}  // namespace clawplan::service
