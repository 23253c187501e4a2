#include "clawplan/multiscale/catch_model.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <span>

#include "clawplan/multiscale/band_coverage.h"
#include "clawplan/number_text.h"
#include "discriminator/parallel_chunks.h"

namespace clawplan {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = std::numbers::pi;
constexpr double kMaxSlopeLimitRad = 80.0 * kPi / 180.0;
// Most lane samples (lanes x samples along each) a patch may need per
// direction: a 10 x 10 mm patch at 4 µm with a 10 µm tolerance needs 2.5e6.
constexpr double kMaxLaneSamples = 5e7;
// A bin needs this many catches to serve as the reference of the lane
// correlation.
constexpr std::size_t kMinReferenceCatches = 20;

// A contact as the model needs it, independent of the direction.
struct Target {
  Eigen::Vector2d o;      // ball centre, wall plane
  Eigen::Vector3d n;      // contact normal
  Eigen::Vector2d slope;  // macro gradient at o
};

// A target along one direction: where it is and over which slope bins it is
// graspable ([grasp_lo, grasp_hi]) and self-locking ([lock_lo, lock_hi], an
// empty range when lock_lo > lock_hi).
struct LaneTarget {
  std::size_t lane = 0;
  double s = 0;
  int grasp_lo = 0, grasp_hi = -1, lock_lo = 0, lock_hi = -1;
};

struct Run {
  std::size_t lane = 0;
  double a = 0, b = 0;
};

// Contacts whose normal has a z component below this are vertical (the
// faces of a scanned grid's ledges) or face down: the height shear of
// step 2 leaves them unchanged.
constexpr double kVerticalNormalZ = 1e-9;

// tan of every slope bin (bins at -max_slope + i step), and of each bin
// nudged up by 1e-9 of a step (so a threshold within rounding of a bin's
// slope keeps that bin): lookups replace an atan per contact.
struct BinTangents {
  std::vector<double> plain, nudged;
  BinTangents(double max_slope, double step, int bins) {
    for (int i = 0; i < bins; ++i) {
      const double beta = -max_slope + i * step;
      plain.push_back(std::tan(beta));
      nudged.push_back(std::tan(beta + 1e-9 * step));
    }
  }
  // The first bin with tan(beta) >= t (to the nudge); bins() when none.
  int FirstFrom(double t) const {
    if (std::isnan(t)) return static_cast<int>(plain.size());
    return static_cast<int>(std::lower_bound(nudged.begin(), nudged.end(), t) - nudged.begin());
  }
  // The first bin with tan(beta) > t (the strict test of Eq. 1).
  int FirstAbove(double t) const {
    int i = FirstFrom(t);
    if (i < static_cast<int>(plain.size()) && plain[static_cast<std::size_t>(i)] <= t) ++i;
    return i;
  }
};

Status ValidateOptions(const CatchModelOptions& o) {
  if (!(std::isfinite(o.hook_tip_radius_m) && o.hook_tip_radius_m > 0)) {
    return FieldOutOfRange("CatchModelOptions.hook_tip_radius_m", "finite and > 0",
                           o.hook_tip_radius_m);
  }
  if (!(o.theta_min_rad >= 0 && o.theta_min_rad < kPi / 2)) {
    return FieldOutOfRange("CatchModelOptions.theta_min_rad", "in [0, pi/2)", o.theta_min_rad);
  }
  if (!(std::isfinite(o.lateral_tolerance_m) && o.lateral_tolerance_m > 0)) {
    return FieldOutOfRange("CatchModelOptions.lateral_tolerance_m", "finite and > 0",
                           o.lateral_tolerance_m);
  }
  if (!(std::isfinite(o.friction_coefficient) && o.friction_coefficient >= 0)) {
    return FieldOutOfRange("CatchModelOptions.friction_coefficient", "finite and >= 0",
                           o.friction_coefficient);
  }
  if (!(o.grasp_force_angle_rad >= 0 && o.grasp_force_angle_rad <= kPi / 2)) {
    return FieldOutOfRange("CatchModelOptions.grasp_force_angle_rad", "in [0, pi/2]",
                           o.grasp_force_angle_rad);
  }
  if (!(o.max_slope_rad > 0 && o.max_slope_rad <= kMaxSlopeLimitRad)) {
    return FieldOutOfRange("CatchModelOptions.max_slope_rad", "in (0, 80 degrees]",
                           o.max_slope_rad);
  }
  if (!(std::isfinite(o.slope_step_rad) && o.slope_step_rad > 0 &&
        o.slope_step_rad <= o.max_slope_rad)) {
    return FieldOutOfRange("CatchModelOptions.slope_step_rad", "in (0, max_slope_rad]",
                           o.slope_step_rad);
  }
  if (o.num_threads < 0) {
    return FieldOutOfRange("CatchModelOptions.num_threads", ">= 0", o.num_threads);
  }
  if (o.max_targets < 1) {
    return FieldOutOfRange("CatchModelOptions.max_targets", ">= 1", 0.0);
  }
  return Status::Ok();
}

// One patch prepared for every direction.
struct PatchTargets {
  const FinePatchSample* patch = nullptr;
  BandCoverage band;  // the lanes' band over the patch's occupancy
  std::vector<Target> targets;
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();  // x-y box
};

// The observed runs of every lane of `patch` along (d, p); lanes of width w
// starting at l_min.
std::vector<Run> ObserveLanes(const PatchTargets& patch, const Eigen::Vector2d& d,
                              const Eigen::Vector2d& p, double w, double l_min, std::size_t lanes,
                              std::size_t stride, double s_min, double s_max) {
  const double h = 0.5 * patch.patch->occupancy->cell_m();
  const std::size_t samples = static_cast<std::size_t>(std::ceil((s_max - s_min) / h)) + 1;
  std::vector<Run> runs;
  for (std::size_t lane = 0; lane < lanes; lane += stride) {
    const double l = l_min + (static_cast<double>(lane) + 0.5) * w;
    bool open = false;
    double first = 0, last = 0;
    for (std::size_t k = 0; k <= samples; ++k) {
      bool covered = false;
      double s = 0;
      if (k < samples) {
        s = std::min(s_max, s_min + static_cast<double>(k) * h);
        const Eigen::Vector2d q = s * d + l * p;
        covered = patch.band.Covered(q.x(), q.y());
      }
      if (covered) {
        if (!open) first = s;
        open = true;
        last = s;
      } else if (open) {
        // Runs shorter than four samples carry too little to count.
        if (last - first >= 4 * h) runs.push_back({lane, first, last});
        open = false;
      }
    }
  }
  return runs;
}

// Scratch space of AccumulateRun, reused across runs.
struct RunScratch {
  std::vector<int> prev, next;
  std::vector<double> gap;
  std::vector<char> locked;
  std::vector<std::size_t> by_grasp, by_lock, grasp_start, lock_start;
};

// Adds one observed run's survival statistics to every slope bin (step 4).
// A target graspable at bin b stays graspable at every steeper bin (the
// shear of step 2 only lifts a facet's slope), so walking the bins from the
// steepest down, the graspable set only loses targets: each removal merges
// two gaps, and the sums (of squared gaps, of long gaps, of locking gaps)
// are updated in O(1). O(targets + bins) per run instead of O(targets x
// bins); the result is the direct per-bin sum up to rounding.
template <typename Bins>
void AccumulateRun(const Run& run, std::span<const LaneTarget> t, double r, Bins& bins,
                   RunScratch& w) {
  const int nb = static_cast<int>(bins.size());
  const int m = static_cast<int>(t.size());
  w.prev.resize(static_cast<std::size_t>(m));
  w.next.resize(static_cast<std::size_t>(m));
  w.gap.resize(static_cast<std::size_t>(m));
  w.locked.assign(static_cast<std::size_t>(m), 0);
  // Counting sorts of the targets by the bin below which they stop being
  // graspable (grasp_lo) and stop locking (lock_lo).
  w.grasp_start.assign(static_cast<std::size_t>(nb) + 2, 0);
  w.lock_start.assign(static_cast<std::size_t>(nb) + 2, 0);
  auto lock_from = [&](const LaneTarget& x) {
    return x.lock_lo <= x.lock_hi ? std::max(x.lock_lo, x.grasp_lo) : nb;  // nb: never
  };
  for (const LaneTarget& x : t) {
    ++w.grasp_start[static_cast<std::size_t>(x.grasp_lo) + 1];
    ++w.lock_start[static_cast<std::size_t>(lock_from(x)) + 1];
  }
  for (int b = 0; b <= nb; ++b) {
    w.grasp_start[static_cast<std::size_t>(b) + 1] += w.grasp_start[static_cast<std::size_t>(b)];
    w.lock_start[static_cast<std::size_t>(b) + 1] += w.lock_start[static_cast<std::size_t>(b)];
  }
  w.by_grasp.resize(static_cast<std::size_t>(m));
  w.by_lock.resize(static_cast<std::size_t>(m));
  {
    std::vector<std::size_t> g(w.grasp_start.begin(), w.grasp_start.end() - 1);
    std::vector<std::size_t> l(w.lock_start.begin(), w.lock_start.end() - 1);
    for (int i = 0; i < m; ++i) {
      w.by_grasp[g[static_cast<std::size_t>(t[i].grasp_lo)]++] = static_cast<std::size_t>(i);
      w.by_lock[l[static_cast<std::size_t>(lock_from(t[i]))]++] = static_cast<std::size_t>(i);
    }
  }
  // Every target present (graspable at the steepest bin).
  double sumsq = 0, lockm = 0;
  std::size_t big = 0;
  for (int i = 0; i < m; ++i) {
    w.prev[static_cast<std::size_t>(i)] = i - 1;
    w.next[static_cast<std::size_t>(i)] = i + 1 < m ? i + 1 : -1;
    const double g = t[i].s - (i > 0 ? t[i - 1].s : run.a);
    w.gap[static_cast<std::size_t>(i)] = g;
    sumsq += g * g;
    if (g > r) ++big;
    if (lock_from(t[i]) <= nb - 1) {
      w.locked[static_cast<std::size_t>(i)] = 1;
      lockm += g;
    }
  }
  int tail = m - 1;
  auto s_of = [&](int i) { return i < 0 ? run.a : t[i].s; };
  for (int b = nb - 1; b >= 0; --b) {
    // Targets graspable only from bin b + 1 up leave; so do locks.
    for (std::size_t k = w.lock_start[static_cast<std::size_t>(b) + 1];
         k < w.lock_start[static_cast<std::size_t>(b) + 2]; ++k) {
      const std::size_t i = w.by_lock[k];
      if (w.locked[i]) {
        w.locked[i] = 0;
        lockm -= w.gap[i];
      }
    }
    for (std::size_t k = w.grasp_start[static_cast<std::size_t>(b) + 1];
         k < w.grasp_start[static_cast<std::size_t>(b) + 2]; ++k) {
      const int i = static_cast<int>(w.by_grasp[k]);
      const std::size_t iu = static_cast<std::size_t>(i);
      const int p = w.prev[iu], n = w.next[iu];
      const double g = w.gap[iu];
      sumsq -= g * g;
      if (g > r) --big;
      if (w.locked[iu]) lockm -= g;
      if (n >= 0) {
        const std::size_t nu = static_cast<std::size_t>(n);
        const double old_gap = w.gap[nu], new_gap = t[n].s - s_of(p);
        sumsq += new_gap * new_gap - old_gap * old_gap;
        big += (new_gap > r ? 1 : 0);
        big -= (old_gap > r ? 1 : 0);
        if (w.locked[nu]) lockm += new_gap - old_gap;
        w.gap[nu] = new_gap;
        w.prev[nu] = p;
      } else {
        tail = p;
      }
      if (p >= 0) w.next[static_cast<std::size_t>(p)] = n;
    }
    auto& bin = bins[static_cast<std::size_t>(b)];
    const double last = s_of(tail);
    bin.exposure += 0.5 * std::max(0.0, sumsq) + 0.5 * (run.b - last) * (run.b - last);
    bin.start_measure += last - run.a;
    bin.catches += big;
    bin.locking_measure += std::max(0.0, lockm);
  }
}

}  // namespace

