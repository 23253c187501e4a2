#include "clawplan/compute/compute_pool.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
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

TEST(ComputePoolTest, ASeatedLoopGetsTheIdleHelpersAndNoMore) {
  ComputePool pool(3);
  std::this_thread::sleep_for(20ms);  // helpers started and idle
  ComputePool::Seat seat = pool.TakeSeat();
  Concurrency c;
  std::vector<int> runs(200, 0);
  ASSERT_TRUE(ParallelChunks(runs.size(), 8, &pool, nullptr, [&](std::size_t k, int slot) {
    EXPECT_GE(slot, 0);
    EXPECT_LT(slot, 3);  // the caller and at most capacity - 1 helpers
    c.Enter();
    std::this_thread::sleep_for(200us);
    ++runs[k];
    c.Leave();
  }));
  for (int r : runs) EXPECT_EQ(r, 1);
  EXPECT_LE(c.most.load(), 3);
  EXPECT_GE(c.most.load(), 2);  // it did borrow
  EXPECT_EQ(pool.helpers_busy(), 0);
}

TEST(ComputePoolTest, AFullBudgetLendsNothingAndTheCallerDoesEveryChunk) {
  ComputePool pool(2);
  std::this_thread::sleep_for(20ms);
  ComputePool::Seat a = pool.TakeSeat();
  ComputePool::Seat b = pool.TakeSeat();  // e.g. another analysis
  std::vector<int> slots(64, -1);
  ASSERT_TRUE(ParallelChunks(slots.size(), 4, &pool, nullptr,
                             [&](std::size_t k, int slot) { slots[k] = slot; }));
  for (int s : slots) EXPECT_EQ(s, 0);
  EXPECT_EQ(pool.seats(), 2);
  b.Leave();
  EXPECT_EQ(pool.seats(), 1);
}

TEST(ComputePoolTest, ANewSeatTakesAHelperBackBetweenChunks) {
  ComputePool pool(2);
  std::this_thread::sleep_for(20ms);
  ComputePool::Seat first = pool.TakeSeat();
  std::atomic<bool> second_seated{false};
  std::atomic<int> helper_chunks_after{0};
  std::atomic<int> helper_chunks_before{0};
  std::vector<int> runs(1000, 0);
  std::thread second([&] {
    std::this_thread::sleep_for(30ms);  // the loop below has its helper by now
    ComputePool::Seat seat = pool.TakeSeat();
    // A chunk already started may finish (0.5 ms); then the helper leaves.
    // The margin is for a loaded machine's scheduling.
    std::this_thread::sleep_for(50ms);
    second_seated = true;
    std::this_thread::sleep_for(100ms);
  });
  ASSERT_TRUE(ParallelChunks(runs.size(), 2, &pool, nullptr, [&](std::size_t k, int slot) {
    if (slot == 1) ++(second_seated ? helper_chunks_after : helper_chunks_before);
    std::this_thread::sleep_for(500us);
    ++runs[k];
  }));
  second.join();
  for (int r : runs) EXPECT_EQ(r, 1);
  EXPECT_GT(helper_chunks_before.load(), 0);
  EXPECT_EQ(helper_chunks_after.load(), 0);
}

TEST(ComputePoolTest, LoopsReuseTheSameHelperThreads) {
  ComputePool pool(2);
  std::this_thread::sleep_for(20ms);
  std::mutex mu;
  std::set<std::thread::id> helpers;
  for (int loop = 0; loop < 20; ++loop) {
    ParallelChunks(16, 2, &pool, nullptr, [&](std::size_t, int slot) {
      std::this_thread::sleep_for(100us);
      if (slot == 0) return;
      std::lock_guard<std::mutex> lock(mu);
      helpers.insert(std::this_thread::get_id());
    });
  }
  EXPECT_EQ(helpers.size(), 1u);  // capacity 2: one helper, never a new thread
}

TEST(ComputePoolTest, OnlyHelpersAreAskedToLeave) {
  ComputePool pool(2);
  ComputePool::Seat a = pool.TakeSeat();
  ComputePool::Seat b = pool.TakeSeat();
  ComputePool::Seat c = pool.TakeSeat();  // over budget, but no helper is out
  EXPECT_FALSE(pool.ShouldLeave());
  EXPECT_EQ(pool.helpers_busy(), 0);
}

TEST(ComputePoolTest, StopEndsALoopThatBorrowed) {
  ComputePool pool(2);
  std::this_thread::sleep_for(20ms);
  std::atomic<int> done{0};
  const bool finished = ParallelChunks(
      1000, 2, &pool, [&] { return done.load() >= 10; },
      [&](std::size_t, int) {
        std::this_thread::sleep_for(100us);
        ++done;
      });
  EXPECT_FALSE(finished);
  EXPECT_LT(done.load(), 1000);
  EXPECT_EQ(pool.helpers_busy(), 0);
}

// The pool changes who runs a chunk, never the answer: the contacts of a
// rough wall are the same with a pool, without one, and with the budget
// taken back part-way.
TEST(ComputePoolTest, FindContactsIsTheSameWithAPool) {
  RoughWallOptions wall;
  wall.nx = wall.ny = 120;
  wall.seed = 7;
  const PointPatch patch = MakeGaussianRoughWall(wall);
  DiscriminatorOptions options;
  options.hook_radius_m = 10e-6;
  options.num_threads = 1;
  Result<ContactSet> alone = FindContacts(patch.points, options);
  ASSERT_TRUE(alone.ok()) << alone.status().message();

  ComputePool pool(2);
  std::this_thread::sleep_for(20ms);
  ComputePool::Seat seat = pool.TakeSeat();
  options.num_threads = 0;
  options.compute_pool = &pool;
  std::thread rival([&] {
    std::this_thread::sleep_for(5ms);
    ComputePool::Seat other = pool.TakeSeat();
    std::this_thread::sleep_for(20ms);
  });
  Result<ContactSet> pooled = FindContacts(patch.points, options);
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
