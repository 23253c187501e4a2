#include "clawplan/claw/pose_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <sstream>
#include <tuple>

#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/discriminator/discriminator_options.h"
#include "discriminator/parallel_chunks.h"

namespace clawplan {

namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string Num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

Status Bad(const std::string& field, const std::string& rule, double got) {
  std::ostringstream s;
  s.precision(17);
  s << got;
  return InvalidArgument("PosePlannerOptions." + field + " must be " + rule + " (got " + s.str() +
                         ")");
}

// Occupancy of the points in the wall plane, for the coverage test.
class Coverage {
 public:
  Coverage(PointsView points, double cell, double margin) {
    if (points.empty()) return;
    x0_ = x1_ = points.x(0);
    y0_ = y1_ = points.y(0);
    for (std::size_t i = 1; i < points.size(); ++i) {
      x0_ = std::min(x0_, points.x(i));
      x1_ = std::max(x1_, points.x(i));
      y0_ = std::min(y0_, points.y(i));
      y1_ = std::max(y1_, points.y(i));
    }
    const double area = (x1_ - x0_) * (y1_ - y0_);
    if (!(area > 0)) return;
    cell_ = cell > 0 ? cell : 2 * std::sqrt(area / static_cast<double>(points.size()));
    // Keep the grid bounded (at most ~2^24 cells): coarser cells only
    // make the test more permissive near holes.
    while (((x1_ - x0_) / cell_ + 1) * ((y1_ - y0_) / cell_ + 1) > double(1 << 24)) cell_ *= 2;
    nx_ = static_cast<std::size_t>((x1_ - x0_) / cell_) + 1;
    ny_ = static_cast<std::size_t>((y1_ - y0_) / cell_) + 1;
    occupied_.assign(nx_ * ny_, 0);
    for (std::size_t i = 0; i < points.size(); ++i) {
      occupied_[Cell(points.x(i), points.y(i))] = 1;
    }
    // Summed-area table of empty cells, for the whole-claw fast path.
    empty_sum_.assign((nx_ + 1) * (ny_ + 1), 0);
    for (std::size_t j = 0; j < ny_; ++j) {
      for (std::size_t i = 0; i < nx_; ++i) {
        empty_sum_[(j + 1) * (nx_ + 1) + i + 1] =
            (occupied_[j * nx_ + i] ? 0 : 1) + empty_sum_[j * (nx_ + 1) + i + 1] +
            empty_sum_[(j + 1) * (nx_ + 1) + i] - empty_sum_[j * (nx_ + 1) + i];
      }
    }
    ix0_ = x0_ + margin;
    ix1_ = x1_ - margin;
    iy0_ = y0_ + margin;
    iy1_ = y1_ - margin;
    valid_ = true;
  }

  // Every sample of the segment a -> b inside the shrunk box and occupied.
  bool Segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    if (!valid_) return false;
    const double len = (b - a).norm();
    // A segment longer than the box's diagonal cannot lie inside it; NaN
    // (hooks at overflowing positions: 10,000 hooks 1e308 m apart) cannot
    // either. Returning early also keeps n in int's range: converting a
    // huge or NaN count was undefined (found by tests/fuzz).
    if (!(len <= std::hypot(ix1_ - ix0_, iy1_ - iy0_))) return false;
    const int n = static_cast<int>(std::ceil(len / (0.5 * cell_))) + 1;
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d q = a + (b - a) * (static_cast<double>(k) / n);
      if (!(q.x() >= ix0_ && q.x() <= ix1_ && q.y() >= iy0_ && q.y() <= iy1_)) return false;
      if (!occupied_[Cell(q.x(), q.y())]) return false;
    }
    return true;
  }

  // True when the square of half-side `half` around c lies inside the
  // shrunk box and every cell it touches is occupied: then Segment() is
  // true for every segment inside the square (a sufficient condition only).
  bool Square(const Eigen::Vector2d& c, double half) const {
    if (!valid_) return false;
    if (!(c.x() - half >= ix0_ && c.x() + half <= ix1_ && c.y() - half >= iy0_ &&
          c.y() + half <= iy1_)) {
      return false;
    }
    const std::size_t a = Cell(c.x() - half, c.y() - half), b = Cell(c.x() + half, c.y() + half);
    const std::size_t i0 = a % nx_, j0 = a / nx_, i1 = b % nx_ + 1, j1 = b / nx_ + 1;
    const std::size_t w = nx_ + 1;
    return empty_sum_[j1 * w + i1] - empty_sum_[j0 * w + i1] - empty_sum_[j1 * w + i0] +
               empty_sum_[j0 * w + i0] ==
           0;
  }

  double x0() const { return x0_; }
  double x1() const { return x1_; }
  double y0() const { return y0_; }
  double y1() const { return y1_; }

 private:
  std::size_t Cell(double x, double y) const {
    const std::size_t i =
        std::min(nx_ - 1, static_cast<std::size_t>(std::max(0.0, (x - x0_) / cell_)));
    const std::size_t j =
        std::min(ny_ - 1, static_cast<std::size_t>(std::max(0.0, (y - y0_) / cell_)));
    return j * nx_ + i;
  }
  bool valid_ = false;
  double x0_ = 0, x1_ = 0, y0_ = 0, y1_ = 0, ix0_ = 0, ix1_ = 0, iy0_ = 0, iy1_ = 0;
  double cell_ = 1;
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> occupied_;
  std::vector<std::int64_t> empty_sum_;
};

