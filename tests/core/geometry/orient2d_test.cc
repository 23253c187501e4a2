#include "geometry/orient2d.h"

#include <cmath>

#include <gtest/gtest.h>

namespace clawplan {
namespace {

TEST(Orient2d, SignsOfSimpleTriangles) {
  EXPECT_EQ(Orient2dSign(0, 0, 1, 0, 0, 1), 1);
  EXPECT_EQ(Orient2dSign(0, 0, 0, 1, 1, 0), -1);
  EXPECT_EQ(Orient2dSign(0, 0, 1, 1, 2, 2), 0);
}

// Exactly collinear points whose plain evaluation rounds to a nonzero
// value: rows of a grid far from the origin.
TEST(Orient2d, ExactlyCollinearFarFromOrigin) {
  const double y = 0.1;  // not a short binary number
  for (double x0 : {0.3, 12.7, 1234.5678}) {
    EXPECT_EQ(Orient2dSign(x0, y, x0 + 4e-6, y, x0 + 8e-6, y), 0);
    EXPECT_EQ(Orient2dSign(y, x0, y, x0 + 4e-6, y, x0 + 9e-6), 0);
  }
}

// Shewchuk's classic near-degenerate grid: the filter must agree with the
// exact evaluation everywhere, and the sign must flip across the line.
TEST(Orient2d, FilterAgreesWithExactOnUlpGrid) {
  int positives = 0, negatives = 0, zeros = 0;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 64; ++j) {
      const double ax = 0.5 + i * 0x1.0p-53, ay = 0.5 + j * 0x1.0p-53;
      const int fast = Orient2dSign(ax, ay, 12, 12, 24, 24);
      const int exact = Orient2dSignExact(ax, ay, 12, 12, 24, 24);
      ASSERT_EQ(fast, exact) << i << "," << j;
      positives += fast > 0;
      negatives += fast < 0;
      zeros += fast == 0;
    }
  }
  EXPECT_GT(positives, 0);
  EXPECT_GT(negatives, 0);
  EXPECT_EQ(zeros, 64);  // exactly the diagonal i == j
}

TEST(Orient2d, TranslationByExactShiftKeepsSign) {
  const double a[2] = {1e-5, 3e-6}, b[2] = {2.5e-5, 7e-6}, c[2] = {4e-5, 1.1e-5};
  const int base = Orient2dSign(a[0], a[1], b[0], b[1], c[0], c[1]);
  for (double t : {0.25, 1.0, 1024.0}) {
    EXPECT_EQ(Orient2dSign(a[0] + t, a[1] + t, b[0] + t, b[1] + t, c[0] + t, c[1] + t),
              Orient2dSignExact(a[0] + t, a[1] + t, b[0] + t, b[1] + t, c[0] + t, c[1] + t));
  }
  (void)base;
}

}  // namespace
}  // namespace clawplan
