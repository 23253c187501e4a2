// CatchModel: how far a hook travels before it catches, learned from fine
// patches, for hook paths that no fine patch covers.
//
// Why. Hooks catch on micrometre asperities; a claw-size scan (0.5 mm
// spacing) resolves none of them, and no robot scans 10 cm at 4 µm. A robot
// can add small fine patches (a laser profiler's few mm^2 under an arm). The
// model measures, on those patches and with the exact discriminator, how
// often a hook catches per millimetre of travel, and transfers that to the
// rest of the claw-scale surface, where only the macro slope is known.
//
// Measurement (per drag direction d, unit, wall plane; p = d turned +90°).
//  1. Targets: every contact of a fine patch (FindContacts on the patch, the
//     planner's footprint; boundary contacts excluded), projected on the
//     wall plane as s = o . d, l = o . p (o its ball centre).
//  2. Slope. The texture rides on the claw-scale surface as heights add in
//     surface metrology (ISO 25178 separates waviness and roughness
//     additively in z): where the macro surface rises along d by beta
//     (tan(beta) = grad z . d of the SlopeField of the claw-scale scan),
//     the wall is the patch's texture with its heights sheared by
//     tan(beta) - tan(beta_local) along d, beta_local being the macro slope
//     at the contact itself (the same SlopeField, which must cover the
//     patch). A contact whose normal n has n_z > 0 is a surface facet of
//     slope g_d = -(n . d) / n_z along d and g_p = -(n . p) / n_z across;
//     sheared, its slope along d is g_d + tan(beta) - tan(beta_local), and
//     it is graspable (spec step 8, drag d in the wall plane) iff that
//     reaches sin(theta_min) sqrt(1 + g_p^2) / cos(theta_min), i.e. for
//     every beta from a threshold up. At beta = beta_local this is the
//     spec's grasp test. Vertical (n_z = 0: the faces of a scanned grid's
//     ledges) and downward-facing contacts keep their normal. Assumptions:
//     the shear keeps every contact a contact at the same place (the
//     empty-ball test is not re-run on the sheared points), and the macro
//     slope across d does not matter.
//  3. Lanes. The patch is cut into lanes parallel to d, of width 2 x the
//     lateral tolerance (a hook at a lane's centre line sweeps exactly that
//     lane's targets, hook_sweep.h). A lane is observed where its centre
//     line keeps a distance of (lateral tolerance + 2 r) from every empty
//     cell of the patch's occupancy grid; each maximal observed run [a, b]
//     along s is one observation.
//  4. Survival. A hook starting at s0 in [a, b] catches at the first
//     graspable target s >= s0 in its lane (the hook sweep, from every start
//     point at once). With the run's graspable targets c_1 < ... < c_m, the
//     starts in [a, c_m] catch (start measure E = c_m - a) after a travel
//     uniform over each gap g_i = c_i - c_(i-1) (g_1 = c_1 - a), and the
//     starts beyond c_m are censored at b. For a constant hazard (S(L) =
//     exp(-lambda L)) the maximum-likelihood rate over all runs is
//       lambda = sum E / sum T,  T = sum_i g_i^2 / 2 + (b - c_m)^2 / 2,
//     per metre of wall-plane travel. It is measured for macro slopes beta
//     on bins of slope_step_rad over [-max_slope_rad, max_slope_rad] and
//     interpolated linearly in beta; outside, the end bin is used and the
//     estimate is flagged extrapolated.
//  5. Uncertainty. Neighbouring lanes see the same asperities: the catch
//     indicators (catch within L0 = 1 / lambda) of lanes k apart have a phi
//     correlation phi_k (measured for k = 1 .. kCorrelationLags at the
//     reference slope: the bin nearest 0 with at least 20 catches). The
//     effective sample size of a bin is its catch count over
//     tau = 1 + 2 sum_k max(0, phi_k), and its 95 % interval is lambda x
//     exp(-+1.96 / sqrt(n_eff)) (a bin with no catch: [0, 3 / effective
//     observed length]).
// A hook's P(catch within its stroke) follows from the cumulative hazard
// along its path (planner, pose_planner.h). The model assumes the texture is
// statistically the same everywhere on the wall (stationary) and in every
// patch; it is never extrapolated to an invented texture: without fine
// patches there is no model.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "clawplan/discriminator/contact.h"
#include "clawplan/discriminator/occupancy_grid.h"
#include "clawplan/multiscale/slope_field.h"
#include "clawplan/points_view.h"
#include "clawplan/status.h"

