// ParallelChunks: run `work(chunk)` for chunk = 0 .. chunk_count-1 on up to
// `threads` threads, handing chunks out one at a time (dynamic scheduling:
// rough walls make some chunks several times dearer than others). With a
// ComputePool the extra threads are the pool's idle threads, as many as are
// idle (possibly none), and they may leave between chunks when the pool
// needs them for a waiting job; without one they are started for the call.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

#include "clawplan/compute/compute_pool.h"
#include "clawplan/compute/usable_cores.h"

namespace clawplan {

// Number of worker threads to use for a request of `requested` (0 = the
// usable cores, usable_cores.h, read once per process), never more than
// `chunks` and never less than 1.
inline int EffectiveThreads(int requested, std::size_t chunks) {
  static const int usable = UsableCores();
  int t = requested > 0 ? requested : usable;
  if (t < 1) t = 1;
  if (chunks < static_cast<std::size_t>(t)) t = static_cast<int>(std::max<std::size_t>(chunks, 1));
  return t;
}

// Calls work(chunk, thread_slot) for every chunk; thread_slot in [0, threads)
// identifies the calling worker (for per-thread scratch space). Stops handing
// out chunks once `stop()` returns true (polled before each chunk) and then
// returns false; returns true when every chunk ran. The calling thread is
// worker 0 and runs until the chunks are gone, so every chunk runs however
// few helpers `pool` (nullable: start threads) lends.
template <typename Work>
bool ParallelChunks(std::size_t chunk_count, int threads, ComputePool* pool,
                    const std::function<bool()>& stop, Work&& work) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stopped{false};
  auto worker = [&](int slot) {
    for (;;) {
      if (stopped.load(std::memory_order_relaxed)) return;
      if (slot > 0 && pool != nullptr && pool->ShouldLeave()) return;
      if (stop && stop()) {
        stopped.store(true, std::memory_order_relaxed);
        return;
      }
      const std::size_t chunk = next.fetch_add(1, std::memory_order_relaxed);
      if (chunk >= chunk_count) return;
      work(chunk, slot);
    }
  };
  if (pool != nullptr) {
    ComputePool::Loan loan;
    if (threads > 1 && chunk_count > 1) {
      pool->Lend(
          threads - 1, 1, [&worker](int slot) { worker(slot); }, &loan);
    }
    worker(0);
    loan.Wait();
    return !stopped.load();
  }
  std::vector<std::thread> started;
  for (int t = 1; t < threads; ++t) started.emplace_back(worker, t);
  worker(0);
  for (std::thread& t : started) t.join();
  return !stopped.load();
}

}  // namespace clawplan
