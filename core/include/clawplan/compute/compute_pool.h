// ComputePool: one budget of compute threads for a whole process.
//
// A server runs several analyses at once, and each analysis would like every
// core for its parallel loops. Starting threads per call oversubscribes the
// machine (analyses x threads-per-analysis threads fight for the cores) and
// pays a thread start per loop. A ComputePool instead owns `capacity - 1`
// long-lived helper threads and counts every thread doing compute work:
//
//  - the thread that runs an analysis takes a Seat for as long as it does
//    (the server's admission control gives one with each worker slot);
//  - a parallel loop (core/discriminator/parallel_chunks.h) borrows idle
//    helpers, at once and only as many as the budget has free:
//    seats + borrowed helpers never exceed `capacity` once the loop starts;
//  - a seat taken while helpers are out asks as many helpers as the budget
//    is over to leave their loop at their next chunk boundary (a few ms), so
//    a newly admitted analysis gets its core without waiting for another
//    analysis to finish.
//
// So under load each analysis runs on its own thread, and alone one analysis
// uses every core. Thread-safe. Destroying the pool joins its helpers: every
// loop that borrowed from it must have returned.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace clawplan {

class ComputePool {
 public:
  // A compute thread that is not one of the pool's helpers (for example a
  // server's handler thread running an analysis); gives its place back
  // when destroyed. Movable; a default-constructed Seat holds nothing.
  class Seat {
   public:
    Seat() = default;
    Seat(Seat&& other) noexcept : pool_(other.pool_) { other.pool_ = nullptr; }
    Seat& operator=(Seat&& other) noexcept;
    ~Seat() { Leave(); }
    void Leave();  // idempotent
    bool held() const { return pool_ != nullptr; }

   private:
    friend class ComputePool;
    explicit Seat(ComputePool* pool) : pool_(pool) {}
    ComputePool* pool_ = nullptr;
  };

  // The helpers one loop borrowed; Wait() returns when all of them left the
  // loop. The destructor waits too.
  class Loan {
   public:
    Loan() = default;
    Loan(const Loan&) = delete;
    Loan& operator=(const Loan&) = delete;
    ~Loan() { Wait(); }
    int helpers() const { return helpers_; }
    void Wait();

   private:
    friend class ComputePool;
    int helpers_ = 0;
    std::mutex mu_;
    std::condition_variable done_cv_;
    int running_ = 0;
  };

  // capacity >= 1: the compute threads the process may run at once
  // (usable_cores.h: UsableCores() on a server). Starts capacity - 1 helpers.
  explicit ComputePool(int capacity);
  ComputePool(const ComputePool&) = delete;
  ComputePool& operator=(const ComputePool&) = delete;
  ~ComputePool();

  int capacity() const { return capacity_; }

  // Counts the calling thread as a compute thread until the Seat is gone.
  // Never waits: admission control decides who may compute (a process with
  // more seats than capacity borrows no helpers until enough seats leave).
  Seat TakeSeat();

  // Starts task(slot) on up to `wanted` idle helpers, slot = first_slot,
  // first_slot + 1, ..., as the budget allows; never waits for a helper.
  // `loan` (not yet used) records them; loan->Wait() before anything the
  // task refers to goes away. A task should poll ShouldLeave() between
  // pieces of work and return when it says so.
  void Lend(int wanted, int first_slot, const std::function<void(int slot)>& task, Loan* loan);

  // True (once per helper asked) when the calling helper should leave its
  // loop because a seat was taken while the budget was full. Only helpers
  // are asked; false on any other thread.
  bool ShouldLeave();

  // Snapshots, for logs and metrics.
  int seats() const;
  int helpers_busy() const;

 private:
  struct Task {
    std::function<void(int)> run;
    int slot;
    Loan* loan;
  };
  void HelperMain();
  void Finish(Loan* loan);

  const int capacity_;
  mutable std::mutex mu_;
  std::condition_variable work_cv_;
  std::deque<Task> tasks_;
  int idle_ = 0;  // helpers waiting for a task and not yet promised one
  int seats_ = 0;
  int busy_ = 0;  // helpers promised or running a task
  std::atomic<int> leave_requests_{0};
  bool stopping_ = false;
  std::vector<std::thread> helpers_;
};

}  // namespace clawplan
