// BoundedQueue<T>: a closable FIFO of at most `capacity` items between one
// or more producers and consumers. A full queue blocks Push: that is the
// backpressure of StreamAnalyze (the reader stops reading, gRPC's flow
// control then stops the client).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>

namespace clawplan::service {

template <typename T>
class BoundedQueue {
 public:
  // capacity >= 1 (0 is taken as 1).
  explicit BoundedQueue(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {}
  BoundedQueue(const BoundedQueue&) = delete;
  BoundedQueue& operator=(const BoundedQueue&) = delete;

  // Appends `item`, waiting while the queue is full. False (item dropped)
  // if the queue is or gets closed.
  bool Push(T item) {
    std::unique_lock<std::mutex> lock(mu_);
    not_full_.wait(lock, [&] { return closed_ || items_.size() < capacity_; });
    if (closed_) return false;
    items_.push_back(std::move(item));
    not_empty_.notify_one();
    return true;
  }

  enum class PopResult { kItem, kTimeout, kClosed };

  // Takes the oldest item into `out`, waiting at most `timeout` for one.
  // kClosed once the queue is closed and empty.
  template <typename Rep, typename Period>
  PopResult PopFor(std::chrono::duration<Rep, Period> timeout, std::optional<T>& out) {
    std::unique_lock<std::mutex> lock(mu_);
    if (!not_empty_.wait_for(lock, timeout, [&] { return closed_ || !items_.empty(); })) {
      return PopResult::kTimeout;
    }
    if (items_.empty()) return PopResult::kClosed;
    out.emplace(std::move(items_.front()));
    items_.pop_front();
    not_full_.notify_one();
    return PopResult::kItem;
  }

  // No more pushes: wakes every waiter; items already queued can still be
  // popped.
  void Close() {
    std::lock_guard<std::mutex> lock(mu_);
    closed_ = true;
    not_full_.notify_all();
    not_empty_.notify_all();
  }

 private:
  const std::size_t capacity_;
  std::mutex mu_;
  std::condition_variable not_full_;
  std::condition_variable not_empty_;
  std::deque<T> items_;
  bool closed_ = false;
};

}  // namespace clawplan::service