// The compact record every searched pose keeps for ranking.
struct Candidate {
  bool feasible = false;
  bool full = true;
  int claws = 0;
  int hooks = 0;
  std::int64_t reserve_q = 0;  // rounded to 1e-9 m
  std::int64_t margin_q = 0;   // rounded to 1e-9 rad
  int yaw = 0, row = 0, col = 0;
};

bool Before(const Candidate& a, const Candidate& b) {
  // Larger is better for claws, hooks, reserve and margin: b's value on the
  // left (not a negation, which overflows for INT64_MIN); the tie key ascends.
  return std::make_tuple(!a.feasible, !a.full, b.claws, b.hooks, b.reserve_q, b.margin_q, a.yaw,
                         a.row, a.col) < std::make_tuple(!b.feasible, !b.full, a.claws, a.hooks,
                                                         a.reserve_q, a.margin_q, b.yaw, b.row,
                                                         b.col);
}

// v in units of 1e-9, saturated: a huge stroke (1e300 m) makes a reserve
// whose llround is out of range (found by plan_grasp_request_fuzzer); NaN
// ranks lowest.
std::int64_t Quantise(double v) {
  const double q = v * 1e9;
  if (std::isnan(q)) return std::numeric_limits<std::int64_t>::min();
  constexpr double kLimit = 9.2e18;  // below 2^63
  return static_cast<std::int64_t>(std::llround(std::clamp(q, -kLimit, kLimit)));
}

struct Plan {
  explicit Plan(const ClawModel& c) : claw(c) {}
  const ClawModel& claw;
  double step = 0, tol = 0, nms = 0;
  PositionRange range;
  std::vector<double> yaws;
  std::size_t nx = 0, ny = 0;
  // [yaw][claw]
  std::vector<std::array<HookSweepIndex, kSecondaryClawCount>> index;
  // Hook rest offsets in the claw frame, per claw.
  std::array<std::vector<Eigen::Vector2d>, kSecondaryClawCount> rest;
  std::array<Eigen::Vector2d, kSecondaryClawCount> drag;  // claw frame, unit
  double reach = 0;  // max |rest| + stroke: every hook path within this of the centre
};

