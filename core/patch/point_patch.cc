#include "clawplan/point_patch.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace clawplan {

BoundingBox ComputeBoundingBox(const std::vector<Eigen::Vector3d>& points) {
  BoundingBox box;
  if (points.empty()) return box;
  box.min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  box.max = -box.min;
  for (const Eigen::Vector3d& p : points) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

Eigen::Vector3d CentreOrigin(PointPatch& patch) {
  if (patch.points.empty()) return Eigen::Vector3d::Zero();
  const BoundingBox box = ComputeBoundingBox(patch.points);
  constexpr double kQuantum = 1.0 / 1024.0;  // metres
  Eigen::Vector3d shift;
  for (int k = 0; k < 3; ++k) {
    shift[k] = std::round(0.5 * (box.min[k] + box.max[k]) / kQuantum) * kQuantum;
  }
  if (shift.isZero()) return shift;
  for (Eigen::Vector3d& p : patch.points) p -= shift;
  patch.origin += shift;
  return shift;
}

}  // namespace clawplan
