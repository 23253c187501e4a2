// Cropping a patch to an axis-aligned x, y rectangle.
//
// Coordinates of a Rect are those of PointPatch::points: metres relative to
// PointPatch::origin, in whatever frame the patch is in (normally the wall
// frame, see core/frame/wall_frame.h). To crop by absolute coordinates,
// subtract the patch's origin first.
#pragma once

#include <string>
#include <string_view>

#include "clawplan/point_patch.h"
#include "clawplan/status.h"

namespace clawplan {

// The closed rectangle [x_min, x_max] x [y_min, y_max], metres. A rectangle
// with x_min == x_max (or y_min == y_max) is a valid segment; one with
// x_min > x_max is empty and invalid.
struct Rect {
  double x_min = 0.0;
  double x_max = 0.0;
  double y_min = 0.0;
  double y_max = 0.0;

  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
  // Closed on all sides; false for NaN coordinates.
  bool Contains(double x, double y) const {
    return x >= x_min && x <= x_max && y >= y_min && y <= y_max;
  }
};

// OK iff all four bounds are finite, x_min <= x_max and y_min <= y_max.
// Otherwise INVALID_ARGUMENT naming the field, prefixed by `what`
// (e.g. "crop.x_min must be finite (got nan)").
Status ValidateRect(const Rect& rect, std::string_view what);

// "[x_min, x_max] x [y_min, y_max] m", each bound as NumberText gives it
// (the shortest text that reads back exactly).
std::string RectToString(const Rect& rect);

// The x, y bounding box of the points (relative coordinates). Precondition:
// `patch` is not empty.
Rect XYBounds(const PointPatch& patch);

// Returns the points of `patch` whose x, y lie in `rect` (closed), in their
// original order, with the same origin and source. If `patch` is organized
// and the kept points are exactly a rectangular block of its grid (as for a
// regular axis-aligned height map), the result is organized with that
// block's width and height; otherwise it is unorganized (width = height = 0).
//
// Errors (INVALID_ARGUMENT): empty patch; invalid rect (see ValidateRect);
// a non-finite coordinate (message gives the point index); no point inside
// the rectangle.
Result<PointPatch> CropToRect(const PointPatch& patch, const Rect& rect);

}  // namespace clawplan
