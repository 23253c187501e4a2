#include "discriminator/point_validation.h"

#include <cstdint>
#include <limits>
#include <string>

namespace clawplan {

Status ValidateDiscriminatorPoints(PointsView points) {
  if (points.size() >= std::numeric_limits<std::uint32_t>::max()) {
    return InvalidArgument("too many points: " + std::to_string(points.size()) +
                           " (at most 4294967294)");
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto p = points[i];
    if (!p.allFinite()) {
      return InvalidArgument("point " + std::to_string(i) + " has a non-finite coordinate");
    }
    if (!(p.cwiseAbs().maxCoeff() <= kMaxCoordinateMagnitudeM)) {
      return InvalidArgument("point " + std::to_string(i) +
                             " has a coordinate beyond the supported magnitude of 1e50 m");
    }
  }
  return Status::Ok();
}

}  // namespace clawplan
