#include "server/admission_control.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace clawplan::service {
namespace {

using std::chrono::milliseconds;

void WaitUntil(const std::function<bool()>& condition) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!condition() && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(milliseconds(1));
  }
  ASSERT_TRUE(condition());
}

TEST(ServiceAdmission, FreeWorkerAdmitsAtOnce) {
  AdmissionControl admission(2, 0);
  double queue_s = -1;
  Result<AdmissionControl::Slot> a = admission.Acquire(nullptr, &queue_s);
  ASSERT_TRUE(a.ok());
  EXPECT_GE(queue_s, 0);
  EXPECT_LT(queue_s, 0.1);
  Result<AdmissionControl::Slot> b = admission.Acquire(nullptr);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(admission.running(), 2);
  // No queue: the third is refused.
  Result<AdmissionControl::Slot> c = admission.Acquire(nullptr);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status().code(), StatusCode::kResourceExhausted);
  EXPECT_NE(c.status().message().find("--workers 2"), std::string::npos);
  a->Release();
  EXPECT_EQ(admission.running(), 1);
  EXPECT_TRUE(admission.Acquire(nullptr).ok());  // released again at once
}

TEST(ServiceAdmission, FullQueueRefusesImmediatelyAndWaitersGetSlotsInOrder) {
  AdmissionControl admission(1, 3);
  Result<AdmissionControl::Slot> running = admission.Acquire(nullptr);
  ASSERT_TRUE(running.ok());
  std::mutex mu;
  std::vector<int> order;
  std::vector<std::thread> waiters;
  for (int i = 0; i < 3; ++i) {
    waiters.emplace_back([&, i] {
      Result<AdmissionControl::Slot> slot = admission.Acquire(nullptr);
      ASSERT_TRUE(slot.ok());
      std::lock_guard<std::mutex> lock(mu);
      order.push_back(i);
    });  // the slot is released when the thread's Result goes away
    WaitUntil([&] { return admission.waiting() == i + 1; });
  }
  const auto start = std::chrono::steady_clock::now();
  Result<AdmissionControl::Slot> refused = admission.Acquire(nullptr);
  EXPECT_LT(std::chrono::steady_clock::now() - start, milliseconds(100));
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), StatusCode::kResourceExhausted);

  running->Release();
  for (std::thread& t : waiters) t.join();
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(admission.running(), 0);
  EXPECT_EQ(admission.waiting(), 0);
}

TEST(ServiceAdmission, AbandonedWaitFreesItsPlace) {
  AdmissionControl admission(1, 1);
  Result<AdmissionControl::Slot> running = admission.Acquire(nullptr);
  ASSERT_TRUE(running.ok());
  std::atomic<bool> give_up{false};
  std::thread waiter([&] {
    double queue_s = 0;
    Result<AdmissionControl::Slot> slot =
        admission.Acquire([&] { return give_up.load(); }, &queue_s, 1);
    ASSERT_FALSE(slot.ok());
    EXPECT_EQ(slot.status().code(), StatusCode::kCancelled);
    EXPECT_GT(queue_s, 0);
  });
  WaitUntil([&] { return admission.waiting() == 1; });
  give_up = true;
  waiter.join();
  EXPECT_EQ(admission.waiting(), 0);
  EXPECT_EQ(admission.running(), 1);
  running->Release();
  EXPECT_EQ(admission.running(), 0);
}

TEST(ServiceAdmission, SlotsMoveAndReleaseOnce) {
  AdmissionControl admission(1, 0);
  {
    Result<AdmissionControl::Slot> a = admission.Acquire(nullptr);
    ASSERT_TRUE(a.ok());
    AdmissionControl::Slot moved = std::move(a).value();
    EXPECT_TRUE(moved.held());
    EXPECT_EQ(admission.running(), 1);
    moved.Release();
    moved.Release();
    EXPECT_EQ(admission.running(), 0);
  }
  EXPECT_EQ(admission.running(), 0);
}

}  // namespace
}  // namespace clawplan::service
