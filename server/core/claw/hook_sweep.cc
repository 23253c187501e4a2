#include "core/claw/hook_sweep.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace clawplan {

namespace {

// Is candidate (s, |l|, triangle) better than the current best?
bool Better(double s, double abs_l, const std::array<std::uint32_t, 3>& tri,
            const HookCatch& best) {
  if (!best.caught) return true;
  const double best_abs_l = std::abs(best.lateral_offset_m);
  return std::tie(s, abs_l, tri) < std::tie(best.travel_m, best_abs_l, best.triangle);
}

void Fill(HookCatch& c, const GraspableTriangle& t, double s, double l) {
  c.caught = true;
  c.travel_m = s;
  c.lateral_offset_m = l;
  c.theta_rad = t.theta_rad;
  c.triangle = t.triangle;
  c.contact_centre = t.centre;
  c.contact_normal = t.normal;
}

}  // namespace

HookSweepIndex::HookSweepIndex(const DirectionResult& grasp, const Eigen::Vector2d& drag,
                               double bin_width_m)
    : d_(drag.normalized()), p_(-d_.y(), d_.x()), bin_width_(bin_width_m),
      targets_(grasp.graspable_triangles) {
  if (targets_.empty()) return;
  std::vector<Target> all(targets_.size());
  long long lo = 0, hi = 0;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const Eigen::Vector2d o = targets_[i].centre.head<2>();
    all[i] = {o.dot(d_), o.dot(p_), static_cast<std::uint32_t>(i)};
    const long long b = static_cast<long long>(std::floor(all[i].l / bin_width_));
    if (i == 0 || b < lo) lo = b;
    if (i == 0 || b > hi) hi = b;
  }
  l_min_bin_ = lo;
  bins_.resize(static_cast<std::size_t>(hi - lo + 1));
  for (const Target& t : all) {
    const long long b = static_cast<long long>(std::floor(t.l / bin_width_));
    bins_[static_cast<std::size_t>(b - lo)].push_back(t);
  }
  for (auto& bin : bins_) {
    std::sort(bin.begin(), bin.end(), [](const Target& a, const Target& b) {
      return std::tie(a.s, a.index) < std::tie(b.s, b.index);
    });
  }
}

HookCatch HookSweepIndex::Sweep(const Eigen::Vector2d& rest, double stroke_m,
                                double tol) const {
  HookCatch best;
  if (bins_.empty()) return best;
  const double s0 = rest.dot(d_), l0 = rest.dot(p_);
  // Bins of l0 +- tol, padded by far more than the rounding difference
  // between the absolute (binned) and relative (tested) lateral offsets.
  const double pad = 1e-9 * (bin_width_ + std::abs(l0));
  const long long b_lo =
      std::max(l_min_bin_, static_cast<long long>(std::floor((l0 - tol - pad) / bin_width_)));
  const long long b_hi =
      std::min(l_min_bin_ + static_cast<long long>(bins_.size()) - 1,
               static_cast<long long>(std::floor((l0 + tol + pad) / bin_width_)));
  for (long long b = b_lo; b <= b_hi; ++b) {
    const std::vector<Target>& bin = bins_[static_cast<std::size_t>(b - l_min_bin_)];
    // The travel is computed exactly as SweepHook does, from the points,
    // so the window test below is the authoritative one; the binary search
    // only starts a little early.
    auto it = std::lower_bound(bin.begin(), bin.end(), s0 - 1e-9 * (1 + std::abs(s0)),
                               [](const Target& t, double v) { return t.s < v; });
    for (; it != bin.end(); ++it) {
      const GraspableTriangle& g = targets_[it->index];
      const Eigen::Vector2d rel = g.centre.head<2>() - rest;
      const double s = rel.dot(d_);
      if (s > stroke_m) {
        if (it->s - s0 > stroke_m + 1e-9 * (1 + std::abs(s0))) break;
        continue;
      }
      if (s < 0) continue;
      if (best.caught && it->s - s0 > best.travel_m + 1e-9 * (1 + std::abs(s0))) break;
      const double l = rel.dot(p_);
      if (std::abs(l) > tol) continue;
      if (Better(s, std::abs(l), g.triangle, best)) Fill(best, g, s, l);
    }
  }
  return best;
}

HookCatch SweepHook(const DirectionResult& grasp, const Eigen::Vector2d& drag,
                    const Eigen::Vector2d& rest, double stroke_m, double tol) {
  const Eigen::Vector2d d = drag.normalized();
  const Eigen::Vector2d p(-d.y(), d.x());
  HookCatch best;
  for (const GraspableTriangle& g : grasp.graspable_triangles) {
    const Eigen::Vector2d rel = g.centre.head<2>() - rest;
    const double s = rel.dot(d);
    const double l = rel.dot(p);
    if (s < 0 || s > stroke_m || std::abs(l) > tol) continue;
    if (Better(s, std::abs(l), g.triangle, best)) Fill(best, g, s, l);
  }
  return best;
}

}  // namespace clawplan