Result<CatchModel> CatchModel::Build(std::span<const FinePatchSample> patches,
                                     const SlopeField& macro,
                                     std::span<const Eigen::Vector2d> drags,
                                     const CatchModelOptions& options) {
  const auto start = Clock::now();
  CLAWPLAN_RETURN_IF_ERROR(ValidateOptions(options));
  if (patches.empty()) return InvalidArgument("catch model needs at least one fine patch");
  if (drags.empty()) return InvalidArgument("catch model needs at least one drag direction");
  for (std::size_t k = 0; k < drags.size(); ++k) {
    if (!drags[k].allFinite() || drags[k].norm() == 0) {
      return InvalidArgument("catch model: drag direction " + std::to_string(k) +
                             " must be finite and non-zero");
    }
  }
  CatchModel model;
  model.options_ = options;
  model.lane_width_ = 2 * options.lateral_tolerance_m;
  model.summary_.patches = patches.size();
  model.summary_.lane_width_m = model.lane_width_;

  std::vector<PatchTargets> prepared(patches.size());
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const FinePatchSample& fp = patches[i];
    if (fp.contacts == nullptr || fp.occupancy == nullptr || fp.points.empty()) {
      return InvalidArgument(fp.name + ": points, contacts and occupancy grid are required");
    }
    PatchTargets& pt = prepared[i];
    pt.patch = &fp;
    pt.band = BandCoverage(*fp.occupancy,
                           options.lateral_tolerance_m + 2 * options.hook_tip_radius_m);
    pt.lo = pt.hi = Eigen::Vector2d(fp.points.x(0), fp.points.y(0));
    for (std::size_t k = 0; k < fp.points.size(); ++k) {
      const Eigen::Vector2d q(fp.points.x(k), fp.points.y(k));
      pt.lo = pt.lo.cwiseMin(q);
      pt.hi = pt.hi.cwiseMax(q);
    }
    for (const Contact& c : fp.contacts->contacts) {
      std::optional<Eigen::Vector2d> g = macro.Gradient(c.centre.x(), c.centre.y());
      if (!g) {
        ++model.summary_.targets_without_slope;
        continue;
      }
      pt.targets.push_back({c.centre.head<2>(), c.normal, *g});
    }
    model.summary_.targets += pt.targets.size();
    // Lanes x samples per lane, on the patch's diagonal: bounds the work (and
    // keeps every count below converted from a double in range).
    const double diagonal = (pt.hi - pt.lo).norm();
    const double lane_samples = (diagonal / (2 * options.lateral_tolerance_m) + 1) *
                                (diagonal / (0.5 * fp.occupancy->cell_m()) + 2);
    if (!(lane_samples <= kMaxLaneSamples)) {
      return InvalidArgument(fp.name + ": points: a patch " + NumberTextDigits(diagonal, 6) +
                             " m across holds " + NumberTextDigits(lane_samples, 3) +
                             " lane samples of the catch model (lateral tolerance " +
                             NumberTextDigits(options.lateral_tolerance_m, 6) + " m, cell " +
                             NumberTextDigits(fp.occupancy->cell_m(), 6) + " m), more than " +
                             NumberTextDigits(kMaxLaneSamples, 3) + ": split it");
    }
  }

  model.lane_stride_ = std::max<std::size_t>(
      1, (model.summary_.targets + options.max_targets - 1) / options.max_targets);
  model.summary_.lane_stride = model.lane_stride_;
  const std::size_t stride = model.lane_stride_;
  const double step = options.slope_step_rad, max_slope = options.max_slope_rad;
  const int bins = static_cast<int>(std::floor(2 * max_slope / step + 1e-9)) + 1;
  const double sin_min = std::sin(options.theta_min_rad);
  const double cos_min = std::cos(options.theta_min_rad);
  // Eq. 1: self-locking iff theta < pi/2 + atan(mu) - alpha.
  const double theta_lock =
      kPi / 2 + std::atan(options.friction_coefficient) - options.grasp_force_angle_rad;
  // cos and sin of theta_lock, hoisted out of the per-target loop.
  const double cos_lock = std::cos(theta_lock);
  const double sin_lock = std::sqrt(1 - cos_lock * cos_lock);
  const double w = model.lane_width_;

  const BinTangents tangents(max_slope, step, bins);
  model.dirs_.resize(drags.size());
  std::vector<std::string> errors(drags.size());
  const int threads = EffectiveThreads(options.num_threads, drags.size());
  // Per worker: per patch, the lane targets sorted by (lane, s) and the
  // observed runs, and the buffers reused from one direction to the next
  // (allocating and zeroing them per direction was a third of the time).
  struct PatchLanes {
    std::vector<LaneTarget> targets;
    std::vector<Run> runs;
  };
  struct Worker {
    std::vector<PatchLanes> lanes_of;
    std::vector<LaneTarget> sorted;
    RunScratch run;
  };
  std::vector<Worker> workers(static_cast<std::size_t>(threads));
  ComputePool* const pool = options.compute_pool;
  const bool finished = ParallelChunks(drags.size(), threads, pool, options.should_stop, [&](
                                                                                     std::size_t k,
                                                                                     int slot) {
    const Eigen::Vector2d d = drags[k].normalized();
    const Eigen::Vector2d p(-d.y(), d.x());
    Direction& dir = model.dirs_[k];
    dir.bins.assign(static_cast<std::size_t>(bins), Bin{});
    dir.summary.drag = d;
    Worker& worker = workers[static_cast<std::size_t>(slot)];
    std::vector<PatchLanes>& lanes_of = worker.lanes_of;
    lanes_of.resize(prepared.size());
    for (PatchLanes& pl : lanes_of) {
      pl.targets.clear();
      pl.runs.clear();
    }
    for (std::size_t pi = 0; pi < prepared.size(); ++pi) {
      const PatchTargets& pt = prepared[pi];
      double l_min = INFINITY, l_max = -INFINITY, s_min = INFINITY, s_max = -INFINITY;
      for (double x : {pt.lo.x(), pt.hi.x()}) {
        for (double y : {pt.lo.y(), pt.hi.y()}) {
          const Eigen::Vector2d q(x, y);
          l_min = std::min(l_min, q.dot(p));
          l_max = std::max(l_max, q.dot(p));
          s_min = std::min(s_min, q.dot(d));
          s_max = std::max(s_max, q.dot(d));
        }
      }
      // Bounded in Build's checks (kMaxLaneSamples): safe to convert.
      const std::size_t lanes = static_cast<std::size_t>(std::ceil((l_max - l_min) / w));
      PatchLanes& pl = lanes_of[pi];
      pl.runs = ObserveLanes(pt, d, p, w, l_min, lanes, stride, s_min, s_max);
      if (pl.runs.empty()) {
        errors[k] = pt.patch->name + ": no lane along drag direction (" +
                    NumberTextDigits(d.x(), 6) + ", " + NumberTextDigits(d.y(), 6) +
                    ") is observed over 4 samples (patch narrower than the hook's lateral "
                    "tolerance plus 2 tip radii from its edges?)";
        return;
      }
      for (const Target& t : pt.targets) {
        LaneTarget lt;
        const double l = t.o.dot(p) - l_min;
        if (l < 0) continue;
        lt.lane = static_cast<std::size_t>(l / w);
        if (lt.lane >= lanes || lt.lane % stride != 0) continue;
        lt.s = t.o.dot(d);
        // Step 2 (the sheared normal): graspable iff the texture's slope
        // along d plus the macro's change of slope reaches a threshold.
        const double a = -t.n.head<2>().dot(d), nz = t.n.z();
        if (nz > kVerticalNormalZ) {
          const double gd = a / nz, gp = -t.n.head<2>().dot(p) / nz;
          const double tan_local = t.slope.dot(d);
          const double lift = std::sqrt(1 + gp * gp);
          lt.grasp_lo = tangents.FirstFrom(tan_local + sin_min * lift / cos_min - gd);
          lt.grasp_hi = bins - 1;
          if (lt.grasp_lo > lt.grasp_hi) continue;
          if (theta_lock >= kPi) {
            lt.lock_lo = lt.grasp_lo;
            lt.lock_hi = lt.grasp_hi;
          } else if (theta_lock > 0) {
            lt.lock_lo = std::max(
                lt.grasp_lo, tangents.FirstAbove(tan_local + cos_lock * lift / sin_lock - gd));
            lt.lock_hi = bins - 1;
          }
        } else {
          // Vertical or downward-facing: shearing heights leaves it as it is.
          if (!(a >= sin_min)) continue;
          lt.grasp_lo = 0;
          lt.grasp_hi = bins - 1;
          if (std::acos(std::clamp(a, -1.0, 1.0)) < theta_lock) {
            lt.lock_lo = 0;
            lt.lock_hi = bins - 1;
          }
        }
        pl.targets.push_back(lt);
      }
      // By lane (counting sort), then by s within each lane: many small
      // sorts instead of one large one.
      std::vector<std::size_t> start(lanes + 1, 0);
      for (const LaneTarget& t : pl.targets) ++start[t.lane + 1];
      for (std::size_t k = 0; k < lanes; ++k) start[k + 1] += start[k];
      std::vector<LaneTarget>& sorted = worker.sorted;
      if (sorted.size() < pl.targets.size()) sorted.resize(pl.targets.size());
      {
        std::vector<std::size_t> fill(start.begin(), start.end() - 1);
        for (const LaneTarget& t : pl.targets) sorted[fill[t.lane]++] = t;
      }
      for (std::size_t k = 0; k < lanes; ++k) {
        std::sort(sorted.begin() + static_cast<std::ptrdiff_t>(start[k]),
                  sorted.begin() + static_cast<std::ptrdiff_t>(start[k + 1]),
                  [](const LaneTarget& x, const LaneTarget& y) { return x.s < y.s; });
      }
      std::copy(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(pl.targets.size()),
                pl.targets.begin());
    }

    // Survival statistics per bin, run by run (step 4).
    RunScratch& scratch = worker.run;
    for (const PatchLanes& pl : lanes_of) {
      auto first = pl.targets.begin();
      for (const Run& run : pl.runs) {
        ++dir.summary.lanes;
        dir.summary.observed_length_m += run.b - run.a;
        first = std::lower_bound(first, pl.targets.end(), run, [](const LaneTarget& t, const Run& r) {
          return t.lane != r.lane ? t.lane < r.lane : t.s < r.a;
        });
        auto end = first;
        while (end != pl.targets.end() && end->lane == run.lane && end->s <= run.b) ++end;
        AccumulateRun(run, std::span<const LaneTarget>(&*first, static_cast<std::size_t>(end - first)),
                      options.hook_tip_radius_m, dir.bins, scratch);
      }
    }

    // Reference bin and lane correlation (step 5).
    int ref = -1;
    for (int bi = 0; bi < bins; ++bi) {
      if (dir.bins[static_cast<std::size_t>(bi)].catches < kMinReferenceCatches) continue;
      const double beta = -max_slope + bi * step;
      if (ref < 0 || std::fabs(beta) < std::fabs(-max_slope + ref * step)) ref = bi;
    }
    CatchDirectionSummary& sum = dir.summary;
    if (ref < 0) {
      // No bin with enough catches: report the flat bin, no correlation.
      ref = static_cast<int>(std::lround(max_slope / step));
    }
    sum.reference_slope_rad = -max_slope + ref * step;
    const Bin& rb = dir.bins[static_cast<std::size_t>(ref)];
    sum.reference_catches = rb.catches;
    sum.reference_rate_per_m = rb.exposure > 0 ? rb.start_measure / rb.exposure : 0;
    if (rb.catches >= kMinReferenceCatches && sum.reference_rate_per_m > 0) {
      double max_run = 0;
      for (const PatchLanes& pl : lanes_of) {
        for (const Run& r : pl.runs) max_run = std::max(max_run, r.b - r.a);
      }
      const double l0 = std::min(1 / sum.reference_rate_per_m, 0.5 * max_run);
      // Graspable positions at the reference bin, per patch and lane.
      std::vector<std::vector<std::vector<double>>> at_ref(lanes_of.size());
      for (std::size_t pi = 0; pi < lanes_of.size(); ++pi) {
        std::size_t lanes = 0;
        for (const LaneTarget& t : lanes_of[pi].targets) lanes = std::max(lanes, t.lane + 1);
        for (const Run& r : lanes_of[pi].runs) lanes = std::max(lanes, r.lane + 1);
        at_ref[pi].resize(lanes);
        for (const LaneTarget& t : lanes_of[pi].targets) {
          if (ref >= t.grasp_lo && ref <= t.grasp_hi) at_ref[pi][t.lane].push_back(t.s);
        }
      }
      for (int lag = 1; lag <= kCorrelationLags; ++lag) {
        double n11 = 0, n10 = 0, n01 = 0, n00 = 0;
        for (std::size_t pi = 0; pi < lanes_of.size(); ++pi) {
          const PatchLanes& pl = lanes_of[pi];
          auto catches_in = [&](std::size_t lane, double from, double to) {
            const std::vector<double>& s_at = at_ref[pi][lane];
            auto it = std::lower_bound(s_at.begin(), s_at.end(), from);
            return it != s_at.end() && *it <= to;
          };
          // Runs are in lane order: pair each with the runs `lag` lanes on.
          for (const Run& r1 : pl.runs) {
            for (const Run& r2 : pl.runs) {
              if (r2.lane != r1.lane + static_cast<std::size_t>(lag) * stride) continue;
              const double lo = std::max(r1.a, r2.a), hi = std::min(r1.b, r2.b);
              for (double s0 = lo; s0 + l0 <= hi; s0 += 0.5 * l0) {
                const bool c1 = catches_in(r1.lane, s0, s0 + l0);
                const bool c2 = catches_in(r2.lane, s0, s0 + l0);
                (c1 ? (c2 ? n11 : n10) : (c2 ? n01 : n00)) += 1;
              }
            }
          }
        }
        const double den = (n11 + n10) * (n01 + n00) * (n11 + n01) * (n10 + n00);
        sum.lane_correlation[static_cast<std::size_t>(lag - 1)] =
            den > 0 ? (n11 * n00 - n10 * n01) / std::sqrt(den) : 0;
      }
    }
    sum.tau = 1;
    for (double phi : sum.lane_correlation) sum.tau += 2 * std::max(0.0, phi);
    sum.effective_sample_size = static_cast<double>(sum.reference_catches) / sum.tau;
    for (std::size_t bi = 0; bi < dir.bins.size(); ++bi) dir.rates.push_back(RateOf(dir, bi));
  });
  if (!finished) return Cancelled("catch model cancelled");
  for (const std::string& e : errors) {
    if (!e.empty()) return InvalidArgument(e);
  }
  model.summary_.min_effective_sample_size = INFINITY;
  for (const Direction& d : model.dirs_) {
    model.summary_.min_effective_sample_size =
        std::min(model.summary_.min_effective_sample_size, d.summary.effective_sample_size);
  }
  model.summary_.build_s = std::chrono::duration<double>(Clock::now() - start).count();
  return model;
}

