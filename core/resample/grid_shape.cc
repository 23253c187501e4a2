#include "clawplan/resample/grid_shape.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

namespace clawplan {
namespace {

std::optional<RegularGrid> Reject(std::string* why_not, std::string reason) {
  if (why_not != nullptr) *why_not = std::move(reason);
  return std::nullopt;
}

}  // namespace

std::optional<RegularGrid> InferGridShape(const std::vector<Eigen::Vector3d>& points,
                                          double relative_tolerance, std::string* why_not) {
  const std::size_t n = points.size();
  if (n < 4) {
    return Reject(why_not, std::to_string(n) + " points: a grid needs at least 2 x 2");
  }
  auto step = [&](std::size_t i) -> Eigen::Vector2d {
    return points[i].head<2>() - points[i - 1].head<2>();
  };
  const Eigen::Vector2d s = step(1);
  const double s_len = s.norm();
  if (!(s_len > 0.0) || !std::isfinite(s_len)) {
    return Reject(why_not, "points 0 and 1 do not step by a finite non-zero x, y distance");
  }
  // Written so that a NaN threshold or difference counts as a break.
  const double threshold = std::max(0.01, 5.0 * relative_tolerance) * s_len;
  auto steps_like_first = [&](std::size_t i) { return (step(i) - s).norm() <= threshold; };

  std::size_t w = 2;
  while (w < n && steps_like_first(w)) ++w;
  if (w == n) return Reject(why_not, "the step breaks nowhere: the points form one row");
  if (n % w != 0) {
    return Reject(why_not, "the first row has " + std::to_string(w) + " points, but " +
                               std::to_string(n) + " points are not a whole number of rows");
  }
  for (std::size_t i = w + 1; i < 2 * w; ++i) {
    if (!steps_like_first(i)) {
      return Reject(why_not, "the first row has " + std::to_string(w) + " points, but point " +
                                 std::to_string(i) + " of the second row breaks its step");
    }
  }
  return DetectRegularGrid(points, w, n / w, relative_tolerance, why_not);
}

}  // namespace clawplan
