#include "clawplan/profile/profile_extraction.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "clawplan/number_text.h"

namespace clawplan {
namespace {

struct BandSample {
  double v;
  double u;
  std::size_t index;  // in the patch
};

}  // namespace

Status ProfileExtractionOptions::Validate() const {
  if (!std::isfinite(line_point.x()) || !std::isfinite(line_point.y())) {
    return InvalidArgument("line_point must be finite");
  }
  const double norm = std::hypot(line_direction.x(), line_direction.y());
  if (!std::isfinite(line_direction.x()) || !std::isfinite(line_direction.y()) || !(norm > 0) ||
      !std::isfinite(norm)) {
    return InvalidArgument("line_direction must be finite and non-zero (got (" +
                           NumberText(line_direction.x()) + ", " + NumberText(line_direction.y()) +
                           "))");
  }
  if (!std::isfinite(half_width) || half_width < 0) {
    return InvalidArgument("half_width must be finite and >= 0 (got " + NumberText(half_width) +
                           ")");
  }
  if (!std::isfinite(bin_length) || bin_length < 0) {
    return InvalidArgument("bin_length must be finite and >= 0 (got " + NumberText(bin_length) +
                           ")");
  }
  if (!std::isfinite(tau) || tau < 0 || tau >= 1) {
    return InvalidArgument("tau must be finite and in [0, 1) (got " + NumberText(tau) + ")");
  }
  return Status::Ok();
}

Result<Profile> ExtractProfile(const PointPatch& patch, const ProfileExtractionOptions& options,
                               ProfileExtractionStats* stats) {
  CLAWPLAN_RETURN_IF_ERROR(options.Validate());
  ProfileExtractionStats local_stats;
  ProfileExtractionStats& st = stats != nullptr ? *stats : local_stats;
  st = ProfileExtractionStats();

  const double norm = std::hypot(options.line_direction.x(), options.line_direction.y());
  const double nx = options.line_direction.x() / norm;
  const double ny = options.line_direction.y() / norm;
  const double x0 = options.line_point.x();
  const double y0 = options.line_point.y();
  const double limit = options.half_width * (1 + options.tau);

  std::vector<BandSample> band;
  for (std::size_t i = 0; i < patch.points.size(); ++i) {
    const Eigen::Vector3d& p = patch.points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
      ++st.num_nonfinite_skipped;
      continue;
    }
    const double dx = p.x() - x0;
    const double dy = p.y() - y0;
    // For an axis-parallel direction one product of each pair is an exact
    // zero, so both quantities are exact.
    const double perp = std::abs(dx * ny - dy * nx);
    const double along = dx * nx + dy * ny;
    if (!std::isfinite(perp) || !std::isfinite(along)) {
      ++st.num_nonfinite_skipped;  // overflow of a finite but huge point
      continue;
    }
    if (!(perp <= limit)) continue;
    band.push_back({along, p.z(), i});
  }
  st.num_in_band = band.size();
  std::sort(band.begin(), band.end(), [](const BandSample& a, const BandSample& b) {
    if (a.v != b.v) return a.v < b.v;
    if (a.u != b.u) return a.u < b.u;
    return a.index < b.index;
  });

  Profile out;
  out.source = patch.source;
  if (options.bin_length == 0) {
    out.points.reserve(band.size());
    for (const BandSample& s : band) out.points.push_back({s.u, s.v});
  } else {
    const double b = options.bin_length;
    constexpr double kMaxBin = 4503599627370496.0;  // 2^52
    std::size_t i = 0;
    while (i < band.size()) {
      const double bin = std::floor(band[i].v / b);
      if (!(std::abs(bin) < kMaxBin)) {
        return InvalidArgument("bin_length " + NumberText(b) + " m is too small for v = " +
                               NumberText(band[i].v) + " m (bin number beyond 2^52)");
      }
      // Mean relative to the bin's first sample, to keep the precision of
      // local offsets.
      const double u_ref = band[i].u;
      const double v_ref = band[i].v;
      double su = 0;
      double sv = 0;
      std::size_t count = 0;
      while (i < band.size() && std::floor(band[i].v / b) == bin) {
        su += band[i].u - u_ref;
        sv += band[i].v - v_ref;
        ++count;
        ++i;
      }
      out.points.push_back(
          {u_ref + su / static_cast<double>(count), v_ref + sv / static_cast<double>(count)});
    }
  }
  st.num_samples = out.points.size();
  if (out.points.size() < 2) {
    return InvalidArgument("profile band of half_width " + NumberText(options.half_width) +
                           " m around the line through (" + NumberText(x0) + ", " + NumberText(y0) +
                           ") holds " + std::to_string(band.size()) + " points and gives " +
                           std::to_string(out.points.size()) + " samples (need >= 2)" +
                           (patch.source.empty() ? std::string() : " in " + patch.source));
  }
  return out;
}

}  // namespace clawplan