// Evaluates one pose fully (coverage, sweeps, holding, feasibility) into
// `pose`, whose vectors are reused (no allocation once sized).
void EvaluateInto(const Plan& plan, const Coverage& coverage, const PosePlannerOptions& options,
                  int yaw, int row, int col, ClawPose& pose) {
  const ClawModel& claw = plan.claw;
  pose.feasible = false;
  pose.partial_coverage = false;
  pose.claws_catching = 0;
  pose.caught_hooks = 0;
  pose.min_stroke_reserve_m = 0;
  pose.min_angle_margin_rad = 0;
  pose.holding = HoldingEstimate{};
  pose.infeasible_reason.clear();
  pose.x_m = plan.range.x_min + col * plan.step;
  pose.y_m = plan.range.y_min + row * plan.step;
  pose.yaw_rad = plan.yaws[yaw];
  pose.column = col;
  pose.row = row;
  pose.yaw_index = yaw;
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  const Eigen::Vector2d centre(pose.x_m, pose.y_m);
  auto rotate = [&](const Eigen::Vector2d& v) {
    return Eigen::Vector2d(c * v.x() - s * v.y(), s * v.x() + c * v.y());
  };
  std::array<ClawCatchCount, kSecondaryClawCount> counts;
  bool first_reserve = true;
  const bool all_covered = coverage.Square(centre, plan.reach);
  for (int k = 0; k < kSecondaryClawCount; ++k) {
    SecondaryClawResult& out = pose.claws[k];
    out.id = static_cast<SecondaryClawId>(k);
    const HookSweepIndex& index = plan.index[yaw][k];
    out.drag_wall = index.drag();
    out.caught_hooks = 0;
    out.locking_hooks = 0;
    out.holding_force_n = 0;
    out.hooks.resize(plan.rest[k].size());
    for (std::size_t h = 0; h < plan.rest[k].size(); ++h) {
      HookResult& hr = out.hooks[h];
      hr = HookResult{};
      hr.hook = static_cast<int>(h);
      hr.rest_xy = centre + rotate(plan.rest[k][h]);
      hr.path_covered =
          all_covered || coverage.Segment(hr.rest_xy, hr.rest_xy + claw.stroke_m * out.drag_wall);
      if (!hr.path_covered) pose.partial_coverage = true;
    }
  }
  if (pose.partial_coverage && !options.allow_partial_coverage) return;
  for (int k = 0; k < kSecondaryClawCount; ++k) {
    SecondaryClawResult& out = pose.claws[k];
    const HookSweepIndex& index = plan.index[yaw][k];
    for (HookResult& hr : out.hooks) {
      hr.contact = index.Sweep(hr.rest_xy, claw.stroke_m, plan.tol);
      if (!hr.contact.caught) continue;
      hr.stroke_reserve_m = claw.stroke_m - hr.contact.travel_m;
      hr.angle_margin_rad = AngleMargin(hr.contact.theta_rad, claw.theta_min_rad);
      hr.self_locking = IsSelfLocking(hr.contact.theta_rad, claw.friction_coefficient,
                                      claw.grasp_force_angle_rad);
      ++out.caught_hooks;
      if (hr.self_locking) ++out.locking_hooks;
      if (first_reserve) {
        pose.min_stroke_reserve_m = hr.stroke_reserve_m;
        pose.min_angle_margin_rad = hr.angle_margin_rad;
        first_reserve = false;
      } else {
        pose.min_stroke_reserve_m = std::min(pose.min_stroke_reserve_m, hr.stroke_reserve_m);
        pose.min_angle_margin_rad = std::min(pose.min_angle_margin_rad, hr.angle_margin_rad);
      }
    }
    counts[k] = {out.caught_hooks, out.locking_hooks, out.drag_wall};
    pose.caught_hooks += out.caught_hooks;
    if (out.caught_hooks > 0) ++pose.claws_catching;
  }
  pose.holding = EstimateHolding(claw, counts);
  for (int k = 0; k < kSecondaryClawCount; ++k) {
    pose.claws[k].holding_force_n = pose.holding.claw_force_n[k];
  }
  const int need = options.min_longitudinal_hooks;
  const int upper = pose.claws[0].caught_hooks, lower = pose.claws[1].caught_hooks;
  const double required = pose.holding.weight_n * options.safety_factor;
  if (upper < need && lower < need) {
    pose.infeasible_reason = "neither the upper nor the lower claw catches enough hooks";
  } else if (upper < need) {
    pose.infeasible_reason = "the upper claw catches too few hooks";
  } else if (lower < need) {
    pose.infeasible_reason = "the lower claw catches too few hooks";
  } else if (!(pose.holding.holding_force_n > required)) {
    pose.infeasible_reason = "holding force " + Num(pose.holding.holding_force_n) +
                             " N does not exceed weight x safety factor " + Num(required) + " N";
  } else {
    pose.feasible = true;
  }
}

ClawPose Evaluate(const Plan& plan, const Coverage& coverage, const PosePlannerOptions& options,
                  int yaw, int row, int col) {
  ClawPose pose;
  EvaluateInto(plan, coverage, options, yaw, row, col, pose);
  return pose;
}

// What one chunk of the search (one yaw, one row) found.
struct ChunkResult {
  std::vector<Candidate> candidates;
  std::size_t covered = 0, evaluated = 0, feasible = 0;
  bool any_upper = false, any_lower = false, any_both = false;
  double best_holding = -1;
};

}  // namespace

