#include "clawplan/compute/compute_pool.h"

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <latch>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/synth/synthetic_wall.h"
#include "discriminator/parallel_chunks.h"

namespace clawplan {
namespace {

using namespace std::chrono_literals;

ComputePool::Options Threads(int n, int nice = 0) { return ComputePool::Options{n, nice}; }

// Counts the workers inside a chunk at once and the most ever seen.
struct Concurrency {
  std::atomic<int> now{0};
  std::atomic<int> most{0};
  void Enter() {
    const int n = ++now;
    int m = most.load();
    while (n > m && !most.compare_exchange_weak(m, n)) {
    }
  }
  void Leave() { --now; }
};

TEST(ComputePoolTest, RunExecutesTheJobOnAPoolThreadAndWaitsForIt) {
  ComputePool pool(Threads(2));
  EXPECT_FALSE(ComputePool::OnPoolThread());
  bool on_pool = false;
  std::thread::id id;
  pool.Run([&] {
    std::this_thread::sleep_for(10ms);
    on_pool = ComputePool::OnPoolThread();
    id = std::this_thread::get_id();
  });
  EXPECT_TRUE(on_pool);  // written before Run returned
  EXPECT_NE(id, std::this_thread::get_id());
  EXPECT_EQ(pool.jobs_running(), 0);
}

TEST(ComputePoolTest, AJobsLoopGetsTheIdleThreadsAndNoMore) {
  ComputePool pool(Threads(3));
  Concurrency c;
  std::vector<int> runs(200, 0);
  pool.Run([&] {
    ASSERT_TRUE(ParallelChunks(runs.size(), 8, &pool, nullptr, [&](std::size_t k, int slot) {
      EXPECT_GE(slot, 0);
      EXPECT_LT(slot, 3);  // the job's own thread and at most two idle ones
      c.Enter();
      std::this_thread::sleep_for(200us);
      ++runs[k];
      c.Leave();
    }));
  });
  for (int r : runs) EXPECT_EQ(r, 1);
  EXPECT_LE(c.most.load(), 3);
  EXPECT_GE(c.most.load(), 2);  // it did borrow
  EXPECT_EQ(pool.threads_lent(), 0);
}

TEST(ComputePoolTest, ABusyPoolLendsNothingAndTheJobDoesEveryChunk) {
  ComputePool pool(Threads(2));
  std::latch other_started(1), release(1);
  std::thread other([&] {
    pool.Run([&] {
      other_started.count_down();
      release.wait();  // another analysis, holding the second thread
    });
  });
  other_started.wait();
  std::vector<int> slots(64, -1);
  pool.Run([&] {
    ASSERT_TRUE(ParallelChunks(slots.size(), 4, &pool, nullptr,
                               [&](std::size_t k, int slot) { slots[k] = slot; }));
  });
  release.count_down();
  other.join();
  for (int s : slots) EXPECT_EQ(s, 0);
}

// A job that arrives while its thread is lent to another job's loop gets it
// back at the lent thread's next chunk boundary, long before the loop ends.
TEST(ComputePoolTest, AWaitingJobTakesALentThreadBackBetweenChunks) {
  ComputePool pool(Threads(2));
  std::atomic<bool> second_started{false};
  std::atomic<int> lent_chunks_after{0}, lent_chunks_before{0}, own_chunks_after{0};
  std::vector<int> runs(2000, 0);
  std::thread second([&] {
    std::this_thread::sleep_for(30ms);  // the loop below has borrowed by now
    pool.Run([&] { second_started = true; });
  });
  pool.Run([&] {
    ASSERT_TRUE(ParallelChunks(runs.size(), 2, &pool, nullptr, [&](std::size_t k, int slot) {
      const bool after = second_started;
      if (slot == 1) ++(after ? lent_chunks_after : lent_chunks_before);
      if (slot == 0 && after) ++own_chunks_after;
      std::this_thread::sleep_for(500us);
      ++runs[k];
    }));
  });
  second.join();
  for (int r : runs) EXPECT_EQ(r, 1);
  EXPECT_GT(lent_chunks_before.load(), 0);
  // The second job ran on the lent thread once it left: never both.
  EXPECT_EQ(lent_chunks_after.load(), 0);
  EXPECT_GT(own_chunks_after.load(), 0) << "the second job waited for the whole loop";
}

TEST(ComputePoolTest, LoopsReuseThePoolsThreads) {
  ComputePool pool(Threads(2));
  std::mutex mu;
  std::set<std::thread::id> seen;
  for (int loop = 0; loop < 20; ++loop) {
    pool.Run([&] {
      ParallelChunks(16, 2, &pool, nullptr, [&](std::size_t, int) {
        std::this_thread::sleep_for(100us);
        std::lock_guard<std::mutex> lock(mu);
        seen.insert(std::this_thread::get_id());
      });
    });
  }
  EXPECT_LE(seen.size(), 2u);  // never a thread started for a call
  EXPECT_FALSE(seen.count(std::this_thread::get_id()));
}

TEST(ComputePoolTest, OnlyLentThreadsAreAskedToLeave) {
  ComputePool pool(Threads(1));
  EXPECT_FALSE(pool.ShouldLeave());
  bool asked = true;
  pool.Run([&] { asked = pool.ShouldLeave(); });
  EXPECT_FALSE(asked);
}

TEST(ComputePoolTest, StopEndsALoopThatBorrowed) {
  ComputePool pool(Threads(2));
  std::atomic<int> done{0};
  bool finished = true;
  pool.Run([&] {
    finished = ParallelChunks(
        1000, 2, &pool, [&] { return done.load() >= 10; },
        [&](std::size_t, int) {
          std::this_thread::sleep_for(100us);
          ++done;
        });
  });
  EXPECT_FALSE(finished);
  EXPECT_LT(done.load(), 1000);
  EXPECT_EQ(pool.threads_lent(), 0);
}

TEST(ComputePoolTest, ThreadsRunAtTheNicenessAsked) {
  ComputePool pool(Threads(1, 7));
  int nice = -100;
  pool.Run([&] {
    errno = 0;
    nice = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
  });
  // At least 7: a process started nicer than that keeps its own niceness.
  EXPECT_GE(nice, 7);
}

// The pool changes who runs a chunk, never the answer: the contacts of a
// rough wall are the same with a pool, without one, and with a lent thread
// taken back part-way by another job.
TEST(ComputePoolTest, FindContactsIsTheSameOnThePool) {
  RoughWallOptions wall;
  wall.nx = wall.ny = 120;
  wall.seed = 7;
  const PointPatch patch = MakeGaussianRoughWall(wall);
  DiscriminatorOptions options;
  options.hook_radius_m = 10e-6;
  options.num_threads = 1;
  Result<ContactSet> alone = FindContacts(patch.points, options);
  ASSERT_TRUE(alone.ok()) << alone.status().message();

  ComputePool pool(Threads(2));
  options.num_threads = 0;
  options.compute_pool = &pool;
  std::thread rival([&] {
    std::this_thread::sleep_for(5ms);
    pool.Run([] { std::this_thread::sleep_for(20ms); });
  });
  Result<ContactSet> pooled = InvalidArgument("not run");
  pool.Run([&] { pooled = FindContacts(patch.points, options); });
  rival.join();
  ASSERT_TRUE(pooled.ok()) << pooled.status().message();
  ASSERT_EQ(pooled->contacts.size(), alone->contacts.size());
  for (std::size_t i = 0; i < alone->contacts.size(); ++i) {
    ASSERT_EQ(pooled->contacts[i].triangle, alone->contacts[i].triangle) << i;
    ASSERT_EQ(pooled->contacts[i].centre, alone->contacts[i].centre) << i;
  }
  EXPECT_EQ(pooled->contactable_triangle_count, alone->contactable_triangle_count);
}

}  // namespace
}  // namespace clawplan
