#include "clawplan/multiscale/catch_model.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include "clawplan/number_text.h"
#include "discriminator/parallel_chunks.h"

namespace clawplan {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = std::numbers::pi;
constexpr double kMaxSlopeLimitRad = 80.0 * kPi / 180.0;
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

// The first slope bin (bins at -max_slope + i step) whose tan(beta) is >=
// `tan_min`; `bins` when there is none.
int FirstBinFrom(double tan_min, double max_slope, double step, int bins) {
  if (std::isnan(tan_min)) return bins;
  const double beta = std::atan(tan_min);
  const double i = std::ceil((beta + max_slope) / step - 1e-9);
  if (i <= 0) return 0;
  return i >= bins ? bins : static_cast<int>(i);
}

// The same for tan(beta) > `tan_min` (the strict test of Eq. 1); bins are
// decided on the bin's own slope, so equality at a bin is excluded.
int FirstBinAbove(double tan_min, double max_slope, double step, int bins) {
  int i = FirstBinFrom(tan_min, max_slope, step, bins);
  if (i < bins && std::tan(-max_slope + i * step) <= tan_min) ++i;
  return i;
}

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
  return Status::Ok();
}

// One patch prepared for every direction.
struct PatchTargets {
  const FinePatchSample* patch = nullptr;
  std::vector<Target> targets;
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();  // x-y box
};