Status ValidatePosePlannerOptions(const PosePlannerOptions& o) {
  if (o.position_range) {
    const PositionRange& r = *o.position_range;
    for (double v : {r.x_min, r.x_max, r.y_min, r.y_max}) {
      if (!std::isfinite(v)) {
        return InvalidArgument("PosePlannerOptions.position_range must be finite");
      }
    }
    if (r.x_min > r.x_max) return Bad("position_range.x_min", "<= x_max", r.x_min);
    if (r.y_min > r.y_max) return Bad("position_range.y_min", "<= y_max", r.y_min);
  }
  if (!std::isfinite(o.position_step_m) || o.position_step_m < 0) {
    return Bad("position_step_m", "finite and >= 0", o.position_step_m);
  }
  const double pi = std::numbers::pi;
  if (!(o.yaw_min_rad >= -pi && o.yaw_min_rad <= pi)) {
    return Bad("yaw_min_rad", "in [-pi, pi]", o.yaw_min_rad);
  }
  if (!(o.yaw_max_rad >= o.yaw_min_rad && o.yaw_max_rad <= pi)) {
    return Bad("yaw_max_rad", "in [yaw_min_rad, pi]", o.yaw_max_rad);
  }
  if (o.yaw_max_rad > o.yaw_min_rad && !(std::isfinite(o.yaw_step_rad) && o.yaw_step_rad > 0)) {
    return Bad("yaw_step_rad", "finite and > 0", o.yaw_step_rad);
  }
  if (!std::isfinite(o.lateral_tolerance_m) || o.lateral_tolerance_m < 0) {
    return Bad("lateral_tolerance_m", "finite and >= 0", o.lateral_tolerance_m);
  }
  if (o.min_longitudinal_hooks < 1) {
    return Bad("min_longitudinal_hooks", ">= 1", o.min_longitudinal_hooks);
  }
  if (!(std::isfinite(o.safety_factor) && o.safety_factor >= 1)) {
    return Bad("safety_factor", "finite and >= 1", o.safety_factor);
  }
  if (!std::isfinite(o.coverage_cell_m) || o.coverage_cell_m < 0) {
    return Bad("coverage_cell_m", "finite and >= 0", o.coverage_cell_m);
  }
  if (o.top_k < 1) return Bad("top_k", ">= 1", o.top_k);
  if (!std::isfinite(o.nms_min_distance_m) || o.nms_min_distance_m < 0) {
    return Bad("nms_min_distance_m", "finite and >= 0", o.nms_min_distance_m);
  }
  if (o.max_poses < 1) return Bad("max_poses", ">= 1", 0);
  if (o.num_threads < 0) return Bad("num_threads", ">= 0", o.num_threads);
  if (!(o.discriminator_tolerance >= 0 && o.discriminator_tolerance <= 1e-3)) {
    return Bad("discriminator_tolerance", "in [0, 1e-3]", o.discriminator_tolerance);
  }
  return Status::Ok();
}

Result<PosePlan> PlanClawPoses(PointsView points, const ClawModel& claw,
                               const PosePlannerOptions& options) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateClawModel(claw));
  CLAWPLAN_RETURN_IF_ERROR(ValidatePosePlannerOptions(options));
  const auto start = Clock::now();
  DiscriminatorOptions d;
  d.hook_radius_m = claw.hook_tip_radius_m;
  d.theta_min_rad = claw.theta_min_rad;
  d.tolerance = options.discriminator_tolerance;
  d.num_threads = options.num_threads;
  d.should_stop = options.should_stop;
  Result<ContactSet> contacts = FindContacts(points, d);
  if (!contacts.ok()) return contacts.status();
  const double contacts_s = Since(start);
  Result<PosePlan> plan = PlanClawPosesWithContacts(points, *contacts, claw, options);
  if (plan.ok()) {
    plan->summary.contacts_s = contacts_s;
    plan->summary.total_s = Since(start);
  }
  return plan;
}

