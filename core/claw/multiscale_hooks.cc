#include "claw/multiscale_hooks.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "clawplan/claw/holding_force.h"

namespace clawplan {
namespace {

// The part of a fine patch's band one hook path crosses.
struct Segment {
  double u = 0, v = 0;  // travel from the rest position, metres
  int patch = 0;
};

// [t0, t1]: the travels s in [0, limit] for which rest + s d lies in the
// box [lo, hi]; false when there are none.
bool ClipToBox(const Eigen::Vector2d& rest, const Eigen::Vector2d& d, double limit,
               const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double& t0, double& t1) {
  t0 = 0;
  t1 = limit;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0) {
      if (rest[axis] < lo[axis] || rest[axis] > hi[axis]) return false;
      continue;
    }
    double a = (lo[axis] - rest[axis]) / d[axis], b = (hi[axis] - rest[axis]) / d[axis];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1;
}

// Appends to `out` the runs of travel in [t0, t1] where the path's band lies
// in patch `index` (samples half a cell apart, ends included).
void BandRuns(const MultiScaleSearch::Patch& patch, int index, const Eigen::Vector2d& rest,
              const Eigen::Vector2d& d, double t0, double t1, std::vector<Segment>& out) {
  const double h = 0.5 * patch.occupancy->cell_m();
  const double len = t1 - t0;
  // len is within the patch's box, whose cells the occupancy grid bounds.
  const std::size_t n = static_cast<std::size_t>(std::clamp(std::ceil(len / h), 0.0, 1e8));
  bool open = false;
  double first = 0, last = 0;
  for (std::size_t k = 0; k <= n + 1; ++k) {
    bool in = false;
    double s = 0;
    if (k <= n) {
      s = n == 0 ? t0 : t0 + len * (static_cast<double>(k) / static_cast<double>(n));
      const Eigen::Vector2d q = rest + s * d;
      in = patch.band.Covered(q.x(), q.y());
    }
    if (in) {
      if (!open) first = s;
      open = true;
      last = s;
    } else if (open) {
      if (last > first) out.push_back({first, last, index});
      open = false;
    }
  }
}

// Reserve, margin and self-locking of an exact catch.
void FillCatch(const ClawModel& claw, HookResult& hr) {
  hr.stroke_reserve_m = claw.stroke_m - hr.contact.travel_m;
  hr.angle_margin_rad = AngleMargin(hr.contact.theta_rad, claw.theta_min_rad);
  hr.self_locking =
      IsSelfLocking(hr.contact.theta_rad, claw.friction_coefficient, claw.grasp_force_angle_rad);
}

}  // namespace

void AnswerHookMultiScale(const MultiScaleSearch& multi, const ClawModel& claw, double tol,
                          int yaw, int claw_index, const Eigen::Vector2d& drag, HookResult& hr) {
  const Eigen::Vector2d rest = hr.rest_xy;
  const HookCatch scan_catch = hr.contact;
  const double limit = scan_catch.caught ? scan_catch.travel_m : claw.stroke_m;
  const std::size_t direction =
      static_cast<std::size_t>(yaw) * kSecondaryClawCount + static_cast<std::size_t>(claw_index);

  thread_local std::vector<Segment> segments;
  segments.clear();
  for (std::size_t j = 0; j < multi.patches.size(); ++j) {
    const MultiScaleSearch::Patch& patch = multi.patches[j];
    double t0 = 0, t1 = 0;
    if (!ClipToBox(rest, drag, limit, patch.lo, patch.hi, t0, t1)) continue;
    BandRuns(patch, static_cast<int>(j), rest, drag, t0, t1, segments);
  }
  std::sort(segments.begin(), segments.end(),
            [](const Segment& a, const Segment& b) { return a.u < b.u; });

  double h = 0, h_low = 0, h_high = 0, locking = 0, model_len = 0;
  bool extrapolated = false;
  auto model_part = [&](double a, double b) {
    const double len = b - a;
    if (!(len > 0)) return;
    model_len += len;
    const double step = 0.5 * multi.slopes.cell_m();
    // At most 1e6 samples (a partial-coverage pose's stroke may exceed the
    // scan by far): the count stays in int's range.
    const int n = static_cast<int>(std::clamp(std::ceil(len / step), 1.0, 1e6));
    const double ds = len / n;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d q = rest + (a + (i + 0.5) * ds) * drag;
      const std::optional<double> beta = multi.slopes.SlopeAlong(q.x(), q.y(), drag);
      if (!beta) continue;  // no macro surface here: no estimated catch
      const HazardEstimate e = multi.model.Hazard(direction, *beta);
      h += e.rate_per_m * ds;
      h_low += e.low_per_m * ds;
      h_high += e.high_per_m * ds;
      locking += e.rate_per_m * e.locking_share * ds;
      extrapolated |= e.extrapolated;
    }
  };

  hr.contact = HookCatch{};
  double s = 0;
  for (const Segment& seg : segments) {
    if (seg.v <= s) continue;
    const double from = std::max(s, seg.u);
    model_part(s, from);
    const HookSweepIndex& index =
        multi.patches[static_cast<std::size_t>(seg.patch)].index[static_cast<std::size_t>(yaw)]
                                                               [static_cast<std::size_t>(claw_index)];
    HookCatch c = index.Sweep(rest + from * drag, seg.v - from, tol);
    if (c.caught) {
      c.travel_m += from;
      hr.contact = c;
      hr.fine_patch = seg.patch;
      FillCatch(claw, hr);
      hr.catch_probability = hr.catch_probability_low = hr.catch_probability_high = 1;
      hr.locking_share = hr.self_locking ? 1 : 0;
      hr.model_travel_m = model_len;
      hr.extrapolated = extrapolated;
      // Exact only when no estimated stretch comes before the catch.
      hr.source = model_len > 0 ? CatchSource::kModel : CatchSource::kFinePatch;
      return;
    }
    s = seg.v;
  }
  if (s < limit) model_part(s, limit);
  hr.model_travel_m = model_len;
  hr.extrapolated = extrapolated;
  if (scan_catch.caught) {
    // A graspable contact of the claw-scale scan: the hook catches there at
    // the latest.
    hr.contact = scan_catch;
    FillCatch(claw, hr);
    hr.source = CatchSource::kScan;
    hr.catch_probability = hr.catch_probability_low = hr.catch_probability_high = 1;
    hr.locking_share = hr.self_locking ? 1 : 0;
    return;
  }
  if (model_len == 0) {
    // The whole path lies in fine patches and nothing caught: exact.
    hr.source = segments.empty() ? CatchSource::kScan : CatchSource::kFinePatch;
    hr.fine_patch = segments.empty() ? -1 : segments.front().patch;
    hr.catch_probability = hr.catch_probability_low = hr.catch_probability_high = 0;
    return;
  }
  hr.source = CatchSource::kModel;
  hr.catch_probability = 1 - std::exp(-h);
  hr.catch_probability_low = 1 - std::exp(-h_low);
  hr.catch_probability_high = 1 - std::exp(-h_high);
  hr.locking_share = h > 0 ? locking / h : 1;
}

}  // namespace clawplan
