// The discriminator's limits on input points, checked by every entry point
// that takes a cloud (FindContacts, PlanTiles) so that they report the same
// errors.
#pragma once

#include "clawplan/points_view.h"
#include "clawplan/status.h"

namespace clawplan {

// Largest coordinate (and hook radius) magnitude supported, metres. Finite
// is not enough: the geometry squares distances (and multiplies squares),
// so coordinates or a radius near 1e300 overflow to Inf/NaN, which would
// make the radius grid loop forever and its cell conversions undefined. No
// scan is within orders of magnitude of it.
inline constexpr double kMaxCoordinateMagnitudeM = 1e50;

// OK, or INVALID_ARGUMENT for: 2^32 - 1 points or more ("too many points:
// N (at most 4294967294)": indices are 32-bit with one value reserved),
// then, for the first offending point i, "point i has a non-finite
// coordinate" or "point i has a coordinate beyond the supported magnitude
// of 1e50 m".
Status ValidateDiscriminatorPoints(PointsView points);

}  // namespace clawplan