Result<PosePlan> PlanClawPosesWithContacts(PointsView points, const ContactSet& contacts,
                                           const ClawModel& claw,
                                           const PosePlannerOptions& options) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateClawModel(claw));
  CLAWPLAN_RETURN_IF_ERROR(ValidatePosePlannerOptions(options));
  const auto start = Clock::now();
  auto stop = [&] { return options.should_stop && options.should_stop(); };
  PosePlan result;
  PosePlannerSummary& sum = result.summary;
  sum.contacts = contacts.contacts.size();

  Plan plan(claw);
  plan.step = options.position_step_m > 0 ? options.position_step_m : claw.stroke_m / 8;
  plan.tol = options.lateral_tolerance_m > 0 ? options.lateral_tolerance_m : claw.hook_tip_radius_m;
  plan.nms = options.nms_min_distance_m > 0 ? options.nms_min_distance_m : claw.stroke_m;
  sum.position_step_m = plan.step;
  sum.lateral_tolerance_m = plan.tol;
  sum.nms_min_distance_m = plan.nms;

  const Coverage coverage(points, options.coverage_cell_m, claw.hook_tip_radius_m);
  if (options.position_range) {
    plan.range = *options.position_range;
  } else {
    plan.range = {coverage.x0(), coverage.x1(), coverage.y0(), coverage.y1()};
  }
  // Grid sizes are counted in doubles and checked against max_poses before
  // any becomes a size_t: a wide range over a tiny step (or a tiny yaw
  // step) counts far beyond 2^64, and converting such a double to size_t
  // is undefined behaviour (found by tests/fuzz/analyze_request_fuzzer);
  // the yaws are only listed once the search is known to fit.
  auto count = [](double lo, double hi, double step) {
    return std::floor((hi - lo) / step * (1 + 1e-12) + 1e-9) + 1;
  };
  const double nx = count(plan.range.x_min, plan.range.x_max, plan.step);
  const double ny = count(plan.range.y_min, plan.range.y_max, plan.step);
  const bool yaw_range = options.yaw_max_rad > options.yaw_min_rad;
  const double nyaw =
      yaw_range ? count(options.yaw_min_rad, options.yaw_max_rad, options.yaw_step_rad) : 1;
  const double searched = nx * ny * nyaw;
  if (!(searched <= static_cast<double>(options.max_poses))) {
    return ResourceExhausted("pose search of " + Num(searched) +
                             " poses exceeds PosePlannerOptions.max_poses (" +
                             std::to_string(options.max_poses) + ")");
  }
  plan.nx = static_cast<std::size_t>(nx);
  plan.ny = static_cast<std::size_t>(ny);
  if (yaw_range) {
    const std::size_t n = static_cast<std::size_t>(nyaw);
    for (std::size_t k = 0; k < n; ++k) {
      plan.yaws.push_back(options.yaw_min_rad + static_cast<double>(k) * options.yaw_step_rad);
    }
  } else {
    plan.yaws.push_back(options.yaw_min_rad);
  }
  sum.yaws = static_cast<int>(plan.yaws.size());
  sum.poses_searched = static_cast<std::size_t>(searched);

  // Grasp tests: once per yaw and secondary claw.
  bool any_graspable[2] = {false, false};
  for (int k = 0; k < kSecondaryClawCount; ++k) {
    plan.drag[k] = UnitDragDirection(claw.claws[k]);
    for (int h = 0; h < claw.claws[k].hook_count; ++h) {
      plan.rest[k].push_back(HookRestInClawFrame(claw.claws[k], h));
      plan.reach = std::max(plan.reach, plan.rest[k].back().norm() + claw.stroke_m);
    }
  }
  const auto grasp_start = Clock::now();
  plan.index.resize(plan.yaws.size());
  for (std::size_t y = 0; y < plan.yaws.size(); ++y) {
    if (stop()) return Cancelled("pose planning cancelled");
    const double c = std::cos(plan.yaws[y]), s = std::sin(plan.yaws[y]);
    for (int k = 0; k < kSecondaryClawCount; ++k) {
      const Eigen::Vector2d dw(c * plan.drag[k].x() - s * plan.drag[k].y(),
                               s * plan.drag[k].x() + c * plan.drag[k].y());
      const auto t = Clock::now();
      const DirectionResult g =
          EvaluateGrasp(contacts, points.size(), Eigen::Vector3d(dw.x(), dw.y(), 0),
                        claw.theta_min_rad, options.num_threads);
      sum.grasp_s += Since(t);
      if (k < 2 && !g.graspable_triangles.empty()) any_graspable[k] = true;
      plan.index[y][k] = HookSweepIndex(g, dw, plan.tol);
    }
  }
  (void)grasp_start;

  // Sweep every pose; keep compact candidates.
  const auto sweep_start = Clock::now();
  // Chunks are (yaw, row) pairs, merged in chunk order; the ranking below is
  // a total order, so the result does not depend on the thread count.
  const std::size_t chunk_count = plan.yaws.size() * plan.ny;
  std::vector<ChunkResult> chunks(chunk_count);
  const int threads = EffectiveThreads(options.num_threads, chunk_count);
  std::vector<ClawPose> scratch(static_cast<std::size_t>(threads));
  const bool finished =
      ParallelChunks(chunk_count, threads, options.should_stop, [&](std::size_t chunk, int slot) {
        const int y = static_cast<int>(chunk / plan.ny);
        const int j = static_cast<int>(chunk % plan.ny);
        ChunkResult& out = chunks[chunk];
        ClawPose& pose = scratch[static_cast<std::size_t>(slot)];
        for (std::size_t i = 0; i < plan.nx; ++i) {
          EvaluateInto(plan, coverage, options, y, j, static_cast<int>(i), pose);
          if (!pose.partial_coverage) ++out.covered;
          if (pose.partial_coverage && !options.allow_partial_coverage) continue;
          ++out.evaluated;
          const bool up = pose.claws[0].caught_hooks >= options.min_longitudinal_hooks;
          const bool lo = pose.claws[1].caught_hooks >= options.min_longitudinal_hooks;
          out.any_upper |= up;
          out.any_lower |= lo;
          if (up && lo) {
            out.any_both = true;
            out.best_holding = std::max(out.best_holding, pose.holding.holding_force_n);
          }
          if (pose.feasible) ++out.feasible;
          if (!pose.feasible && !options.return_infeasible) continue;
          Candidate cand;
          cand.feasible = pose.feasible;
          cand.full = !pose.partial_coverage;
          cand.claws = pose.claws_catching;
          cand.hooks = pose.caught_hooks;
          cand.reserve_q = Quantise(pose.min_stroke_reserve_m);
          cand.margin_q = Quantise(pose.min_angle_margin_rad);
          cand.yaw = pose.yaw_index;
          cand.row = pose.row;
          cand.col = pose.column;
          out.candidates.push_back(cand);
        }
      });
  if (!finished) return Cancelled("pose planning cancelled");
  std::vector<Candidate> candidates;
  bool any_upper = false, any_lower = false, any_both = false;
  double best_holding = -1;
  for (ChunkResult& c : chunks) {
    sum.poses_covered += c.covered;
    sum.poses_evaluated += c.evaluated;
    sum.feasible_poses += c.feasible;
    any_upper |= c.any_upper;
    any_lower |= c.any_lower;
    any_both |= c.any_both;
    best_holding = std::max(best_holding, c.best_holding);
    candidates.insert(candidates.end(), c.candidates.begin(), c.candidates.end());
    c.candidates = {};
  }
  std::sort(candidates.begin(), candidates.end(), Before);

  // Non-maximum suppression down the ranking.
  for (const Candidate& cand : candidates) {
    if (static_cast<int>(result.poses.size()) >= options.top_k) break;
    const double x = plan.range.x_min + cand.col * plan.step;
    const double y = plan.range.y_min + cand.row * plan.step;
    bool far = true;
    for (const ClawPose& kept : result.poses) {
      if (std::hypot(kept.x_m - x, kept.y_m - y) < plan.nms) {
        far = false;
        break;
      }
    }
    if (!far) continue;
    result.poses.push_back(Evaluate(plan, coverage, options, cand.yaw, cand.row, cand.col));
  }

  if (sum.feasible_poses == 0) {
    const std::string where = "within stroke";
    if (sum.poses_evaluated == 0) {
      sum.reason =
          "no claw pose in the search range has all its hook paths inside the "
          "scanned area";
    } else if (!any_upper && !any_lower) {
      sum.reason = (!any_graspable[0] && !any_graspable[1])
                       ? "no graspable ground for the upper and lower claws (no graspable "
                         "contact for their drag directions)"
                       : "no graspable ground for the upper and lower claws " + where;
    } else if (!any_upper) {
      sum.reason = "no graspable ground for the upper claw " + where;
    } else if (!any_lower) {
      sum.reason = "no graspable ground for the lower claw " + where;
    } else if (!any_both) {
      sum.reason = "no pose where both the upper and the lower claw catch at least " +
                   std::to_string(options.min_longitudinal_hooks) + " hook(s) " + where;
    } else {
      sum.reason = "holding force too low: best " + Num(best_holding) + " N, needed more than " +
                   Num(claw.mass_kg * kStandardGravityMps2 * options.safety_factor) +
                   " N (weight x safety factor)";
    }
  }
  sum.sweep_s = Since(sweep_start);
  sum.total_s = Since(start);
  return result;
}

}  // namespace clawplan
