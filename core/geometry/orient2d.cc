#include "geometry/orient2d.h"

#include <cmath>

namespace clawplan {
namespace {

// Error-free transformations (Dekker, Knuth; as used by Shewchuk's robust
// predicates): a + b == s + e and a * b == p + e exactly, in round-to-nearest.
inline void TwoSum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a;
  const double av = s - bv;
  e = (a - av) + (b - bv);
}

inline void TwoProduct(double a, double b, double& p, double& e) {
  p = a * b;
  e = std::fma(a, b, -p);
}

// Adds `b` to the nonoverlapping expansion e[0..n) (increasing magnitude),
// in place; returns the new length (n + 1). Shewchuk's Grow-Expansion.
inline int GrowExpansion(double* e, int n, double b) {
  double q = b;
  for (int i = 0; i < n; ++i) {
    double s, err;
    TwoSum(q, e[i], s, err);
    e[i] = err;
    q = s;
  }
  e[n] = q;
  return n + 1;
}

inline int SignOf(double v) { return (v > 0) - (v < 0); }

}  // namespace

int Orient2dSignExact(double ax, double ay, double bx, double by, double cx, double cy) {
  // (bx-ax)(cy-ay) - (by-ay)(cx-ax) expands (the ax*ay terms cancel) into
  // bx*cy - bx*ay - ax*cy - by*cx + by*ax + ay*cx: six products, each
  // exactly two doubles, summed exactly.
  const double f[6][2] = {{bx, cy}, {-bx, ay}, {-ax, cy}, {-by, cx}, {by, ax}, {ay, cx}};
  double e[12];
  int n = 0;
  for (const auto& pair : f) {
    double p, err;
    TwoProduct(pair[0], pair[1], p, err);
    n = GrowExpansion(e, n, err);
    n = GrowExpansion(e, n, p);
  }
  // The expansion is nonoverlapping with increasing magnitude, so its sign
  // is the sign of its last nonzero component.
  for (int i = n - 1; i >= 0; --i) {
    if (e[i] != 0) return SignOf(e[i]);
  }
  return 0;
}

int Orient2dSign(double ax, double ay, double bx, double by, double cx, double cy) {
  const double left = (bx - ax) * (cy - ay);
  const double right = (by - ay) * (cx - ax);
  const double det = left - right;
  // Shewchuk's bound for the plain evaluation: if |det| exceeds it, the
  // rounded sign is the exact sign. 2^-53 is the unit roundoff.
  constexpr double kEpsilon = 1.1102230246251565e-16;
  constexpr double kErrBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
  const double bound = kErrBound * (std::fabs(left) + std::fabs(right));
  if (det > bound || -det > bound) return SignOf(det);
  return Orient2dSignExact(ax, ay, bx, by, cx, cy);
}

}  // namespace clawplan