CatchModel::Rate CatchModel::RateOf(const Direction& d, std::size_t bin) {
  const Bin& b = d.bins[bin];
  const double tau = d.summary.tau;
  Rate r;
  r.rate = b.exposure > 0 ? b.start_measure / b.exposure : 0;
  r.locking_share = b.start_measure > 0 ? b.locking_measure / b.start_measure : 1;
  const double n_eff = static_cast<double>(b.catches) / tau;
  if (b.catches == 0) {
    // Rule of three over the effectively independent observed length.
    const double length = d.summary.observed_length_m / tau;
    r.high = length > 0 ? 3 / length : INFINITY;
  } else {
    const double f = std::exp(1.96 / std::sqrt(std::max(1.0, n_eff)));
    r.low = r.rate / f;
    r.high = r.rate * f;
  }
  return r;
}

HazardEstimate CatchModel::Hazard(std::size_t direction, double slope_rad) const {
  const Direction& d = dirs_[direction];
  const double step = options_.slope_step_rad, max_slope = options_.max_slope_rad;
  const std::size_t bins = d.rates.size();
  HazardEstimate h;
  double u = (slope_rad + max_slope) / step;
  if (!(u >= 0)) {
    u = 0;
    h.extrapolated = true;
  } else if (u > static_cast<double>(bins - 1)) {
    u = static_cast<double>(bins - 1);
    h.extrapolated = true;
  }
  const std::size_t i0 = std::min(bins - 1, static_cast<std::size_t>(u));
  const std::size_t i1 = std::min(bins - 1, i0 + 1);
  const double t = u - static_cast<double>(i0);
  const Rate& a = d.rates[i0];
  const Rate& b = d.rates[i1];
  h.rate_per_m = (1 - t) * a.rate + t * b.rate;
  h.low_per_m = (1 - t) * a.low + t * b.low;
  h.high_per_m = (1 - t) * a.high + t * b.high;
  h.locking_share = (1 - t) * a.locking_share + t * b.locking_share;
  return h;
}

double CatchModel::LateralCorrelation(std::size_t direction, double offset_m) const {
  const CatchDirectionSummary& s = dirs_[direction].summary;
  const double k = std::fabs(offset_m) / (lane_width_ * static_cast<double>(lane_stride_));
  if (!(k <= kCorrelationLags)) return 0;
  if (k <= 1) {
    // phi(0) = 1 (the same path), phi(1) measured.
    return (1 - k) + k * s.lane_correlation[0];
  }
  const std::size_t i = static_cast<std::size_t>(k);
  const double t = k - static_cast<double>(i);
  const double a = s.lane_correlation[i - 1];
  const double b = i < static_cast<std::size_t>(kCorrelationLags) ? s.lane_correlation[i] : 0;
  return (1 - t) * a + t * b;
}

}  // namespace clawplan
