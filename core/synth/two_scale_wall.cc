#include "clawplan/synth/two_scale_wall.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "clawplan/number_text.h"
#include "clawplan/resample/bicubic.h"
#include "clawplan/resample/regular_grid.h"
#include "clawplan/synth/synthetic_wall.h"

// This file is compiled with -ffp-contract=off (see core/CMakeLists.txt), as
// are the synthetic walls and the bicubic interpolator it builds on.

namespace clawplan {
namespace {

// Slack of the node counts, as the resampler's: floor(length / s + 1e-9).
constexpr double kCountSlack = 1e-9;

std::string PointText(double x, double y) {
  std::string text = "(";  // appended: GCC 12 warns falsely on "(" + string&&
  text += NumberText(x);
  text += ", ";
  text += NumberText(y);
  text += ")";
  return text;
}

Status CheckPositive(const std::string& field, double v) {
  if (!std::isfinite(v) || !(v > 0)) return FieldOutOfRange(field, "finite and > 0", v);
  return Status::Ok();
}

Status CheckNonNegative(const std::string& field, double v) {
  if (!std::isfinite(v) || v < 0) return FieldOutOfRange(field, "finite and >= 0", v);
  return Status::Ok();
}

// floor(length / spacing + slack) + 1 as a double (may be huge or inf).
double NodeCount(double length_m, double spacing_m) {
  return std::floor(length_m / spacing_m + kCountSlack) + 1.0;
}

// The texture's options on an nx x ny grid of the given spacing.
RoughWallOptions TextureGrid(const MicroTextureOptions& t, std::size_t nx, std::size_t ny,
                             double spacing_m) {
  RoughWallOptions o;
  o.nx = nx;
  o.ny = ny;
  o.spacing_m = spacing_m;
  o.rms_height_m = t.rms_height_m;
  o.correlation_length_m = t.correlation_length_m;
  o.xy_jitter_m = 0;
  o.seed = t.seed;
  return o;
}

// The texture's fields (prefix names the owner, e.g. "FinePatchOptions.
// texture"), then its padded noise grid on an nx x ny grid (nx, ny >= 2,
// nx * ny within the limit).
Status ValidateTexture(const MicroTextureOptions& t, const std::string& prefix, std::size_t nx,
                       std::size_t ny, double spacing_m) {
  CLAWPLAN_RETURN_IF_ERROR(CheckNonNegative(prefix + ".rms_height_m", t.rms_height_m));
  CLAWPLAN_RETURN_IF_ERROR(
      CheckNonNegative(prefix + ".correlation_length_m", t.correlation_length_m));
  if (Status st = ValidateRoughWallOptions(TextureGrid(t, nx, ny, spacing_m)); !st.ok()) {
    return InvalidArgument(prefix + ".correlation_length_m is too long for the fine grid (" +
                           st.message() + ")");
  }
  return Status::Ok();
}

Status CheckNodeLimit(const std::string& what, double cols, double rows) {
  if (!(cols * rows <= static_cast<double>(kMaxSyntheticGridValues))) {
    return InvalidArgument(what + " needs " + NumberText(cols) + " x " + NumberText(rows) +
                           " nodes, over the limit of " + std::to_string(kMaxSyntheticGridValues) +
                           " points");
  }
  return Status::Ok();
}

// The fine grid: W x H nodes (x0 + i s, y0 + j s), z = B + T. Slope sums of
// B over the horizontal and vertical neighbour pairs when `slopes` is given
// ({sum dz/dx^2, pairs, sum dz/dy^2, pairs}). Options valid, W, H >= 2.
struct FineGrid {
  double x0_m = 0, y0_m = 0, spacing_m = 0;
  std::size_t cols = 0, rows = 0;
};
struct SlopeSums {
  double sum_sq_x = 0, sum_sq_y = 0;
  std::size_t pairs_x = 0, pairs_y = 0;
};

Result<PointPatch> BuildFine(const PointPatch& macro, const BicubicInterpolator& bicubic,
                             const FineGrid& g, const MicroTextureOptions& texture,
                             SlopeSums* slopes) {
  const PointPatch t = MakeGaussianRoughWall(TextureGrid(texture, g.cols, g.rows, g.spacing_m));
  if (t.size() != g.cols * g.rows) {
    return Internal("two-scale wall: texture generation failed: " + t.source);
  }
  PointPatch fine;
  fine.origin = macro.origin;
  fine.width = g.cols;
  fine.height = g.rows;
  fine.points.resize(g.cols * g.rows);
  std::vector<double> xs(g.cols);
  for (std::size_t i = 0; i < g.cols; ++i) {
    xs[i] = g.x0_m + static_cast<double>(i) * g.spacing_m;
  }
  for (std::size_t j = 0; j < g.rows; ++j) {
    const double y = g.y0_m + static_cast<double>(j) * g.spacing_m;
    Eigen::Vector3d* row = fine.points.data() + j * g.cols;
    for (std::size_t i = 0; i < g.cols; ++i) {
      double z = 0;
      if (!bicubic.Evaluate(xs[i], y, &z)) {
        return Internal("two-scale wall: fine node " + PointText(xs[i], y) +
                        " fell off the macro grid after the corners were checked");
      }
      row[i] = Eigen::Vector3d(xs[i], y, z);
    }
  }
  if (slopes != nullptr) {
    const std::size_t w = g.cols;
    for (std::size_t j = 0; j < g.rows; ++j) {
      for (std::size_t i = 0; i < w; ++i) {
        const Eigen::Vector3d& p = fine.points[j * w + i];
        if (i + 1 < w) {
          const Eigen::Vector3d& q = fine.points[j * w + i + 1];
          const double s = (q.z() - p.z()) / (q.x() - p.x());
          slopes->sum_sq_x += s * s;
          ++slopes->pairs_x;
        }
        if (j + 1 < g.rows) {
          const Eigen::Vector3d& q = fine.points[(j + 1) * w + i];
          const double s = (q.z() - p.z()) / (q.y() - p.y());
          slopes->sum_sq_y += s * s;
          ++slopes->pairs_y;
        }
      }
    }
  }
  for (std::size_t k = 0; k < fine.points.size(); ++k) fine.points[k].z() += t.points[k].z();
  fine.source = "synthetic: two-scale fine patch " + std::to_string(g.cols) + "x" +
                std::to_string(g.rows) + ", spacing " + MicrometreText(g.spacing_m) +
                ", texture Sq " + MicrometreText(texture.rms_height_m) + ", correlation length " +
                MicrometreText(texture.correlation_length_m) + ", seed " +
                std::to_string(texture.seed) + ", on macro " + macro.source;
  return fine;
}

Result<RegularGrid> MacroGrid(const PointPatch& macro) {
  std::string why;
  std::optional<RegularGrid> grid = DetectRegularGrid(macro, kDefaultGridTolerance, &why);
  if (!grid) return InvalidArgument("macro is not a regular grid: " + why);
  return *grid;
}

// Copies fine nodes (c0 + i step, r0 + j step), i < cols, j < rows.
PointPatch CopyNodes(const PointPatch& fine, std::size_t c0, std::size_t r0, std::size_t cols,
                     std::size_t rows, std::size_t step) {
  PointPatch out;
  out.origin = fine.origin;
  out.width = cols;
  out.height = rows;
  out.points.reserve(cols * rows);
  for (std::size_t j = 0; j < rows; ++j) {
    const std::size_t r = r0 + j * step;
    for (std::size_t i = 0; i < cols; ++i)
      out.points.push_back(fine.points[r * fine.width + c0 + i * step]);
  }
  return out;
}

// The fine grid of a TwoScaleWall; options validated up to the grid sizes.
FineGrid TwoScaleFineGrid(const TwoScaleWallOptions& o) {
  FineGrid g;
  g.spacing_m = o.fine_spacing_m;
  g.cols = static_cast<std::size_t>(NodeCount(o.size_x_m, o.fine_spacing_m));
  g.rows = static_cast<std::size_t>(NodeCount(o.size_y_m, o.fine_spacing_m));
  g.x0_m = -0.5 * static_cast<double>(g.cols - 1) * o.fine_spacing_m;
  g.y0_m = -0.5 * static_cast<double>(g.rows - 1) * o.fine_spacing_m;
  return g;
}

// Nodes of the fine grid within [lo, hi] along one axis: first and last
// index, or false when the interval leaves the grid.
bool NodeRange(double lo, double hi, double x0, double spacing, std::size_t n, std::size_t* first,
               std::size_t* last) {
  const double a = std::ceil((lo - x0) / spacing - kCountSlack);
  const double b = std::floor((hi - x0) / spacing + kCountSlack);
  if (!(a >= 0) || !(b <= static_cast<double>(n - 1))) return false;
  *first = static_cast<std::size_t>(a);
  *last = static_cast<std::size_t>(b);
  return true;
}

std::size_t MacroNodes(double size_m, double spacing_m) {
  return static_cast<std::size_t>(std::max(std::ceil(size_m / spacing_m - kCountSlack), 1.0)) + 1;
}

}  // namespace

Status ValidateFinePatchOptions(const FinePatchOptions& o) {
  CLAWPLAN_RETURN_IF_ERROR(CheckPositive("FinePatchOptions.spacing_m", o.spacing_m));
  const std::pair<const char*, double> bounds[] = {{"x_min_m", o.x_min_m},
                                                   {"x_max_m", o.x_max_m},
                                                   {"y_min_m", o.y_min_m},
                                                   {"y_max_m", o.y_max_m}};
  for (const auto& [name, v] : bounds) {
    if (!std::isfinite(v))
      return FieldOutOfRange(std::string("FinePatchOptions.") + name, "finite", v);
  }
  const double cols = NodeCount(o.x_max_m - o.x_min_m, o.spacing_m);
  const double rows = NodeCount(o.y_max_m - o.y_min_m, o.spacing_m);
  if (!(cols >= 2)) {
    return FieldOutOfRange("FinePatchOptions.x_max_m",
                           ">= x_min_m + spacing_m = " + NumberText(o.x_min_m + o.spacing_m) +
                               " (at least 2 nodes along x)",
                           o.x_max_m);
  }
  if (!(rows >= 2)) {
    return FieldOutOfRange("FinePatchOptions.y_max_m",
                           ">= y_min_m + spacing_m = " + NumberText(o.y_min_m + o.spacing_m) +
                               " (at least 2 nodes along y)",
                           o.y_max_m);
  }
  CLAWPLAN_RETURN_IF_ERROR(CheckNodeLimit(
      "FinePatchOptions: the rectangle at spacing_m " + MicrometreText(o.spacing_m), cols, rows));
  return ValidateTexture(o.texture, "FinePatchOptions.texture", static_cast<std::size_t>(cols),
                         static_cast<std::size_t>(rows), o.spacing_m);
}

Result<PointPatch> MakeFinePatch(const PointPatch& macro, const FinePatchOptions& o) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateFinePatchOptions(o));
  Result<RegularGrid> grid = MacroGrid(macro);
  if (!grid.ok()) return grid.status();
  const BicubicInterpolator bicubic(macro, *grid);
  // The grid is a parallelogram: the rectangle is on it when its corners are.
  const struct {
    const char* name;
    double x, y;
  } corners[] = {{"(x_min_m, y_min_m)", o.x_min_m, o.y_min_m},
                 {"(x_max_m, y_min_m)", o.x_max_m, o.y_min_m},
                 {"(x_min_m, y_max_m)", o.x_min_m, o.y_max_m},
                 {"(x_max_m, y_max_m)", o.x_max_m, o.y_max_m}};
  for (const auto& c : corners) {
    double z = 0;
    if (!bicubic.Evaluate(c.x, c.y, &z)) {
      const BoundingBox box = ComputeBoundingBox(macro.points);
      return InvalidArgument(
          "FinePatchOptions: corner " + std::string(c.name) + " = " + PointText(c.x, c.y) +
          " lies outside the macro grid (macro coordinates; its nodes span x " + "[" +
          NumberText(box.min.x()) + ", " + NumberText(box.max.x()) + "], y [" +
          NumberText(box.min.y()) + ", " + NumberText(box.max.y()) + "])");
    }
  }
  FineGrid g;
  g.x0_m = o.x_min_m;
  g.y0_m = o.y_min_m;
  g.spacing_m = o.spacing_m;
  g.cols = static_cast<std::size_t>(NodeCount(o.x_max_m - o.x_min_m, o.spacing_m));
  g.rows = static_cast<std::size_t>(NodeCount(o.y_max_m - o.y_min_m, o.spacing_m));
  return BuildFine(macro, bicubic, g, o.texture, nullptr);
}

