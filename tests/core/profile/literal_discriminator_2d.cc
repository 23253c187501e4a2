#include "literal_discriminator_2d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

namespace clawplan::test_support {
namespace {

double Length(const ProfilePoint& a, const ProfilePoint& b) {
  return std::hypot(b.u - a.u, b.v - a.v);
}

// The paper's repeated midpoint insertion.
void Split(const ProfilePoint& a, const ProfilePoint& b, double limit,
           std::vector<ProfilePoint>& out) {
  if (!(Length(a, b) > limit)) return;
  const ProfilePoint m{(a.u + b.u) / 2, (a.v + b.v) / 2};
  Split(a, m, limit, out);
  out.push_back(m);
  Split(m, b, limit, out);
}

}  // namespace

LiteralResult2D LiteralDiscriminate2D(const std::vector<ProfilePoint>& input,
                                      const LiteralOptions2D& o) {
  LiteralResult2D res;
  // Step 1.
  std::vector<ProfilePoint>& P = res.points;
  for (std::size_t i = 0; i < input.size(); ++i) {
    P.push_back(input[i]);
    if (i + 1 < input.size() && o.l > 0) {
      Split(input[i], input[i + 1], o.l * (1 + o.tau), P);
    }
  }
  // Step 2.
  if (P.back().v < P.front().v) {
    std::reverse(P.begin(), P.end());
    res.reversed = true;
  }
  double v_min = P[0].v;
  double v_max = P[0].v;
  for (const ProfilePoint& p : P) {
    v_min = std::min(v_min, p.v);
    v_max = std::max(v_max, p.v);
  }
  const Eigen::Vector2d d = o.d / std::sqrt(o.d.dot(o.d));
  std::set<std::size_t> graspable;
  for (std::size_t i = 0; i + 1 < P.size(); ++i) {
    LiteralSegment2D s;
    const double du = P[i + 1].u - P[i].u;
    const double dv = P[i + 1].v - P[i].v;
    if (du == 0 && dv == 0) {
      s.zero_length = true;
      s.theta = std::numeric_limits<double>::quiet_NaN();
      res.segments.push_back(s);
      continue;
    }
    const double len = std::hypot(du, dv);
    const Eigen::Vector2d t(du / len, dv / len);
    const Eigen::Vector2d m(t.y(), -t.x());
    const Eigen::Vector2d o1(P[i].u + o.r * m.x(), P[i].v + o.r * m.y());
    const Eigen::Vector2d o2(P[i + 1].u + o.r * m.x(), P[i + 1].v + o.r * m.y());
    s.empty = true;
    for (const ProfilePoint& q : P) {
      for (const Eigen::Vector2d& c : {o1, o2}) {
        if (std::hypot(q.u - c.x(), q.v - c.y()) < o.r * (1 - o.tau)) {
          s.empty = false;
        }
      }
    }
    for (const Eigen::Vector2d& c : {o1, o2}) {
      if (c.y() < v_min + o.r * (1 - o.tau) || c.y() > v_max - o.r * (1 - o.tau)) {
        s.boundary = true;
      }
    }
    s.contactable = s.empty && (!s.boundary || o.include_boundary);
    s.theta = std::acos(std::clamp(m.dot(-d), -1.0, 1.0));
    s.graspable = s.contactable && (std::numbers::pi / 2 - s.theta >= o.theta_min);
    if (s.graspable) {
      graspable.insert(i);
      graspable.insert(i + 1);
    }
    res.segments.push_back(s);
  }
  res.graspable_points.assign(graspable.begin(), graspable.end());
  return res;
}

}  // namespace clawplan::test_support
