#include "clawplan/roughness/roughness.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "clawplan/number_text.h"
#include "clawplan/roughness/gaussian_filter.h"
#include "clawplan/roughness/least_squares_plane.h"

namespace clawplan {
namespace {

// Relative rounding level below which Rq counts as zero.
constexpr double kFlatRelative = 1e-12;

const char* const kMicro = "\xC2\xB5m";  // "µm"

std::string FormatMicrometres(double metres, const char* format = "%.1f") {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, metres * 1e6);
  return std::string(buf) + " " + kMicro;
}

std::string SignalName(double cutoff_m) {
  return std::string(
             "roughness (Gaussian \xCE\xBB"
             "c=") +
         MicrometreText(cutoff_m) + ")";
}

Status CheckOptions(const RoughnessOptions& options) {
  if (!std::isfinite(options.gaussian_cutoff_m) || options.gaussian_cutoff_m < 0) {
    return InvalidArgument("roughness: gaussian_cutoff_m must be finite and >= 0 (got " +
                           NumberText(options.gaussian_cutoff_m) + "; 0 disables the filter)");
  }
  return Status::Ok();
}

double MaxAbs(std::span<const double> v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

void Finish(std::span<const double> z, double scale_m, const RoughnessOptions& options,
            RoughnessReport& report) {
  const double threshold = kFlatRelative * scale_m;
  report.parameters = ComputeHeightParameters(z, threshold);
  report.flat = report.parameters.rms_m <= threshold;
  report.num_samples = z.size();
  report.plane_removed = options.remove_plane;
  report.gaussian_filtered = options.gaussian_cutoff_m > 0;
  report.gaussian_cutoff_m = options.gaussian_cutoff_m;
  report.signal = report.gaussian_filtered ? SignalName(options.gaussian_cutoff_m) : "primary";
}

// Mean xy distance between horizontally (dx) or vertically (dy) adjacent
// points of an organized patch, with a regularity check.
Status GridSpacing(const PointPatch& patch, double* spacing_x, double* spacing_y) {
  const std::size_t w = patch.width, h = patch.height;
  if (w < 2 || h < 2) {
    return InvalidArgument("areal Gaussian filter needs at least 2 columns and 2 rows (patch is " +
                           std::to_string(w) + " x " + std::to_string(h) + ")");
  }
  auto step = [&](std::size_t a, std::size_t b) {
    return (patch.points[a] - patch.points[b]).head<2>().norm();
  };
  double sx = 0, sy = 0;
  for (std::size_t r = 0; r < h; ++r) {
    for (std::size_t c = 0; c + 1 < w; ++c) sx += step(r * w + c + 1, r * w + c);
  }
  for (std::size_t r = 0; r + 1 < h; ++r) {
    for (std::size_t c = 0; c < w; ++c) sy += step((r + 1) * w + c, r * w + c);
  }
  sx /= static_cast<double>(h * (w - 1));
  sy /= static_cast<double>((h - 1) * w);
  auto irregular = [&](double s, double mean, std::size_t r, std::size_t c, const char* dir) {
    return InvalidArgument(
        std::string("areal Gaussian filter needs a regular grid: the ") + dir + " step at row " +
        std::to_string(r) + ", column " + std::to_string(c) + " is " +
        FormatMicrometres(s, "%.4g") + " against a mean of " + FormatMicrometres(mean, "%.4g") +
        " (allowed: within a factor 2); resample the patch onto a regular grid first");
  };
  for (std::size_t r = 0; r < h; ++r) {
    for (std::size_t c = 0; c < w; ++c) {
      if (c + 1 < w) {
        const double s = step(r * w + c + 1, r * w + c);
        if (!(s >= 0.5 * sx && s <= 2.0 * sx)) return irregular(s, sx, r, c, "column");
      }
      if (r + 1 < h) {
        const double s = step((r + 1) * w + c, r * w + c);
        if (!(s >= 0.5 * sy && s <= 2.0 * sy)) return irregular(s, sy, r, c, "row");
      }
    }
  }
  *spacing_x = sx;
  *spacing_y = sy;
  return Status::Ok();
}

}  // namespace

RoughnessParameters ComputeHeightParameters(std::span<const double> z_m,
                                            double flat_rms_threshold_m) {
  RoughnessParameters p;
  if (z_m.empty()) return p;
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0;
  double zmax = z_m[0], zmin = z_m[0];
  for (double z : z_m) {
    const double z2 = z * z;
    s1 += std::fabs(z);
    s2 += z2;
    s3 += z2 * z;
    s4 += z2 * z2;
    zmax = std::max(zmax, z);
    zmin = std::min(zmin, z);
  }
  const double n = static_cast<double>(z_m.size());
  p.mean_abs_m = s1 / n;
  p.rms_m = std::sqrt(s2 / n);
  p.max_peak_m = zmax;
  p.max_valley_m = std::fabs(zmin);
  p.max_height_m = p.max_peak_m + p.max_valley_m;
  if (p.rms_m > flat_rms_threshold_m && p.rms_m > 0) {
    const double rq2 = p.rms_m * p.rms_m;
    p.skewness = (s3 / n) / (rq2 * p.rms_m);
    p.kurtosis = (s4 / n) / (rq2 * rq2);
  }
  return p;
}

Result<RoughnessReport> ComputeProfileRoughness(std::span<const double> positions_m,
                                                std::span<const double> heights_m,
                                                const RoughnessOptions& options) {
  CLAWPLAN_RETURN_IF_ERROR(CheckOptions(options));
  const std::size_t n = positions_m.size();
  if (heights_m.size() != n) {
    return InvalidArgument("profile roughness: " + std::to_string(n) + " positions but " +
                           std::to_string(heights_m.size()) + " heights");
  }
  if (n < 3) {
    return InvalidArgument("profile roughness needs at least 3 samples (got " + std::to_string(n) +
                           ")");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(positions_m[i]) || !std::isfinite(heights_m[i])) {
      return InvalidArgument("profile roughness: sample " + std::to_string(i) +
                             " has a non-finite position or height");
    }
  }
  RoughnessReport report;
  report.kind = RoughnessKind::kProfile;
  HeightLine line;
  if (options.remove_plane) {
    Result<HeightLine> fit = FitHeightLine(positions_m, heights_m);
    if (!fit.ok()) {
      return InvalidArgument("profile roughness: " + fit.status().message());
    }
    line = *fit;
  } else {
    // Mean only: a zero-slope line through the mean height (second pass
    // corrects the rounding of the first).
    double mean = 0;
    for (double z : heights_m) mean += z;
    mean /= static_cast<double>(n);
    double correction = 0;
    for (double z : heights_m) correction += z - mean;
    line.centre_z = mean + correction / static_cast<double>(n);
  }
  std::vector<double> z(n);
  for (std::size_t i = 0; i < n; ++i) z[i] = heights_m[i] - line.HeightAt(positions_m[i]);
  if (options.gaussian_cutoff_m > 0) {
    Result<std::vector<double>> mean_line =
        GaussianProfileMeanLine(positions_m, z, options.gaussian_cutoff_m);
    if (!mean_line.ok()) {
      return InvalidArgument("profile roughness: " + mean_line.status().message());
    }
    for (std::size_t i = 0; i < n; ++i) z[i] -= (*mean_line)[i];
  }
  report.slope_x = line.slope;
  report.reference_height_m = line.centre_z;
  Finish(z, MaxAbs(heights_m), options, report);
  return report;
}

