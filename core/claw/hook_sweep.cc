#include "clawplan/claw/hook_sweep.h"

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
    : d_(drag.normalized()),
      p_(-d_.y(), d_.x()),
      bin_width_(bin_width_m),
      targets_(grasp.graspable_triangles) {
  if (targets_.empty()) return;
  std::vector<Target> all(targets_.size());
  double l_max = 0;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const Eigen::Vector2d o = targets_[i].centre.head<2>();
    all[i] = {o.dot(d_), o.dot(p_), static_cast<std::uint32_t>(i)};
    if (i == 0 || all[i].l < l_min_) l_min_ = all[i].l;
    if (i == 0 || all[i].l > l_max) l_max = all[i].l;
  }
  l_abs_max_ = std::max(std::abs(l_min_), std::abs(l_max));
  // Bins are only a filter (Sweep's exact test decides), so their width
  // may grow: targets spread far wider than the tolerance (coordinates up
  // to the core's 1e50 m) would otherwise need an unbounded bin count, and
  // a double bin number beyond long long's range is undefined behaviour
  // (a rest position far from every target would produce one).
  const double max_bins = 4.0 * static_cast<double>(all.size()) + 16;
  if (!((l_max - l_min_) / bin_width_ < max_bins - 1))
    bin_width_ = (l_max - l_min_) / (max_bins - 2);
  const std::size_t n_bins =
      static_cast<std::size_t>(std::floor((l_max - l_min_) / bin_width_)) + 1;
  bins_.resize(n_bins);
  for (const Target& t : all) {
    const double b = std::floor((t.l - l_min_) / bin_width_);
    bins_[std::min(n_bins - 1, static_cast<std::size_t>(std::max(0.0, b)))].push_back(t);
  }
  for (auto& bin : bins_) {
    std::sort(bin.begin(), bin.end(), [](const Target& a, const Target& b) {
      return std::tie(a.s, a.index) < std::tie(b.s, b.index);
    });
  }
}

HookCatch HookSweepIndex::Sweep(const Eigen::Vector2d& rest, double stroke_m, double tol) const {
  HookCatch best;
  if (bins_.empty()) return best;
  const double s0 = rest.dot(d_), l0 = rest.dot(p_);
  // Bins of l0 +- tol, padded by far more than the rounding difference
  // between the absolute (binned) and relative (tested) lateral offsets.
  const double pad = 1e-9 * (bin_width_ + std::abs(l0) + l_abs_max_);
  // Bin numbers in double, clamped to the bins before any conversion: a
  // rest position far from every target lies outside long long's range.
  const double last = static_cast<double>(bins_.size() - 1);
  const double lo = std::floor((l0 - tol - pad - l_min_) / bin_width_);
  const double hi = std::floor((l0 + tol + pad - l_min_) / bin_width_);
  if (!(hi >= 0 && lo <= last)) return best;  // also NaN
  const std::size_t b_lo = static_cast<std::size_t>(std::max(0.0, lo));
  const std::size_t b_hi = static_cast<std::size_t>(std::min(last, hi));
  for (std::size_t b = b_lo; b <= b_hi; ++b) {
    const std::vector<Target>& bin = bins_[b];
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
