// ComputePool: the one set of compute threads of a process.
//
// A server runs several analyses at once, and each analysis would like every
// core for its parallel loops. Starting threads per call oversubscribes the
// machine (analyses x threads-per-analysis threads fight for the cores) and
// pays a thread start per loop. A ComputePool instead owns `threads`
// long-lived threads and every piece of compute work runs on them:
//
//  - Run(task) runs a whole job (a server's analysis) on a pool thread; the
//    caller (a gRPC handler thread) only waits, so it stays free of compute
//    and the pool's threads can run at a lower priority than the threads
//    that answer the network (Options::nice);
//  - a parallel loop inside such a job (core/discriminator/parallel_chunks.h)
//    borrows idle pool threads, at once and only those idle: never more
//    compute threads than `threads`;
//  - a Run while every thread is busy asks as many borrowed threads as there
//    are jobs waiting to leave their loop at their next chunk boundary (a few
//    ms), so a newly admitted analysis gets a core without waiting for
//    another analysis to finish.
//
// So under load each analysis runs on one thread, and alone one analysis
// uses every thread. Thread-safe. Destroying the pool joins its threads:
// every Run must have returned.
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
  struct Options {
    int threads = 1;  // >= 1 (a server: UsableCores(), usable_cores.h)
    // Niceness added to the pool's threads (Linux setpriority; 0..19, 0 =
    // none). Raising it is always permitted, so it is set once, at start:
    // the threads answering the network then preempt compute at once.
    int nice = 0;
  };

  // The pool threads one loop borrowed; Wait() returns when all of them have
  // left the loop. The destructor waits too.
  class Loan {
   public:
    Loan() = default;
    Loan(const Loan&) = delete;
    Loan& operator=(const Loan&) = delete;
    ~Loan() { Wait(); }
    void Wait();

   private:
    friend class ComputePool;
    std::mutex mu_;
    std::condition_variable done_cv_;
    int running_ = 0;
  };

  explicit ComputePool(Options options);
  ComputePool(const ComputePool&) = delete;
  ComputePool& operator=(const ComputePool&) = delete;
  ~ComputePool();

  int threads() const { return threads_; }

  // Runs `task` on a pool thread and returns when it has returned. Jobs run
  // in arrival order; one waits when every thread runs a job, and while
  // threads are lent to loops it takes the first one to come back (each
  // waiting job asks one lent thread to leave). Must not be called from a
  // pool thread (the pool would wait on itself).
  void Run(const std::function<void()>& task);

  // Starts task(slot) on up to `wanted` idle pool threads, slot = first_slot,
  // first_slot + 1, ...; never waits for a thread, and lends none while a
  // job waits. `loan` (not yet used) records them; loan->Wait() before
  // anything the task refers to goes away. A task should poll ShouldLeave()
  // between pieces of work and return when it says so.
  void Lend(int wanted, int first_slot, const std::function<void(int slot)>& task, Loan* loan);

  // True (once per lent thread asked) when the calling thread, running a
  // lent task, should leave its loop because a job is waiting for a thread.
  // False on any thread that is not running a lent task.
  bool ShouldLeave();

  // True on the pool's own threads.
  static bool OnPoolThread();

  // Snapshots, for logs and metrics.
  int jobs_running() const;
  int threads_lent() const;

 private:
  struct LentTask {
    std::function<void(int)> run;
    int slot;
    Loan* loan;
  };
  struct Job {
    const std::function<void()>* run;
    bool done = false;
  };
  void ThreadMain(int nice);
  void UpdateLeaveRequests();  // mu_ held

  const int threads_;
  mutable std::mutex mu_;
  std::condition_variable work_cv_;   // a thread has something to take
  std::condition_variable job_cv_;    // a job finished
  std::condition_variable ready_cv_;  // a thread has started
  int started_ = 0;
  std::deque<Job*> jobs_;            // waiting for a thread, oldest first
  std::deque<LentTask> lent_tasks_;  // promised to idle threads
  int waiting_threads_ = 0;          // threads blocked in work_cv_
  int jobs_running_ = 0;
  int lent_running_ = 0;  // lent tasks started and not finished
  int leaving_ = 0;       // of those, asked to leave and not yet gone
  std::atomic<int> leave_requests_{0};
  bool stopping_ = false;
  std::vector<std::thread> pool_;
};

}  // namespace clawplan