Result<RoughnessReport> ComputeArealRoughness(const PointPatch& patch,
                                              const RoughnessOptions& options) {
  CLAWPLAN_RETURN_IF_ERROR(CheckOptions(options));
  const std::size_t n = patch.size();
  const std::string where = patch.source.empty() ? "" : " of " + patch.source;
  if (n < 3) {
    return InvalidArgument("areal roughness" + where + " needs at least 3 points (got " +
                           std::to_string(n) + ")");
  }
  if (options.gaussian_cutoff_m > 0 && !patch.organized()) {
    return InvalidArgument(
        "areal roughness" + where +
        ": the Gaussian filter needs an organized (gridded) "
        "patch, but this one has " +
        std::to_string(n) +
        " scattered points; resample it onto a grid first or set gaussian_cutoff_m = 0");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!patch.points[i].allFinite()) {
      return InvalidArgument("areal roughness" + where + ": point " + std::to_string(i) +
                             " has a non-finite coordinate");
    }
  }
  double spacing_x = 0, spacing_y = 0;
  if (options.gaussian_cutoff_m > 0) {
    Status st = GridSpacing(patch, &spacing_x, &spacing_y);
    if (!st.ok()) return InvalidArgument("areal roughness" + where + ": " + st.message());
  }
  RoughnessReport report;
  report.kind = RoughnessKind::kAreal;
  HeightPlane plane;
  if (options.remove_plane) {
    Result<HeightPlane> fit = FitHeightPlane(PointsView(patch.points));
    if (!fit.ok()) {
      return InvalidArgument("areal roughness" + where + ": " + fit.status().message());
    }
    plane = *fit;
  } else {
    double mean = 0;
    for (const Eigen::Vector3d& p : patch.points) mean += p.z();
    mean /= static_cast<double>(n);
    double correction = 0;
    for (const Eigen::Vector3d& p : patch.points) correction += p.z() - mean;
    plane.centre.z() = mean + correction / static_cast<double>(n);
  }
  std::vector<double> z(n);
  double scale = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = patch.points[i];
    z[i] = p.z() - plane.HeightAt(p.x(), p.y());
    scale = std::max(scale, std::fabs(p.z()));
  }
  if (options.gaussian_cutoff_m > 0) {
    Result<std::vector<double>> mean_surface = GaussianArealMeanSurface(
        z, patch.width, patch.height, spacing_x, spacing_y, options.gaussian_cutoff_m);
    if (!mean_surface.ok()) {
      return InvalidArgument("areal roughness" + where + ": " + mean_surface.status().message());
    }
    for (std::size_t i = 0; i < n; ++i) z[i] -= (*mean_surface)[i];
  }
  report.slope_x = plane.slope_x;
  report.slope_y = plane.slope_y;
  report.reference_height_m = plane.centre.z();
  Finish(z, scale, options, report);
  return report;
}