namespace clawplan {

class ComputePool;  // clawplan/compute/compute_pool.h

inline constexpr int kCorrelationLags = 8;

// One fine patch as the model reads it. The pointers must outlive Build().
struct FinePatchSample {
  std::string name;                           // starts its messages
  PointsView points;                          // wall frame, the claw-scale scan's coordinates
  const ContactSet* contacts = nullptr;       // FindContacts on `points`
  const OccupancyGrid* occupancy = nullptr;   // the patch's footprint grid
};

struct CatchModelOptions {
  double hook_tip_radius_m = 10e-6;           // r, > 0
  double theta_min_rad = 0.6981317007977318;  // [0, pi/2)
  double lateral_tolerance_m = 10e-6;         // > 0
  // Self-locking share of the catches (Eq. 1): friction and pull angle.
  double friction_coefficient = 1.19175359259421;
  double grasp_force_angle_rad = 1.5707963267948966;
  // Slope bins: step (> 0) and range [-max, max] (in (0, 80°]).
  double slope_step_rad = 0.04363323129985824;  // 2.5 degrees
  double max_slope_rad = 1.0471975511965976;    // 60 degrees
  // Work bound: when the patches hold more contacts than this, only every
  // k-th lane is measured (k = ceil(contacts / this); the lane correlation
  // is then measured between the lanes kept, k lanes apart), so the cost
  // stays that of about this many contacts per direction. Neighbouring
  // lanes (2 x the lateral tolerance apart) see mostly the same asperities,
  // so little information is lost. >= 1.
  std::size_t max_targets = 600'000;
  int num_threads = 0;                          // 0 = the usable cores
  ComputePool* compute_pool = nullptr;          // not owned; lends the threads
  std::function<bool()> should_stop;            // polled per direction
};

// The catch rate for one drag direction at one macro slope.
struct HazardEstimate {
  double rate_per_m = 0;   // lambda, catches per metre of wall-plane travel
  double low_per_m = 0;    // 95 % interval
  double high_per_m = 0;
  double locking_share = 1;  // share of hooks catching there whose contact self-locks (Eq. 1)
  bool extrapolated = false;  // slope beyond the bins
};

struct CatchDirectionSummary {
  Eigen::Vector2d drag = Eigen::Vector2d::Zero();
  std::size_t lanes = 0;          // observed runs
  double observed_length_m = 0;   // sum of run lengths
  double reference_slope_rad = 0;
  std::size_t reference_catches = 0;  // catches in the reference bin
  std::array<double, kCorrelationLags> lane_correlation{};  // phi_k
  double tau = 1;                     // 1 + 2 sum max(0, phi_k)
  double effective_sample_size = 0;   // reference_catches / tau
  double reference_rate_per_m = 0;
};

struct CatchModelSummary {
  std::size_t patches = 0;
  std::size_t targets = 0;            // contacts of all patches with a macro slope
  std::size_t targets_without_slope = 0;
  double lane_width_m = 0;
  std::size_t lane_stride = 1;           // every lane_stride-th lane measured (max_targets)
  double min_effective_sample_size = 0;  // over directions
  double build_s = 0;
};

class CatchModel {
 public:
  CatchModel() = default;

  // Measures the model for every direction in `drags` (unit or not; finite,
  // non-zero). INVALID_ARGUMENT for bad options (field named), no patch, a
  // patch without contacts or occupancy, a bad direction, or a patch with no
  // observed lane for some direction (named: "NAME: no lane ...");
  // CANCELLED when options.should_stop says so.
  static Result<CatchModel> Build(std::span<const FinePatchSample> patches,
                                  const SlopeField& macro, std::span<const Eigen::Vector2d> drags,
                                  const CatchModelOptions& options);

  std::size_t directions() const { return dirs_.size(); }

  // The rate for direction `direction` (index into `drags`) at macro slope
  // `slope_rad` along it. Precondition: direction < directions().
  HazardEstimate Hazard(std::size_t direction, double slope_rad) const;

  // phi of the catches of two paths `offset_m` apart across the drag,
  // linear between the measured lags (lane_stride x lane width apart), 0
  // beyond the last.
  double LateralCorrelation(std::size_t direction, double offset_m) const;

  const CatchDirectionSummary& direction_summary(std::size_t direction) const {
    return dirs_[direction].summary;
  }
  const CatchModelSummary& summary() const { return summary_; }

 private:
  struct Bin {
    std::size_t catches = 0;     // distinct catch positions (more than r apart)
    double start_measure = 0;    // sum E, metres
    double locking_measure = 0;  // the part of sum E that catches on a self-locking contact
    double exposure = 0;       // sum T, square metres
  };
  struct Rate {
    double rate = 0, low = 0, high = 0, locking_share = 1;
  };
  struct Direction {
    std::vector<Bin> bins;
    std::vector<Rate> rates;  // per bin, from bins and summary.tau
    CatchDirectionSummary summary;
  };
  static Rate RateOf(const Direction& d, std::size_t bin);

  CatchModelOptions options_;
  double lane_width_ = 0;
  std::size_t lane_stride_ = 1;
  std::vector<Direction> dirs_;
  CatchModelSummary summary_;
};

}  // namespace clawplan
