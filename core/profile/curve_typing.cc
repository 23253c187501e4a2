#include "clawplan/profile/curve_typing.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "clawplan/number_text.h"
#include "clawplan/profile/discriminator_2d.h"

namespace clawplan {
namespace {

struct Interval {
  std::size_t first;
  std::size_t last;
};

int Sign(double x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }

CurveStretch MakeStretch(const std::vector<ProfilePoint>& q, std::size_t first, std::size_t last,
                         bool fold, double theta_min) {
  CurveStretch s;
  s.first_index = first;
  s.last_index = last;
  s.v_min = q[first].v;
  s.v_max = q[first].v;
  for (std::size_t i = first; i <= last; ++i) {
    s.v_min = std::min(s.v_min, q[i].v);
    s.v_max = std::max(s.v_max, q[i].v);
  }
  const double du = q[last].u - q[first].u;
  const double dv = q[last].v - q[first].v;
  if (du != 0 || dv != 0) {
    const double len = std::hypot(du, dv);
    const Eigen::Vector2d m(dv / len, -du / len);
    s.graspable_from_above =
        PassesGraspTest(ContactAngle2D(m, Eigen::Vector2d(0.0, -1.0)), theta_min);
    s.graspable_from_below =
        PassesGraspTest(ContactAngle2D(m, Eigen::Vector2d(0.0, 1.0)), theta_min);
  }
  if (fold) {
    s.type = CurveType::kB;
  } else if (s.graspable_from_below && !s.graspable_from_above) {
    s.type = CurveType::kC;
  } else {
    s.type = CurveType::kA;
  }
  return s;
}

// Step 2: periods of a stretch [first, last] in which every dv >= 0.
void AppendPeriods(const std::vector<ProfilePoint>& q, std::size_t first, std::size_t last,
                   double theta_min, std::vector<CurveStretch>& out) {
  std::size_t start = first;
  int current = 0;
  for (std::size_t j = first; j < last; ++j) {
    const int sign = Sign(q[j + 1].u - q[j].u);
    if (sign == 0) continue;
    if (current == 0) {
      current = sign;
    } else if (sign != current) {
      out.push_back(MakeStretch(q, start, j, false, theta_min));
      start = j;
      current = sign;
    }
  }
  out.push_back(MakeStretch(q, start, last, false, theta_min));
}

}  // namespace

const char* CurveTypeName(CurveType type) {
  switch (type) {
    case CurveType::kA:
      return "A";
    case CurveType::kB:
      return "B";
    case CurveType::kC:
      return "C";
  }
  return "?";
}

Status CurveTypingOptions::Validate() const {
  if (!(theta_min >= 0 && theta_min < kPi / 2)) {
    return InvalidArgument("theta_min must be in [0, pi/2) radians (got " + NumberText(theta_min) +
                           ")");
  }
  return Status::Ok();
}

Result<CurveTyping> TypeCurves(const Profile& profile, const CurveTypingOptions& options) {
  CLAWPLAN_RETURN_IF_ERROR(options.Validate());
  CLAWPLAN_RETURN_IF_ERROR(ValidateProfile(profile, "profile"));
  CurveTyping typing;
  const Profile ordered = OrderBottomToTop(profile, &typing.reversed);
  const std::vector<ProfilePoint>& q = ordered.points;
  const std::size_t n = q.size();

  // Step 1: folds, in order of their retreats.
  std::vector<Interval> folds;
  std::size_t j = 0;
  while (j + 1 < n) {
    if (!(q[j + 1].v < q[j].v)) {
      ++j;
      continue;
    }
    const std::size_t a = j;
    std::size_t last_negative = j;
    std::size_t k = j;
    while (k + 1 < n && q[k + 1].v <= q[k].v) {
      if (q[k + 1].v < q[k].v) last_negative = k;
      ++k;
    }
    const std::size_t b = last_negative + 1;
    const double v_top = q[a].v;
    const double v_bottom = q[b].v;
    std::size_t s = a;
    while (s > 0 && q[s].v > v_bottom) --s;
    std::size_t e = b;
    while (e + 1 < n && q[e].v < v_top) ++e;
    folds.push_back({s, e});
    j = b;
  }
  std::sort(folds.begin(), folds.end(), [](const Interval& x, const Interval& y) {
    return x.first < y.first || (x.first == y.first && x.last < y.last);
  });
  std::vector<Interval> merged;
  for (const Interval& f : folds) {
    if (!merged.empty() && f.first < merged.back().last) {
      merged.back().last = std::max(merged.back().last, f.last);
    } else {
      merged.push_back(f);
    }
  }

  // Steps 2-3: the stretches between folds, then each fold.
  std::size_t cursor = 0;
  for (const Interval& f : merged) {
    if (f.first > cursor) {
      AppendPeriods(q, cursor, f.first, options.theta_min, typing.stretches);
    }
    typing.stretches.push_back(MakeStretch(q, f.first, f.last, true, options.theta_min));
    cursor = f.last;
  }
  if (cursor < n - 1) {
    AppendPeriods(q, cursor, n - 1, options.theta_min, typing.stretches);
  }
  return typing;
}

}  // namespace clawplan
