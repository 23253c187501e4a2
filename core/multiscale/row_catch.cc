#include "clawplan/multiscale/row_catch.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace clawplan {

double ProbabilityAtLeast(std::span<const double> p, double rho, int k) {
  if (k <= 0) return 1;
  if (static_cast<std::size_t>(k) > p.size()) return 0;
  rho = std::clamp(rho, 0.0, 1.0);
  int certain = 0;
  std::vector<double> uncertain;
  for (double q : p) {
    q = std::clamp(q, 0.0, 1.0);
    if (q >= 1) {
      ++certain;
    } else if (q > 0) {
      uncertain.push_back(q);
    }
  }
  const int need = k - certain;
  if (need <= 0) return 1;
  const int m = static_cast<int>(uncertain.size());
  if (need > m) return 0;
  std::vector<double> pmf(static_cast<std::size_t>(m) + 1, 0.0);
  if (rho < kIndependentCorrelation) {
    pmf[0] = 1;
    for (int i = 0; i < m; ++i) {
      const double q = uncertain[static_cast<std::size_t>(i)];
      for (int x = i + 1; x >= 1; --x) {
        pmf[static_cast<std::size_t>(x)] =
            pmf[static_cast<std::size_t>(x)] * (1 - q) + pmf[static_cast<std::size_t>(x - 1)] * q;
      }
      pmf[0] *= 1 - q;
    }
  } else {
    double mean = 0;
    for (double q : uncertain) mean += q;
    mean /= m;
    if (rho >= 1) {
      // Fully correlated: all or none.
      return mean;  // P(all m catch) and need <= m
    }
    // Beta-binomial by its ratio recurrence (std::lgamma writes the global
    // signgam, a data race when poses are evaluated on several threads):
    // pmf(0) = prod_i (b + i) / (a + b + i), pmf(x + 1) / pmf(x) =
    // (m - x) (x + a) / ((x + 1) (m - x - 1 + b)).
    const double a = mean * (1 / rho - 1), b = (1 - mean) * (1 / rho - 1);
    double log_p = 0;
    for (int i = 0; i < m; ++i) log_p += std::log((b + i) / (a + b + i));
    for (int x = 0; x <= m; ++x) {
      pmf[static_cast<std::size_t>(x)] = std::exp(log_p);
      if (x < m) log_p += std::log((m - x) * (x + a) / ((x + 1) * (m - x - 1 + b)));
    }
  }
  double tail = 0;
  for (int x = need; x <= m; ++x) tail += pmf[static_cast<std::size_t>(x)];
  return std::clamp(tail, 0.0, 1.0);
}

}  // namespace clawplan
