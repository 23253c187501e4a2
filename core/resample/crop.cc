#include "clawplan/resample/crop.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "clawplan/number_text.h"

namespace clawplan {

Status ValidateRect(const Rect& rect, std::string_view what) {
  const std::string p(what);
  const struct {
    const char* name;
    double value;
  } fields[] = {
      {"x_min", rect.x_min}, {"x_max", rect.x_max}, {"y_min", rect.y_min}, {"y_max", rect.y_max}};
  for (const auto& f : fields) {
    if (!std::isfinite(f.value)) {
      return InvalidArgument(p + "." + f.name + " must be finite (got " + NumberText(f.value) +
                             ")");
    }
  }
  if (rect.x_min > rect.x_max) {
    return InvalidArgument(p + ".x_min must be <= " + p + ".x_max (got " + NumberText(rect.x_min) +
                           " > " + NumberText(rect.x_max) + "): the rectangle is empty");
  }
  if (rect.y_min > rect.y_max) {
    return InvalidArgument(p + ".y_min must be <= " + p + ".y_max (got " + NumberText(rect.y_min) +
                           " > " + NumberText(rect.y_max) + "): the rectangle is empty");
  }
  return Status::Ok();
}

std::string RectToString(const Rect& rect) {
  // append rather than operator+ chains: GCC 12 -O3 gives a false
  // -Wrestrict on "literal" + std::string&&.
  std::string s = "[";
  s.append(NumberText(rect.x_min)).append(", ").append(NumberText(rect.x_max));
  s.append("] x [");
  s.append(NumberText(rect.y_min)).append(", ").append(NumberText(rect.y_max));
  s.append("] m");
  return s;
}

Rect XYBounds(const PointPatch& patch) {
  Rect r;
  r.x_min = r.y_min = std::numeric_limits<double>::infinity();
  r.x_max = r.y_max = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : patch.points) {
    r.x_min = std::min(r.x_min, p.x());
    r.x_max = std::max(r.x_max, p.x());
    r.y_min = std::min(r.y_min, p.y());
    r.y_max = std::max(r.y_max, p.y());
  }
  return r;
}

Result<PointPatch> CropToRect(const PointPatch& patch, const Rect& rect) {
  const std::string in = patch.source.empty() ? "" : " in " + patch.source;
  if (patch.empty()) return InvalidArgument("crop: the patch is empty" + in);
  CLAWPLAN_RETURN_IF_ERROR(ValidateRect(rect, "crop"));

  PointPatch out;
  out.origin = patch.origin;
  out.source = patch.source;
  const bool organized = patch.organized();
  // Index bounding box of the kept points, to recognise a rectangular block.
  std::size_t col_min = std::numeric_limits<std::size_t>::max(), col_max = 0;
  std::size_t row_min = std::numeric_limits<std::size_t>::max(), row_max = 0;
  for (std::size_t i = 0; i < patch.points.size(); ++i) {
    const Eigen::Vector3d& p = patch.points[i];
    if (!p.allFinite()) {
      return InvalidArgument("crop: point " + std::to_string(i) + " has a non-finite coordinate" +
                             in);
    }
    if (!rect.Contains(p.x(), p.y())) continue;
    out.points.push_back(p);
    if (organized) {
      const std::size_t row = i / patch.width, col = i % patch.width;
      col_min = std::min(col_min, col);
      col_max = std::max(col_max, col);
      row_min = std::min(row_min, row);
      row_max = std::max(row_max, row);
    }
  }
  if (out.points.empty()) {
    return InvalidArgument("crop: the rectangle " + RectToString(rect) +
                           " contains no point of the patch" + in + " (its x, y bounds are " +
                           RectToString(XYBounds(patch)) + ")");
  }
  if (organized) {
    const std::size_t w = col_max - col_min + 1, h = row_max - row_min + 1;
    // Every kept point lies in the block, so equal counts mean the kept set
    // is the whole block, in row-major order.
    if (w * h == out.points.size()) {
      out.width = w;
      out.height = h;
    }
  }
  return out;
}

}  // namespace clawplan
