#include "clawplan/compute/compute_pool.h"

#include <algorithm>

#if defined(__linux__)
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace clawplan {
namespace {

thread_local bool tls_on_pool = false;  // one of a pool's threads
thread_local bool tls_lent = false;     // running a lent task now
thread_local bool tls_leaving = false;  // asked to leave that task

}  // namespace

void ComputePool::Loan::Wait() {
  std::unique_lock<std::mutex> lock(mu_);
  done_cv_.wait(lock, [this] { return running_ == 0; });
}

ComputePool::ComputePool(Options options) : threads_(std::max(1, options.threads)) {
  const int nice = std::clamp(options.nice, 0, 19);
  pool_.reserve(static_cast<std::size_t>(threads_));
  for (int i = 0; i < threads_; ++i) pool_.emplace_back([this, nice] { ThreadMain(nice); });
  // Every thread waiting for work before the first loop asks for some.
  std::unique_lock<std::mutex> lock(mu_);
  ready_cv_.wait(lock, [this] { return started_ == threads_; });
}

ComputePool::~ComputePool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
  }
  work_cv_.notify_all();
  for (std::thread& t : pool_) t.join();
}

bool ComputePool::OnPoolThread() { return tls_on_pool; }

void ComputePool::Run(const std::function<void()>& task) {
  if (tls_on_pool) {  // a job inside a job: its thread is already the pool's
    task();
    return;
  }
  Job job{&task};
  std::unique_lock<std::mutex> lock(mu_);
  jobs_.push_back(&job);
  UpdateLeaveRequests();
  work_cv_.notify_one();
  job_cv_.wait(lock, [&job] { return job.done; });
}

void ComputePool::Lend(int wanted, int first_slot, const std::function<void(int slot)>& task,
                       Loan* loan) {
  int k = 0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (!jobs_.empty()) return;  // the idle threads are the waiting jobs'
    k = std::min(wanted, waiting_threads_ - static_cast<int>(lent_tasks_.size()));
    if (k <= 0) return;
    {
      std::lock_guard<std::mutex> loan_lock(loan->mu_);
      loan->running_ += k;
    }
    for (int i = 0; i < k; ++i) lent_tasks_.push_back(LentTask{task, first_slot + i, loan});
  }
  if (k == 1) {
    work_cv_.notify_one();
  } else {
    work_cv_.notify_all();
  }
}

bool ComputePool::ShouldLeave() {
  if (!tls_lent || tls_leaving || leave_requests_.load(std::memory_order_relaxed) == 0) {
    return false;
  }
  std::lock_guard<std::mutex> lock(mu_);
  const int asked = leave_requests_.load();
  if (asked == 0) return false;
  leave_requests_.store(asked - 1);
  ++leaving_;
  tls_leaving = true;
  return true;
}

int ComputePool::jobs_running() const {
  std::lock_guard<std::mutex> lock(mu_);
  return jobs_running_;
}

int ComputePool::threads_lent() const {
  std::lock_guard<std::mutex> lock(mu_);
  return lent_running_;
}

// Jobs that no idle thread will take (the idle ones go to the lent tasks
// already queued first) wait for a lent thread to come back: ask as many
// lent threads to leave, counting those already leaving.
void ComputePool::UpdateLeaveRequests() {
  const int free_for_jobs = std::max(0, waiting_threads_ - static_cast<int>(lent_tasks_.size()));
  const int deficit = std::max(0, static_cast<int>(jobs_.size()) - free_for_jobs);
  leave_requests_.store(std::max(0, std::min(deficit, lent_running_) - leaving_));
}

void ComputePool::ThreadMain(int nice) {
  tls_on_pool = true;
#if defined(__linux__)
  // Per thread on Linux; raising niceness needs no privilege. A failure
  // leaves the thread at the process's priority, which is still correct.
  if (nice > 0) (void)setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), nice);
#else
  (void)nice;
#endif
  std::unique_lock<std::mutex> lock(mu_);
  bool first = true;
  for (;;) {
    if (lent_tasks_.empty() && jobs_.empty()) {
      if (stopping_) return;
      ++waiting_threads_;
      if (first) {
        first = false;
        ++started_;
        ready_cv_.notify_all();
      }
      work_cv_.wait(lock, [this] { return stopping_ || !lent_tasks_.empty() || !jobs_.empty(); });
      --waiting_threads_;
      continue;
    }
    // Lent tasks first: they were promised to idle threads, and one that
    // starts while a job waits leaves before its first chunk.
    if (!lent_tasks_.empty()) {
      LentTask task = std::move(lent_tasks_.front());
      lent_tasks_.pop_front();
      ++lent_running_;
      UpdateLeaveRequests();
      lock.unlock();
      tls_lent = true;
      task.run(task.slot);
      tls_lent = false;
      lock.lock();
      --lent_running_;
      if (tls_leaving) {
        --leaving_;
        tls_leaving = false;
      }
      std::lock_guard<std::mutex> loan_lock(task.loan->mu_);
      if (--task.loan->running_ == 0) task.loan->done_cv_.notify_all();
      continue;  // a waiting job is taken next, then the requests recounted
    }
    Job* job = jobs_.front();
    jobs_.pop_front();
    ++jobs_running_;
    UpdateLeaveRequests();
    lock.unlock();
    (*job->run)();
    lock.lock();
    --jobs_running_;
    job->done = true;
    job_cv_.notify_all();
  }
}

}  // namespace clawplan
