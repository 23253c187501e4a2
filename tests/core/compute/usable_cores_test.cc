#include "clawplan/compute/usable_cores.h"

#include <sched.h>

#include <thread>

#include <gtest/gtest.h>

namespace clawplan {
namespace {

TEST(CoresFromCpuMaxTest, QuotaOverPeriodRoundedUp) {
  EXPECT_EQ(CoresFromCpuMax("200000 100000\n"), 2);
  EXPECT_EQ(CoresFromCpuMax("150000 100000"), 2);
  EXPECT_EQ(CoresFromCpuMax("100000 100000"), 1);
  EXPECT_EQ(CoresFromCpuMax("50000 100000"), 1);  // half a core still runs one thread
}

TEST(CoresFromCpuMaxTest, NoLimitOrUnreadableTextIsNoQuota) {
  EXPECT_EQ(CoresFromCpuMax("max 100000\n"), std::nullopt);
  EXPECT_EQ(CoresFromCpuMax(""), std::nullopt);
  EXPECT_EQ(CoresFromCpuMax("lots 100000"), std::nullopt);
  EXPECT_EQ(CoresFromCpuMax("100000"), std::nullopt);
  EXPECT_EQ(CoresFromCpuMax("0 100000"), std::nullopt);
  EXPECT_EQ(CoresFromCpuMax("100000 0"), std::nullopt);
}

TEST(CoresFromCfsQuotaTest, VersionOneFiles) {
  EXPECT_EQ(CoresFromCfsQuota("300000\n", "100000\n"), 3);
  EXPECT_EQ(CoresFromCfsQuota("-1\n", "100000\n"), std::nullopt);
  EXPECT_EQ(CoresFromCfsQuota("x", "100000"), std::nullopt);
}

TEST(UsableCoresTest, AtLeastOneAndNoMoreThanTheMachine) {
  const int cores = UsableCores();
  EXPECT_GE(cores, 1);
  EXPECT_LE(cores, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
}

TEST(UsableCoresTest, FollowsTheAffinityMask) {
  cpu_set_t saved;
  ASSERT_EQ(sched_getaffinity(0, sizeof(saved), &saved), 0);
  int first = -1;
  for (int c = 0; c < CPU_SETSIZE && first < 0; ++c) {
    if (CPU_ISSET(c, &saved)) first = c;
  }
  ASSERT_GE(first, 0);
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  ASSERT_EQ(sched_setaffinity(0, sizeof(one), &one), 0);
  const int cores = UsableCores();
  ASSERT_EQ(sched_setaffinity(0, sizeof(saved), &saved), 0);
  EXPECT_EQ(cores, 1);
}

}  // namespace
}  // namespace clawplan
