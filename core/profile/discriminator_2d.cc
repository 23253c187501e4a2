#include "clawplan/profile/discriminator_2d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "clawplan/number_text.h"
#include "clawplan/profile/datum_interpolation.h"

namespace clawplan {
namespace {

// One circle to test: the centre of segment `segment`, first or second.
struct CircleQuery {
  double u;
  double v;
  std::size_t segment;
  bool second;
};

}  // namespace

Status Discriminator2DOptions::Validate() const {
  if (!std::isfinite(hook_radius) || hook_radius <= 0) {
    return InvalidArgument("hook_radius must be finite and > 0 (got " + NumberText(hook_radius) +
                           ")");
  }
  if (!(theta_min >= 0 && theta_min < kPi / 2)) {
    return InvalidArgument("theta_min must be in [0, pi/2) radians (got " + NumberText(theta_min) +
                           ")");
  }
  if (!std::isfinite(drag_direction.x()) || !std::isfinite(drag_direction.y())) {
    return InvalidArgument("drag_direction must be finite (got (" + NumberText(drag_direction.x()) +
                           ", " + NumberText(drag_direction.y()) + "))");
  }
  const double d_norm = std::hypot(drag_direction.x(), drag_direction.y());
  if (!(d_norm > 0) || !std::isfinite(d_norm)) {
    return InvalidArgument("drag_direction must be non-zero (got (" +
                           NumberText(drag_direction.x()) + ", " + NumberText(drag_direction.y()) +
                           "))");
  }
  if (!std::isfinite(datum_length) || datum_length < 0) {
    return InvalidArgument("datum_length must be finite and >= 0 (got " + NumberText(datum_length) +
                           ")");
  }
  if (!std::isfinite(tau) || tau < 0 || tau >= 1) {
    return InvalidArgument("tau must be finite and in [0, 1) (got " + NumberText(tau) + ")");
  }
  if (max_points < 2) {
    return InvalidArgument("max_points must be >= 2 (got " + std::to_string(max_points) + ")");
  }
  return Status::Ok();
}

double ContactAngle2D(const Eigen::Vector2d& normal, const Eigen::Vector2d& drag) {
  const double d_norm = std::hypot(drag.x(), drag.y());
  const double c = -(normal.x() * (drag.x() / d_norm) + normal.y() * (drag.y() / d_norm));
  return std::acos(std::clamp(c, -1.0, 1.0));
}

Result<Discriminator2DResult> Discriminate2D(const Profile& profile,
                                             const Discriminator2DOptions& options) {
  CLAWPLAN_RETURN_IF_ERROR(options.Validate());
  CLAWPLAN_RETURN_IF_ERROR(ValidateProfile(profile, "profile"));

  // Step 1: interpolation, in the caller's order.
  DatumInterpolationOptions interp;
  interp.datum_length = options.datum_length;
  interp.tau = options.tau;
  interp.max_points = options.max_points;
  std::vector<std::size_t> original_index;
  Result<Profile> interpolated = InterpolateToDatumLength(profile, interp, &original_index);
  if (!interpolated.ok()) return interpolated.status();

  Discriminator2DResult result;
  result.profile = std::move(interpolated).value();
  // Step 2: bottom-to-top order (the ends are the input's ends).
  result.reversed = RunsTopToBottom(profile);
  const std::size_t n = result.profile.size();
  if (result.reversed) {
    std::reverse(result.profile.points.begin(), result.profile.points.end());
    for (std::size_t& i : original_index) i = n - 1 - i;
  }
  result.input_to_profile = std::move(original_index);
  const std::vector<ProfilePoint>& p = result.profile.points;

  const double r = options.hook_radius;
  const double tau = options.tau;
  const double r_in = r * (1 - tau);
  double v_min = p[0].v;
  double v_max = p[0].v;
  for (const ProfilePoint& q : p) {
    v_min = std::min(v_min, q.v);
    v_max = std::max(v_max, q.v);
  }
  const double foot_lo = v_min + r_in;
  const double foot_hi = v_max - r_in;

  // Step 3: normals and centres.
  result.segments.resize(n - 1);
  std::vector<CircleQuery> queries;
  queries.reserve(2 * (n - 1));
  for (std::size_t i = 0; i + 1 < n; ++i) {
    Segment2D& s = result.segments[i];
    s.index = i;
    const double du = p[i + 1].u - p[i].u;
    const double dv = p[i + 1].v - p[i].v;
    if (du == 0 && dv == 0) {
      s.zero_length = true;
      s.theta = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    const double len = std::hypot(du, dv);
    const double tu = du / len;
    const double tv = dv / len;
    s.normal = Eigen::Vector2d(tv, -tu);
    s.centre_first = Eigen::Vector2d(p[i].u + r * s.normal.x(), p[i].v + r * s.normal.y());
    s.centre_second = Eigen::Vector2d(p[i + 1].u + r * s.normal.x(), p[i + 1].v + r * s.normal.y());
    s.theta = ContactAngle2D(s.normal, options.drag_direction);
    s.empty = true;  // until a point inside a circle is found
    queries.push_back({s.centre_first.x(), s.centre_first.y(), i, false});
    queries.push_back({s.centre_second.x(), s.centre_second.y(), i, true});
  }

  // Sliding window over v: points sorted by v, circles sorted by centre v.
  // The window keeps the points with |v_j - o_v| < window; as o_v grows,
  // both ends only move forward (floating-point subtraction is monotone).
  // A point inside a circle has hypot(du, dv) < r_in <= r, hence
  // |dv| < window: the window never misses one.
  std::vector<std::size_t> by_v(n);
  std::iota(by_v.begin(), by_v.end(), std::size_t{0});
  std::sort(by_v.begin(), by_v.end(), [&p](std::size_t a, std::size_t b) {
    return p[a].v < p[b].v || (p[a].v == p[b].v && a < b);
  });
  std::vector<double> sorted_v(n);
  for (std::size_t j = 0; j < n; ++j) sorted_v[j] = p[by_v[j]].v;
  std::sort(queries.begin(), queries.end(),
            [](const CircleQuery& a, const CircleQuery& b) { return a.v < b.v; });
  const double window = r * (1 + 1e-6);
  std::size_t lo = 0;
  std::size_t hi = 0;
  for (const CircleQuery& q : queries) {
    while (lo < n && sorted_v[lo] - q.v <= -window) ++lo;
    if (hi < lo) hi = lo;
    while (hi < n && sorted_v[hi] - q.v < window) ++hi;
    Segment2D& s = result.segments[q.segment];
    if (!s.empty) continue;  // the other circle already failed
    for (std::size_t j = lo; j < hi; ++j) {
      const std::size_t k = by_v[j];
      if (k == q.segment || k == q.segment + 1) continue;
      const double du = p[k].u - q.u;
      if (std::abs(du) >= window) continue;
      const double dv = p[k].v - q.v;
      if (std::hypot(du, dv) < r_in) {
        s.empty = false;
        break;
      }
    }
  }

  // Steps 4-5: boundary, contactable, graspable.
  Discriminator2DSummary& sum = result.summary;
  sum.num_input_points = profile.size();
  sum.num_points = n;
  sum.num_segments = n - 1;
  std::vector<char> point_graspable(n, 0);
  for (Segment2D& s : result.segments) {
    if (s.zero_length) {
      ++sum.num_zero_length_segments;
      continue;
    }
    s.boundary = s.centre_first.y() < foot_lo || s.centre_first.y() > foot_hi ||
                 s.centre_second.y() < foot_lo || s.centre_second.y() > foot_hi;
    if (s.empty && s.boundary) ++sum.num_boundary_contacts;
    s.contactable = s.empty && (!s.boundary || options.include_boundary);
    if (!s.contactable) continue;
    ++sum.num_contactable_segments;
    s.graspable = PassesGraspTest(s.theta, options.theta_min);
    if (!s.graspable) continue;
    ++sum.num_graspable_segments;
    point_graspable[s.index] = 1;
    point_graspable[s.index + 1] = 1;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (point_graspable[i]) result.graspable_points.push_back(i);
  }
  sum.num_graspable_points = result.graspable_points.size();
  return result;
}

}  // namespace clawplan