Status ValidateTwoScaleWallOptions(const TwoScaleWallOptions& o) {
  const std::string p = "TwoScaleWallOptions.";
  CLAWPLAN_RETURN_IF_ERROR(CheckPositive(p + "size_x_m", o.size_x_m));
  CLAWPLAN_RETURN_IF_ERROR(CheckPositive(p + "size_y_m", o.size_y_m));

  CLAWPLAN_RETURN_IF_ERROR(CheckPositive(p + "macro_spacing_m", o.macro_spacing_m));
  CLAWPLAN_RETURN_IF_ERROR(CheckNonNegative(p + "macro_rms_height_m", o.macro_rms_height_m));
  CLAWPLAN_RETURN_IF_ERROR(
      CheckNonNegative(p + "macro_correlation_length_m", o.macro_correlation_length_m));
  CLAWPLAN_RETURN_IF_ERROR(CheckNodeLimit(
      p + "macro_spacing_m " + MicrometreText(o.macro_spacing_m) + ": the macro grid",
      std::ceil(o.size_x_m / o.macro_spacing_m) + 1,
      std::ceil(o.size_y_m / o.macro_spacing_m) + 1));
  RoughWallOptions macro;
  macro.nx = MacroNodes(o.size_x_m, o.macro_spacing_m);
  macro.ny = MacroNodes(o.size_y_m, o.macro_spacing_m);
  macro.spacing_m = o.macro_spacing_m;
  macro.rms_height_m = o.macro_rms_height_m;
  macro.correlation_length_m = o.macro_correlation_length_m;
  if (Status st = ValidateRoughWallOptions(macro); !st.ok()) {
    return InvalidArgument(p + "macro_correlation_length_m is too long for macro_spacing_m (" +
                           st.message() + ")");
  }

  CLAWPLAN_RETURN_IF_ERROR(CheckPositive(p + "fine_spacing_m", o.fine_spacing_m));
  const double cols = NodeCount(o.size_x_m, o.fine_spacing_m);
  const double rows = NodeCount(o.size_y_m, o.fine_spacing_m);
  if (!(cols >= 2) || !(rows >= 2)) {
    return FieldOutOfRange(p + "fine_spacing_m",
                           "at most size_x_m and size_y_m (at least 2 fine nodes per axis)",
                           o.fine_spacing_m);
  }
  CLAWPLAN_RETURN_IF_ERROR(CheckNodeLimit(
      p + "fine_spacing_m " + MicrometreText(o.fine_spacing_m) + ": the fine grid", cols, rows));
  const FineGrid g = TwoScaleFineGrid(o);
  CLAWPLAN_RETURN_IF_ERROR(ValidateTexture(o.texture, p + "texture", g.cols, g.rows, g.spacing_m));

  const std::size_t max_stride = std::min(g.cols, g.rows) - 1;
  if (o.claw_scale_stride < 1 || o.claw_scale_stride > max_stride) {
    return FieldOutOfRange(
        p + "claw_scale_stride",
        "in [1, " + std::to_string(max_stride) + "] (at least 2 claw-scale nodes per axis of the " +
            std::to_string(g.cols) + " x " + std::to_string(g.rows) + " fine grid)",
        std::to_string(o.claw_scale_stride));
  }

  CLAWPLAN_RETURN_IF_ERROR(CheckPositive(p + "patch_side_m", o.patch_side_m));
  const double x_last = g.x0_m + static_cast<double>(g.cols - 1) * g.spacing_m;
  const double y_last = g.y0_m + static_cast<double>(g.rows - 1) * g.spacing_m;
  for (std::size_t k = 0; k < o.patch_centres_m.size(); ++k) {
    const Eigen::Vector2d& c = o.patch_centres_m[k];
    const std::string field = p + "patch_centres_m[" + std::to_string(k) + "]";
    if (!c.allFinite()) {
      return InvalidArgument(field + " must be finite (got " + PointText(c.x(), c.y()) + ")");
    }
    const double h = 0.5 * o.patch_side_m;
    std::size_t c0, c1, r0, r1;
    if (!NodeRange(c.x() - h, c.x() + h, g.x0_m, g.spacing_m, g.cols, &c0, &c1) ||
        !NodeRange(c.y() - h, c.y() + h, g.y0_m, g.spacing_m, g.rows, &r0, &r1)) {
      return InvalidArgument(field + " = " + PointText(c.x(), c.y()) + ": the square of side " +
                             "patch_side_m " + MicrometreText(o.patch_side_m) +
                             " reaches outside the fine grid (x [" + NumberText(g.x0_m) + ", " +
                             NumberText(x_last) + "], y [" + NumberText(g.y0_m) + ", " +
                             NumberText(y_last) + "])");
    }
    if (c1 <= c0 || r1 <= r0) {
      return InvalidArgument(field + " = " + PointText(c.x(), c.y()) + ": the square of side " +
                             "patch_side_m " + MicrometreText(o.patch_side_m) + " holds " +
                             std::to_string(c1 + 1 - c0) + " x " + std::to_string(r1 + 1 - r0) +
                             " fine nodes, at least 2 x 2 are needed");
    }
  }
  return Status::Ok();
}

