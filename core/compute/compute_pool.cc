#include "clawplan/compute/compute_pool.h"

#include <algorithm>

namespace clawplan {
namespace {

// Set on the pool's own helper threads: only they are ever asked to leave.
thread_local bool tls_is_helper = false;

}  // namespace

ComputePool::Seat& ComputePool::Seat::operator=(Seat&& other) noexcept {
  if (this != &other) {
    Leave();
    pool_ = other.pool_;
    other.pool_ = nullptr;
  }
  return *this;
}

void ComputePool::Seat::Leave() {
  if (pool_ == nullptr) return;
  std::lock_guard<std::mutex> lock(pool_->mu_);
  --pool_->seats_;
  // Fewer seats: a request to leave that is no longer needed is withdrawn.
  const int excess = std::max(0, pool_->seats_ + pool_->busy_ - pool_->capacity_);
  if (pool_->leave_requests_.load() > excess) pool_->leave_requests_.store(excess);
  pool_ = nullptr;
}

void ComputePool::Loan::Wait() {
  std::unique_lock<std::mutex> lock(mu_);
  done_cv_.wait(lock, [this] { return running_ == 0; });
}

ComputePool::ComputePool(int capacity) : capacity_(std::max(1, capacity)) {
  helpers_.reserve(static_cast<std::size_t>(capacity_ - 1));
  for (int i = 1; i < capacity_; ++i) helpers_.emplace_back([this] { HelperMain(); });
}

ComputePool::~ComputePool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
  }
  work_cv_.notify_all();
  for (std::thread& t : helpers_) t.join();
}

ComputePool::Seat ComputePool::TakeSeat() {
  std::lock_guard<std::mutex> lock(mu_);
  ++seats_;
  // Helpers beyond the budget are asked to leave; those already asked count.
  const int excess = seats_ + busy_ - capacity_;
  const int asked = leave_requests_.load();
  if (excess > asked) leave_requests_.store(std::min(excess, busy_));
  return Seat(this);
}

void ComputePool::Lend(int wanted, int first_slot, const std::function<void(int slot)>& task,
                       Loan* loan) {
  int k = 0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    k = std::min({wanted, idle_, capacity_ - seats_ - busy_});
    if (k <= 0 || leave_requests_.load() > 0) return;
    idle_ -= k;
    busy_ += k;
    {
      std::lock_guard<std::mutex> loan_lock(loan->mu_);
      loan->helpers_ += k;
      loan->running_ += k;
    }
    for (int i = 0; i < k; ++i) tasks_.push_back(Task{task, first_slot + i, loan});
  }
  if (k == 1) {
    work_cv_.notify_one();
  } else {
    work_cv_.notify_all();
  }
}

bool ComputePool::ShouldLeave() {
  if (!tls_is_helper || leave_requests_.load(std::memory_order_relaxed) == 0) return false;
  std::lock_guard<std::mutex> lock(mu_);
  const int asked = leave_requests_.load();
  if (asked == 0) return false;
  leave_requests_.store(asked - 1);
  return true;
}

int ComputePool::seats() const {
  std::lock_guard<std::mutex> lock(mu_);
  return seats_;
}

int ComputePool::helpers_busy() const {
  std::lock_guard<std::mutex> lock(mu_);
  return busy_;
}

void ComputePool::HelperMain() {
  tls_is_helper = true;
  std::unique_lock<std::mutex> lock(mu_);
  ++idle_;
  for (;;) {
    work_cv_.wait(lock, [this] { return stopping_ || !tasks_.empty(); });
    if (tasks_.empty()) return;  // stopping, nothing promised
    Task task = std::move(tasks_.front());
    tasks_.pop_front();
    lock.unlock();
    task.run(task.slot);
    lock.lock();
    Finish(task.loan);
  }
}

// Called with mu_ held by the helper that ran one of `loan`'s tasks.
void ComputePool::Finish(Loan* loan) {
  --busy_;
  ++idle_;
  const int excess = std::max(0, seats_ + busy_ - capacity_);
  if (leave_requests_.load() > excess) leave_requests_.store(excess);
  std::lock_guard<std::mutex> loan_lock(loan->mu_);
  if (--loan->running_ == 0) loan->done_cv_.notify_all();
}

}  // namespace clawplan
