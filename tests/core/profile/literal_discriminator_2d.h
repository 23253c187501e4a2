// The literal reading of the spec's 2D discriminator, the oracle of
// Discriminate2D. It follows the spec's steps in the spec's order, with no
// index, no window and no shortcut: recursive midpoint insertion ("split
// while a piece is longer than l(1 + tau)"), then reversal, then for every
// segment a scan of every profile point (its own end points included).
// O(N^2). Inputs are assumed valid (the tests check validation on the fast
// path).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "clawplan/profile/profile.h"

namespace clawplan::test_support {

struct LiteralOptions2D {
  double r = 10e-6;
  double theta_min = 0.7;
  Eigen::Vector2d d = Eigen::Vector2d(0.0, -1.0);
  double l = 0;
  double tau = 1e-9;
  bool include_boundary = false;
};

struct LiteralSegment2D {
  bool zero_length = false;
  double theta = 0;  // NaN for zero length
  bool empty = false;
  bool boundary = false;
  bool contactable = false;
  bool graspable = false;
};

struct LiteralResult2D {
  std::vector<ProfilePoint> points;  // interpolated, bottom to top
  bool reversed = false;
  std::vector<LiteralSegment2D> segments;
  std::vector<std::size_t> graspable_points;  // sorted, unique
};

LiteralResult2D LiteralDiscriminate2D(const std::vector<ProfilePoint>& input,
                                      const LiteralOptions2D& options);

}  // namespace clawplan::test_support
