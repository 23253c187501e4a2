// P(a secondary claw catches at least k hooks), from each hook's P(catch).
//
// The hooks of one row sit side by side across the drag direction; where
// they are closer than the texture's correlation length they see the same
// asperities and their catches are correlated (catch_model.h measures the
// phi correlation of parallel paths). Model:
//  - hooks with p = 0 or p = 1 (exact answers) are certain;
//  - the others (0 < p < 1) are independent when the mean pairwise
//    correlation rho of the row is below kIndependentCorrelation, and their
//    count is then Poisson-binomial (exact convolution);
//  - otherwise their count is beta-binomial with the row's mean p and
//    intra-class correlation rho (an exchangeable approximation: every pair
//    is given the mean correlation), shifted by the certain catches.
#pragma once

#include <span>

namespace clawplan {

inline constexpr double kIndependentCorrelation = 1e-3;

// P(at least `k` of the hooks catch), p[i] = P(hook i catches) in [0, 1],
// rho in [0, 1] (clamped), k >= 0 (k = 0 gives 1, k > p.size() gives 0).
double ProbabilityAtLeast(std::span<const double> p, double rho, int k);

// Mean pairwise correlation of `count` hooks `spacing_m` apart given the
// correlation of two paths as a function of their offset.
template <typename Correlation>
double MeanPairCorrelation(int count, double spacing_m, const Correlation& phi) {
  if (count < 2) return 0;
  double sum = 0;
  for (int gap = 1; gap < count; ++gap) sum += (count - gap) * phi(gap * spacing_m);
  return sum / (0.5 * count * (count - 1));
}

}  // namespace clawplan
