#include "clawplan/finite_points.h"

#include <limits>
#include <string>

namespace clawplan {

std::size_t CountFinitePoints(PointsView points) {
  std::size_t finite = 0;
  for (std::size_t i = 0; i < points.size(); ++i) finite += IsFinitePoint(points[i]) ? 1 : 0;
  return finite;
}

Result<FiniteSubset> DropNonFinitePoints(PointPatch& patch) {
  // One value of uint32 stays reserved, as in ValidateDiscriminatorPoints.
  constexpr std::size_t kMaxPoints = std::numeric_limits<std::uint32_t>::max() - 1;
  if (patch.size() > kMaxPoints) {
    return InvalidArgument("too many points: " + std::to_string(patch.size()) + " (at most " +
                           std::to_string(kMaxPoints) + ")");
  }
  FiniteSubset subset;
  subset.received = patch.size();
  subset.kept.reserve(patch.size());
  std::size_t out = 0;
  for (std::size_t i = 0; i < patch.size(); ++i) {
    if (!IsFinitePoint(patch.points[i])) continue;
    subset.kept.push_back(static_cast<std::uint32_t>(i));
    patch.points[out++] = patch.points[i];
  }
  if (out < patch.size()) {
    patch.points.resize(out);
    patch.points.shrink_to_fit();
    patch.width = 0;
    patch.height = 0;
  }
  return subset;
}

}  // namespace clawplan