// The observed runs of every lane of `patch` along (d, p); lanes of width w
// starting at l_min.
std::vector<Run> ObserveLanes(const PatchTargets& patch, const Eigen::Vector2d& d,
                              const Eigen::Vector2d& p, double w, double l_min, std::size_t lanes,
                              double s_min, double s_max, double margin) {
  const OccupancyGrid& occ = *patch.patch->occupancy;
  const double h = 0.5 * occ.cell_m();
  const std::size_t samples = static_cast<std::size_t>(std::ceil((s_max - s_min) / h)) + 1;
  std::vector<Run> runs;
  for (std::size_t lane = 0; lane < lanes; ++lane) {
    const double l = l_min + (static_cast<double>(lane) + 0.5) * w;
    bool open = false;
    double first = 0, last = 0;
    for (std::size_t k = 0; k <= samples; ++k) {
      bool covered = false;
      double s = 0;
      if (k < samples) {
        s = std::min(s_max, s_min + static_cast<double>(k) * h);
        const Eigen::Vector2d q = s * d + l * p;
        covered = !occ.NearEmptyCell(q.x(), q.y(), margin);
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
  }

  const double step = options.slope_step_rad, max_slope = options.max_slope_rad;
  const int bins = static_cast<int>(std::floor(2 * max_slope / step + 1e-9)) + 1;
  const double sin_min = std::sin(options.theta_min_rad);
  const double cos_min = std::cos(options.theta_min_rad);
  // Eq. 1: self-locking iff theta < pi/2 + atan(mu) - alpha.
  const double theta_lock =
      kPi / 2 + std::atan(options.friction_coefficient) - options.grasp_force_angle_rad;
  const double w = model.lane_width_;
  const double margin = options.lateral_tolerance_m + 2 * options.hook_tip_radius_m;

  model.dirs_.resize(drags.size());
  std::vector<std::string> errors(drags.size());
  const int threads = EffectiveThreads(options.num_threads, drags.size());
  const bool finished = ParallelChunks(drags.size(), threads, options.should_stop, [&](
                                                                                     std::size_t k,
                                                                                     int) {
    const Eigen::Vector2d d = drags[k].normalized();
    const Eigen::Vector2d p(-d.y(), d.x());
    Direction& dir = model.dirs_[k];
    dir.bins.assign(static_cast<std::size_t>(bins), Bin{});
    dir.summary.drag = d;
    // Per patch: lane targets sorted by (lane, s) and the observed runs.
    struct PatchLanes {
      std::vector<LaneTarget> targets;
      std::vector<Run> runs;
    };
    std::vector<PatchLanes> lanes_of(prepared.size());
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
      const std::size_t lanes = static_cast<std::size_t>(std::ceil((l_max - l_min) / w));
      PatchLanes& pl = lanes_of[pi];
      pl.runs = ObserveLanes(pt, d, p, w, l_min, lanes, s_min, s_max, margin);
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
        if (lt.lane >= lanes) continue;
        lt.s = t.o.dot(d);
        // Step 2 (the sheared normal): graspable iff the texture's slope
        // along d plus the macro's change of slope reaches a threshold.
        const double a = -t.n.head<2>().dot(d), nz = t.n.z();
        if (nz > kVerticalNormalZ) {
          const double gd = a / nz, gp = -t.n.head<2>().dot(p) / nz;
          const double tan_local = t.slope.dot(d);
          const double lift = std::sqrt(1 + gp * gp);
          lt.grasp_lo = FirstBinFrom(tan_local + sin_min * lift / cos_min - gd, max_slope, step, bins);
          lt.grasp_hi = bins - 1;
          if (lt.grasp_lo > lt.grasp_hi) continue;
          if (theta_lock >= kPi) {
            lt.lock_lo = lt.grasp_lo;
            lt.lock_hi = lt.grasp_hi;
          } else if (theta_lock > 0) {
            const double c = std::cos(theta_lock);
            lt.lock_lo = std::max(lt.grasp_lo, FirstBinAbove(tan_local + c * lift /
                                                                 std::sqrt(1 - c * c) - gd,
                                                             max_slope, step, bins));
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
      std::sort(pl.targets.begin(), pl.targets.end(), [](const LaneTarget& x, const LaneTarget& y) {
        return x.lane != y.lane ? x.lane < y.lane : x.s < y.s;
      });
    }

    // Survival statistics per bin, run by run (step 4).
    std::vector<double> prev(static_cast<std::size_t>(bins));
    for (const PatchLanes& pl : lanes_of) {
      auto first = pl.targets.begin();
      for (const Run& run : pl.runs) {
        ++dir.summary.lanes;
        dir.summary.observed_length_m += run.b - run.a;
        std::fill(prev.begin(), prev.end(), run.a);
        first = std::lower_bound(first, pl.targets.end(), run, [](const LaneTarget& t, const Run& r) {
          return t.lane != r.lane ? t.lane < r.lane : t.s < r.a;
        });
        for (auto it = first; it != pl.targets.end() && it->lane == run.lane && it->s <= run.b;
             ++it) {
          for (int bi = it->grasp_lo; bi <= it->grasp_hi; ++bi) {
            Bin& bin = dir.bins[static_cast<std::size_t>(bi)];
            const double g = it->s - prev[static_cast<std::size_t>(bi)];
            bin.exposure += 0.5 * g * g;
            // Graspable triangles of one asperity lie within a tip radius of
            // each other: they count as one catch for the sample size.
            if (g > options.hook_tip_radius_m) ++bin.catches;
            if (bi >= it->lock_lo && bi <= it->lock_hi) bin.locking_measure += g;
            prev[static_cast<std::size_t>(bi)] = it->s;
          }
        }
        for (int bi = 0; bi < bins; ++bi) {
          Bin& bin = dir.bins[static_cast<std::size_t>(bi)];
          const double last = prev[static_cast<std::size_t>(bi)];
          bin.start_measure += last - run.a;
          bin.exposure += 0.5 * (run.b - last) * (run.b - last);
        }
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
      for (int lag = 1; lag <= kCorrelationLags; ++lag) {
        double n11 = 0, n10 = 0, n01 = 0, n00 = 0;
        for (const PatchLanes& pl : lanes_of) {
          // Graspable positions at the reference bin, per lane.
          auto catches_in = [&](std::size_t lane, double from, double to) {
            auto it = std::lower_bound(
                pl.targets.begin(), pl.targets.end(), std::make_pair(lane, from),
                [](const LaneTarget& t, const std::pair<std::size_t, double>& k) {
                  return t.lane != k.first ? t.lane < k.first : t.s < k.second;
                });
            for (; it != pl.targets.end() && it->lane == lane && it->s <= to; ++it) {
              if (ref >= it->grasp_lo && ref <= it->grasp_hi) return true;
            }
            return false;
          };
          for (const Run& r1 : pl.runs) {
            for (const Run& r2 : pl.runs) {
              if (r2.lane != r1.lane + static_cast<std::size_t>(lag)) continue;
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

double CatchModel::RateOf(const Direction& d, std::size_t bin, double* low, double* high) const {
  const Bin& b = d.bins[bin];
  const double tau = d.summary.tau;
  const double rate = b.exposure > 0 ? b.start_measure / b.exposure : 0;
  const double n_eff = static_cast<double>(b.catches) / tau;
  if (b.catches == 0) {
    *low = 0;
    // Rule of three over the effectively independent observed length.
    const double length = d.summary.observed_length_m / tau;
    *high = length > 0 ? 3 / length : INFINITY;
  } else {
    const double f = std::exp(1.96 / std::sqrt(std::max(1.0, n_eff)));
    *low = rate / f;
    *high = rate * f;
  }
  return rate;
}

HazardEstimate CatchModel::Hazard(std::size_t direction, double slope_rad) const {
  const Direction& d = dirs_[direction];
  const double step = options_.slope_step_rad, max_slope = options_.max_slope_rad;
  const std::size_t bins = d.bins.size();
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
  double lo0, hi0, lo1, hi1;
  const double r0 = RateOf(d, i0, &lo0, &hi0), r1 = RateOf(d, i1, &lo1, &hi1);
  h.rate_per_m = (1 - t) * r0 + t * r1;
  h.low_per_m = (1 - t) * lo0 + t * lo1;
  h.high_per_m = (1 - t) * hi0 + t * hi1;
  const Bin& b0 = d.bins[i0];
  const Bin& b1 = d.bins[i1];
  const double s0 = b0.start_measure > 0 ? b0.locking_measure / b0.start_measure : 1;
  const double s1 = b1.start_measure > 0 ? b1.locking_measure / b1.start_measure : 1;
  h.locking_share = (1 - t) * s0 + t * s1;
  return h;
}

double CatchModel::LateralCorrelation(std::size_t direction, double offset_m) const {
  const CatchDirectionSummary& s = dirs_[direction].summary;
  const double k = std::fabs(offset_m) / lane_width_;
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
