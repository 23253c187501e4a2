#include "clawplan/multiscale/row_catch.h"

#include <vector>

#include <gtest/gtest.h>

namespace clawplan {
namespace {

TEST(RowCatch, IndependentHooksArePoissonBinomial) {
  const std::vector<double> p = {0.5, 0.2, 0.9};
  // P(>= 1) = 1 - 0.5 * 0.8 * 0.1
  EXPECT_NEAR(ProbabilityAtLeast(p, 0, 1), 1 - 0.5 * 0.8 * 0.1, 1e-15);
  // P(all 3)
  EXPECT_NEAR(ProbabilityAtLeast(p, 0, 3), 0.5 * 0.2 * 0.9, 1e-15);
  // P(>= 2) = P(2) + P(3)
  const double p2 = (0.5 * 0.2 * 0.1 + 0.5 * 0.8 * 0.9 + 0.5 * 0.2 * 0.9) + 0.5 * 0.2 * 0.9;
  EXPECT_NEAR(ProbabilityAtLeast(p, 0, 2), p2, 1e-15);
  EXPECT_EQ(ProbabilityAtLeast(p, 0, 0), 1);
  EXPECT_EQ(ProbabilityAtLeast(p, 0, 4), 0);
}

TEST(RowCatch, ExactHooksAreCertain) {
  EXPECT_EQ(ProbabilityAtLeast(std::vector<double>{1, 0, 0}, 0, 1), 1);
  EXPECT_EQ(ProbabilityAtLeast(std::vector<double>{1, 0, 0}, 0.5, 2), 0);
  EXPECT_NEAR(ProbabilityAtLeast(std::vector<double>{1, 0.3, 0}, 0, 2), 0.3, 1e-15);
}

TEST(RowCatch, CorrelationLowersTheChanceOfAtLeastOne) {
  const std::vector<double> p(6, 0.4);
  const double independent = ProbabilityAtLeast(p, 0, 1);
  const double some = ProbabilityAtLeast(p, 0.25, 1);
  const double strong = ProbabilityAtLeast(p, 0.9, 1);
  EXPECT_GT(independent, some);
  EXPECT_GT(some, strong);
  EXPECT_GT(strong, 0.4);                                 // never below one hook's
  EXPECT_NEAR(ProbabilityAtLeast(p, 1, 1), 0.4, 1e-15);   // all or none
  // The beta-binomial's mean is the hooks' mean: sum_k P(>= k) = E[K].
  double mean = 0;
  for (int k = 1; k <= 6; ++k) mean += ProbabilityAtLeast(p, 0.25, k);
  EXPECT_NEAR(mean, 6 * 0.4, 1e-9);
}

TEST(RowCatch, MeanPairCorrelationWeighsPairsByGap) {
  auto phi = [](double offset) { return offset < 1.5 ? 0.5 : 0.0; };
  // 3 hooks 1 apart: pairs (0,1), (1,2) at gap 1, (0,2) at gap 2.
  EXPECT_NEAR(MeanPairCorrelation(3, 1.0, phi), (0.5 + 0.5 + 0) / 3, 1e-15);
  EXPECT_EQ(MeanPairCorrelation(1, 1.0, phi), 0);
}

}  // namespace
}  // namespace clawplan