Result<TwoScaleWall> MakeTwoScaleWall(const TwoScaleWallOptions& o) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateTwoScaleWallOptions(o));
  TwoScaleWall wall;
  RoughWallOptions m;
  m.nx = MacroNodes(o.size_x_m, o.macro_spacing_m);
  m.ny = MacroNodes(o.size_y_m, o.macro_spacing_m);
  m.spacing_m = o.macro_spacing_m;
  m.rms_height_m = o.macro_rms_height_m;
  m.correlation_length_m = o.macro_correlation_length_m;
  m.seed = o.macro_seed;
  wall.macro = MakeGaussianRoughWall(m);
  if (wall.macro.size() != m.nx * m.ny) {
    return Internal("two-scale wall: macro generation failed: " + wall.macro.source);
  }
  Result<RegularGrid> grid = MacroGrid(wall.macro);
  if (!grid.ok()) return Internal("two-scale wall: " + grid.status().message());
  const BicubicInterpolator bicubic(wall.macro, *grid);

  const FineGrid g = TwoScaleFineGrid(o);
  SlopeSums slopes;
  Result<PointPatch> fine = BuildFine(wall.macro, bicubic, g, o.texture, &slopes);
  if (!fine.ok()) return fine.status();
  wall.fine = std::move(fine).value();
  wall.macro_slope_rms_x = std::sqrt(slopes.sum_sq_x / static_cast<double>(slopes.pairs_x));
  wall.macro_slope_rms_y = std::sqrt(slopes.sum_sq_y / static_cast<double>(slopes.pairs_y));
  wall.macro_slope_rms_nominal =
      o.macro_correlation_length_m > 0
          ? std::sqrt(2.0) * o.macro_rms_height_m / o.macro_correlation_length_m
          : 0.0;

  const std::size_t k = o.claw_scale_stride;
  wall.claw_scale = CopyNodes(wall.fine, 0, 0, (g.cols - 1) / k + 1, (g.rows - 1) / k + 1, k);
  wall.claw_scale.source = "synthetic: two-scale claw-scale scan, every " + std::to_string(k) +
                           "th fine node (" + MicrometreText(static_cast<double>(k) * g.spacing_m) +
                           ") of " + wall.fine.source;

  for (std::size_t n = 0; n < o.patch_centres_m.size(); ++n) {
    const Eigen::Vector2d& c = o.patch_centres_m[n];
    const double h = 0.5 * o.patch_side_m;
    FineCrop crop;
    std::size_t c1 = 0, r1 = 0;
    if (!NodeRange(c.x() - h, c.x() + h, g.x0_m, g.spacing_m, g.cols, &crop.first_col, &c1) ||
        !NodeRange(c.y() - h, c.y() + h, g.y0_m, g.spacing_m, g.rows, &crop.first_row, &r1)) {
      return Internal("two-scale wall: patch " + std::to_string(n) + " left the grid");
    }
    crop.patch = CopyNodes(wall.fine, crop.first_col, crop.first_row, c1 + 1 - crop.first_col,
                           r1 + 1 - crop.first_row, 1);
    crop.patch.source = "synthetic: two-scale fine patch " + std::to_string(n) + " at " +
                        PointText(c.x(), c.y()) + ", side " + MicrometreText(o.patch_side_m) +
                        ", fine columns " + std::to_string(crop.first_col) + ".." +
                        std::to_string(c1) + ", rows " + std::to_string(crop.first_row) + ".." +
                        std::to_string(r1);
    wall.patches.push_back(std::move(crop));
  }
  return wall;
}

}  // namespace clawplan
