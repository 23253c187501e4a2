#include "clawplan/profile/datum_interpolation.h"

#include <cmath>
#include <string>

namespace clawplan {
namespace {

// Appends the 2^depth - 1 interior points of the midpoint tree of (a, b),
// in order from a to b.
void AppendMidpoints(const ProfilePoint& a, const ProfilePoint& b, int depth,
                     std::vector<ProfilePoint>& out) {
  if (depth == 0) return;
  const ProfilePoint mid{0.5 * (a.u + b.u), 0.5 * (a.v + b.v)};
  AppendMidpoints(a, mid, depth - 1, out);
  out.push_back(mid);
  AppendMidpoints(mid, b, depth - 1, out);
}

}  // namespace

Status ValidateDatumInterpolationOptions(const DatumInterpolationOptions& o) {
  if (!std::isfinite(o.datum_length) || o.datum_length < 0) {
    return InvalidArgument("datum_length must be finite and >= 0 (got " +
                           std::to_string(o.datum_length) + ")");
  }
  if (!std::isfinite(o.tau) || o.tau < 0 || o.tau >= 1) {
    return InvalidArgument("tau must be finite and in [0, 1) (got " + std::to_string(o.tau) + ")");
  }
  if (o.max_points < 2) {
    return InvalidArgument("max_points must be >= 2 (got " + std::to_string(o.max_points) + ")");
  }
  return Status::Ok();
}

int HalvingsForGap(double gap, double datum_length, double tau) {
  if (datum_length == 0 || gap == 0) return 0;
  const double threshold = datum_length * (1 + tau);
  int k = 0;
  // ldexp by a negative power of two is exact until the result underflows,
  // so this is the literal "g / 2^k <= l(1 + tau)".
  while (std::ldexp(gap, -k) > threshold) ++k;
  return k;
}

Result<Profile> InterpolateToDatumLength(const Profile& profile,
                                         const DatumInterpolationOptions& options,
                                         std::vector<std::size_t>* original_index) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateProfile(profile, "profile"));
  CLAWPLAN_RETURN_IF_ERROR(ValidateDatumInterpolationOptions(options));
  const std::vector<ProfilePoint>& p = profile.points;
  const std::size_t n = p.size();

  // Pass 1: the halvings per gap and the total size, bounded before any
  // allocation.
  std::vector<int> halvings(n - 1, 0);
  std::size_t total = n;
  if (n > options.max_points) {
    return ResourceExhausted("profile has " + std::to_string(n) +
                             " samples, more than max_points " +
                             std::to_string(options.max_points));
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double gap = std::hypot(p[i + 1].u - p[i].u, p[i + 1].v - p[i].v);
    if (!std::isfinite(gap)) {
      return InvalidArgument("profile gap " + std::to_string(i) + " has a non-finite length");
    }
    const int k = HalvingsForGap(gap, options.datum_length, options.tau);
    // 2^k - 1 inserted points; 2^k alone must already fit.
    if (k >= 62 || (std::size_t{1} << k) - 1 > options.max_points - total) {
      return ResourceExhausted("interpolating gap " + std::to_string(i) + " (length " +
                               std::to_string(gap) + " m) to datum length " +
                               std::to_string(options.datum_length) +
                               " m would exceed max_points " + std::to_string(options.max_points));
    }
    halvings[i] = k;
    total += (std::size_t{1} << k) - 1;
  }

  Profile out;
  out.source = profile.source;
  out.points.reserve(total);
  if (original_index != nullptr) original_index->assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (original_index != nullptr) (*original_index)[i] = out.points.size();
    out.points.push_back(p[i]);
    if (i + 1 < n) AppendMidpoints(p[i], p[i + 1], halvings[i], out.points);
  }
  return out;
}

}  // namespace clawplan
