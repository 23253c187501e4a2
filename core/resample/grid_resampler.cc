#include "clawplan/resample/grid_resampler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "clawplan/number_text.h"
#include "clawplan/resample/bicubic.h"

namespace clawplan {
namespace {

// Nodes along an extent: floor(extent / s + 1e-9) + 1, as a double so that
// absurd spacings cannot overflow before the limit check.
double NodesAlong(double extent, double spacing) {
  return std::floor(extent / spacing + 1e-9) + 1.0;
}

// Evaluates `interp` at every node of the grid, row-major, dropping holes.
template <typename Interp>
void FillGrid(const Interp& interp, const ResampleReport& grid, PointPatch* out,
              std::size_t* holes) {
  out->points.reserve(grid.grid_width * grid.grid_height);
  std::size_t missing = 0;
  for (std::size_t j = 0; j < grid.grid_height; ++j) {
    const double y = grid.y0 + static_cast<double>(j) * grid.spacing_m;
    for (std::size_t i = 0; i < grid.grid_width; ++i) {
      const double x = grid.x0 + static_cast<double>(i) * grid.spacing_m;
      double z;
      if (interp.Evaluate(x, y, &z)) {
        out->points.emplace_back(x, y, z);
      } else {
        ++missing;
      }
    }
  }
  *holes = missing;
}

}  // namespace

const char* ResampleMethodName(ResampleMethod method) {
  switch (method) {
    case ResampleMethod::kAuto:
      return "auto";
    case ResampleMethod::kBicubic:
      return "bicubic";
    case ResampleMethod::kScattered:
      return "scattered";
  }
  return "unknown";
}

Result<PointPatch> Resample(const PointPatch& input, const ResampleOptions& options,
                            ResampleReport* report) {
  const std::string in = input.source.empty() ? "" : " in " + input.source;
  if (!std::isfinite(options.spacing_m) || !(options.spacing_m > 0.0)) {
    return InvalidArgument("resample: spacing_m must be finite and > 0 (got " +
                           NumberText(options.spacing_m) + ")");
  }
  if (options.max_points == 0) {
    return InvalidArgument("resample: max_points must be > 0");
  }
  if (!std::isfinite(options.grid_tolerance) || !(options.grid_tolerance >= 0.0)) {
    return InvalidArgument("resample: grid_tolerance must be finite and >= 0 (got " +
                           NumberText(options.grid_tolerance) + ")");
  }
  if (options.crop) CLAWPLAN_RETURN_IF_ERROR(ValidateRect(*options.crop, "crop"));
  if (input.empty()) return InvalidArgument("resample: the input patch is empty" + in);
  for (std::size_t i = 0; i < input.points.size(); ++i) {
    if (!input.points[i].allFinite()) {
      return InvalidArgument("resample: point " + std::to_string(i) +
                             " has a non-finite coordinate" + in);
    }
  }

  // Output domain.
  const Rect bounds = XYBounds(input);
  Rect domain = bounds;
  if (options.crop) {
    const Rect& c = *options.crop;
    domain.x_min = std::max(bounds.x_min, c.x_min);
    domain.x_max = std::min(bounds.x_max, c.x_max);
    domain.y_min = std::max(bounds.y_min, c.y_min);
    domain.y_max = std::min(bounds.y_max, c.y_max);
    if (domain.x_min > domain.x_max || domain.y_min > domain.y_max) {
      return InvalidArgument("resample: the crop rectangle " + RectToString(c) +
                             " does not overlap the input's x, y bounds " + RectToString(bounds) +
                             in);
    }
  }
  const double s = options.spacing_m;
  const double w_nodes = NodesAlong(domain.width(), s);
  const double h_nodes = NodesAlong(domain.height(), s);
  const double count = w_nodes * h_nodes;
  if (!(count <= static_cast<double>(options.max_points))) {
    // Exact integers while they are small, scientific beyond.
    auto count_str = [](double v) {
      char b[40];
      std::snprintf(b, sizeof b, v < 1e15 ? "%.0f" : "%.3g", v);
      return std::string(b);
    };
    return ResourceExhausted("resample: spacing_m " + NumberText(s) + " over " +
                             NumberText(domain.width()) + " x " + NumberText(domain.height()) +
                             " m gives " + count_str(w_nodes) + " x " + count_str(h_nodes) + " = " +
                             count_str(count) + " points, more than max_points " +
                             std::to_string(options.max_points) + in);
  }

  ResampleReport rep;
  rep.spacing_m = s;
  rep.x0 = domain.x_min;
  rep.y0 = domain.y_min;
  rep.grid_width = static_cast<std::size_t>(w_nodes);
  rep.grid_height = static_cast<std::size_t>(h_nodes);

  PointPatch out;
  out.origin = input.origin;
  out.source = input.source;

  std::optional<RegularGrid> grid;
  if (options.method != ResampleMethod::kScattered) {
    std::string why_not;
    grid = DetectRegularGrid(input, options.grid_tolerance, &why_not);
    if (!grid && options.method == ResampleMethod::kBicubic) {
      return InvalidArgument("resample: bicubic needs a regular grid, but " + why_not + in);
    }
    if (!grid) rep.not_a_grid_reason = why_not;
  }
  if (grid) {
    rep.method = ResampleMethod::kBicubic;
    const BicubicInterpolator interp(input, *grid);
    FillGrid(interp, rep, &out, &rep.holes);
  } else {
    rep.method = ResampleMethod::kScattered;
    Result<ScatteredInterpolator> interp = ScatteredInterpolator::Create(input, options.scattered);
    if (!interp.ok()) return interp.status();
    rep.max_gap_m = interp->max_gap_m();
    rep.input_spacing_m = interp->typical_spacing_m();
    FillGrid(*interp, rep, &out, &rep.holes);
  }
  if (out.points.empty()) {
    return InvalidArgument("resample: every node of the " + std::to_string(rep.grid_width) + " x " +
                           std::to_string(rep.grid_height) +
                           " grid is a hole (farther than max_gap_m " + NumberText(rep.max_gap_m) +
                           " from the data)" + in);
  }
  if (rep.holes == 0) {
    out.width = rep.grid_width;
    out.height = rep.grid_height;
  } else {
    out.points.shrink_to_fit();
  }
  if (report != nullptr) *report = std::move(rep);
  return out;
}

}  // namespace clawplan