std::string RoughnessReport::BriefReport() const {
  const bool areal = kind == RoughnessKind::kAreal;
  const char* p = areal ? "S" : "R";
  const RoughnessParameters& q = parameters;
  char shape[96];
  std::snprintf(shape, sizeof shape, " %ssk=%.3f %sku=%.3f%s", p, q.skewness, p, q.kurtosis,
                flat ? " (flat: sk/ku set to 0)" : "");
  return std::string(areal ? "areal" : "profile") + " roughness, " + std::to_string(num_samples) +
         " samples, " +
         (plane_removed ? (areal ? "plane removed" : "line removed") : "mean removed") + ", " +
         signal + ": " + p + "a=" + FormatMicrometres(q.mean_abs_m, "%.4g") + " " + p +
         "q=" + FormatMicrometres(q.rms_m, "%.4g") + " " + p +
         "p=" + FormatMicrometres(q.max_peak_m, "%.4g") + " " + p +
         "v=" + FormatMicrometres(q.max_valley_m, "%.4g") + " " + p +
         "z=" + FormatMicrometres(q.max_height_m, "%.4g") + shape;
}

AttachmentPrescreen PrescreenAttachment(const RoughnessParameters& parameters, RoughnessKind kind,
                                        const PrescreenThresholds& thresholds) {
  AttachmentPrescreen v;
  // Written so that NaN compares false.
  v.mean_abs_exceeds = parameters.mean_abs_m > thresholds.mean_abs_m;
  v.rms_exceeds = parameters.rms_m > thresholds.rms_m;
  v.rougher_than_test_wall = v.mean_abs_exceeds && v.rms_exceeds;
  const bool areal = kind == RoughnessKind::kAreal;
  const std::string a = areal ? "Sa " : "Ra ";
  const std::string q = areal ? "Sq " : "Rq ";
  const std::string text_a = a + FormatMicrometres(parameters.mean_abs_m) +
                             (v.mean_abs_exceeds ? " > " : " <= ") +
                             FormatMicrometres(thresholds.mean_abs_m);
  const std::string text_q = q + FormatMicrometres(parameters.rms_m) +
                             (v.rms_exceeds ? " > " : " <= ") + FormatMicrometres(thresholds.rms_m);
  std::string verdict;
  if (v.rougher_than_test_wall) {
    verdict = "rougher than the paper's test wall, where the claw attached";
  } else if (v.mean_abs_exceeds || v.rms_exceeds) {
    verdict = "only partly rougher than the paper's test wall; attachment not indicated";
  } else {
    verdict = "not rougher than the paper's test wall; attachment not indicated";
  }
  v.text = text_a + " and " + text_q + ": " + verdict +
           (areal ? " (areal values against the paper's profile thresholds;"
                    " information only)"
                  : " (information only)");
  return v;
}

AttachmentPrescreen PrescreenAttachment(const RoughnessReport& report,
                                        const PrescreenThresholds& thresholds) {
  return PrescreenAttachment(report.parameters, report.kind, thresholds);
}

}  // namespace clawplan
