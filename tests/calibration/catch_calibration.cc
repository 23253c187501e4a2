#include "catch_calibration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "clawplan/claw/hook_sweep.h"
#include "clawplan/claw/pose_planner.h"
#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/synth/two_scale_wall.h"

namespace clawplan::calibration {
namespace {

constexpr double kDeg = 3.141592653589793 / 180;

}  // namespace

ClawModel CalibrationClaw(const CalibrationOptions& o) {
  ClawModel c;  // the paper's forces, mass, friction, theta_min, 10 µm tips
  c.claws[0].arm_offset_m = {0, o.arm_m};
  c.claws[1].arm_offset_m = {0, -o.arm_m};
  c.claws[2].arm_offset_m = {-o.arm_m, 0};
  c.claws[3].arm_offset_m = {o.arm_m, 0};
  for (SecondaryClawModel& s : c.claws) {
    s.hook_count = o.hooks;
    s.hook_spacing_m = o.hook_spacing_m;
  }
  c.stroke_m = o.stroke_m;
  return c;
}

Result<CalibrationReport> RunCatchCalibration(const CalibrationOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  CalibrationReport report;
  const ClawModel claw = CalibrationClaw(o);
  std::array<double, 10> sum_p{}, sum_y{};
  double brier = 0, sum_all_y = 0, sum_ess = 0;
  for (int w = 0; w < o.walls; ++w) {
    const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(w);
    TwoScaleWallOptions wo;
    wo.size_x_m = wo.size_y_m = o.wall_size_m;
    wo.macro_rms_height_m = o.macro_rms_m;
    wo.macro_correlation_length_m = o.macro_correlation_m;
    wo.macro_seed = seed;
    wo.texture.rms_height_m = o.texture_rms_m;
    wo.texture.correlation_length_m = o.texture_correlation_m;
    wo.texture.seed = 1000 + seed;
    wo.claw_scale_stride = o.claw_scale_stride;
    wo.patch_side_m = o.patch_side_m;
    const double a = o.wall_size_m / 4;
    for (int k = 0; k < o.patches; ++k) {
      // Along the diagonal, evenly between -a and a.
      const double t = o.patches == 1 ? 0 : -a + 2 * a * k / (o.patches - 1);
      wo.patch_centres_m.emplace_back(t, t);
    }
    Result<TwoScaleWall> wall = MakeTwoScaleWall(wo);
    if (!wall.ok()) return wall.status();

    // Ground truth: the spec's discriminator on the whole 4 µm wall.
    DiscriminatorOptions d;
    d.hook_radius_m = claw.hook_tip_radius_m;
    d.theta_min_rad = claw.theta_min_rad;
    d.num_threads = o.threads;
    Result<ContactSet> truth = FindContacts(wall->fine.points, d);
    if (!truth.ok()) return truth.status();

    PlanningScene scene;
    scene.claw_scale = wall->claw_scale.points;
    for (std::size_t k = 0; k < wall->patches.size(); ++k) {
      scene.fine_patches.push_back({"patch " + std::to_string(k), wall->patches[k].patch.points});
    }
    PosePlannerOptions po;
    const double reach =
        std::hypot(o.arm_m, 0.5 * (o.hooks - 1) * o.hook_spacing_m) + o.stroke_m + 50e-6;
    const double half = 0.5 * o.wall_size_m - reach;
    if (!(half > 0)) return InvalidArgument("calibration claw does not fit the wall");
    po.position_range = PositionRange{-half, half, -half, half};
    po.position_step_m = o.position_step_m;
    po.return_infeasible = true;
    po.top_k = 1 << 30;
    po.nms_min_distance_m = kNoMinimumSeparation;  // one pose per centre and yaw
    po.num_threads = o.threads;
    // One plan per yaw: every evaluated pose is returned and scored (the
    // planner keeps one yaw per centre when it searches several).
    std::vector<ClawPose> poses;
    double tol = 0, min_ess = INFINITY, plan_s = 0;
    const int yaws = static_cast<int>(std::floor(2 * o.yaw_max_deg / o.yaw_step_deg + 1e-9)) + 1;
    for (int y = 0; y < yaws; ++y) {
      po.yaw_min_rad = po.yaw_max_rad = (-o.yaw_max_deg + y * o.yaw_step_deg) * kDeg;
      Result<PosePlan> plan = PlanClawPoses(scene, claw, po);
      if (!plan.ok()) return plan.status();
      tol = plan->summary.lateral_tolerance_m;
      min_ess = std::min(min_ess, plan->summary.catch_model.min_effective_sample_size);
      plan_s += plan->summary.total_s;
      poses.insert(poses.end(), plan->poses.begin(), plan->poses.end());
    }
    sum_ess += min_ess;

    // Exact sweeps of the ground truth, per drag direction.
    std::map<std::pair<double, double>, HookSweepIndex> index;
    auto truth_index = [&](const Eigen::Vector2d& drag) -> const HookSweepIndex& {
      auto key = std::make_pair(drag.x(), drag.y());
      auto it = index.find(key);
      if (it == index.end()) {
        const DirectionResult g =
            EvaluateGrasp(*truth, wall->fine.size(), Eigen::Vector3d(drag.x(), drag.y(), 0),
                          claw.theta_min_rad, o.threads);
        it = index.emplace(key, HookSweepIndex(g, drag, tol)).first;
      }
      return it->second;
    };
    std::size_t wall_hooks = 0;
    for (const ClawPose& pose : poses) {
      ++report.poses;
      for (const SecondaryClawResult& c : pose.claws) {
        const HookSweepIndex& exact = truth_index(c.drag_wall);
        for (const HookResult& h : c.hooks) {
          const HookCatch t = exact.Sweep(h.rest_xy, claw.stroke_m, tol);
          if (h.source == CatchSource::kFinePatch) {
            ++report.exact_hooks;
            if (t.caught != h.contact.caught ||
                (t.caught && std::fabs(t.travel_m - h.contact.travel_m) > 1e-12)) {
              ++report.exact_mismatches;
            }
            continue;
          }
          if (h.source != CatchSource::kModel || h.contact.caught) continue;
          const double p = h.catch_probability, y = t.caught ? 1 : 0;
          const std::size_t bin = std::min<std::size_t>(9, static_cast<std::size_t>(p * 10));
          ++report.deciles[bin].hooks;
          sum_p[bin] += p;
          sum_y[bin] += y;
          brier += (p - y) * (p - y);
          sum_all_y += y;
          ++report.estimated_hooks;
          ++wall_hooks;
        }
      }
    }
    ++report.walls;
    report.patches += static_cast<int>(wall->patches.size());
    if (o.verbose) {
      std::fprintf(stderr,
                   "wall %d (seed %llu): slope rms %.3f, %zu poses, %zu estimated hooks, min ESS "
                   "%.1f, plan %.2f s\n",
                   w, static_cast<unsigned long long>(seed), wall->macro_slope_rms_x,
                   poses.size(), wall_hooks, min_ess, plan_s);
    }
  }
  const double n = static_cast<double>(report.estimated_hooks);
  if (n > 0) {
    report.catch_rate = sum_all_y / n;
    report.brier = brier / n;
    report.brier_baseline = report.catch_rate * (1 - report.catch_rate);
  }
  report.mean_min_effective_sample_size = report.walls ? sum_ess / report.walls : 0;
  for (std::size_t b = 0; b < 10; ++b) {
    ReliabilityRow& r = report.deciles[b];
    r.lo = 0.1 * static_cast<double>(b);
    r.hi = 0.1 * static_cast<double>(b + 1);
    if (r.hooks > 0) {
      r.mean_predicted = sum_p[b] / static_cast<double>(r.hooks);
      r.observed = sum_y[b] / static_cast<double>(r.hooks);
    }
  }
  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

bool CalibrationReport::MeetsTargets(std::size_t min_hooks, double tolerance, double min_skill,
                                     std::string* why) const {
  std::string reasons;
  for (const ReliabilityRow& r : deciles) {
    if (r.hooks < min_hooks) continue;
    if (std::fabs(r.observed - r.mean_predicted) > tolerance) {
      char line[160];
      std::snprintf(line, sizeof line, "decile [%.1f, %.1f): observed %.3f vs predicted %.3f; ",
                    r.lo, r.hi, r.observed, r.mean_predicted);
      reasons += line;
    }
  }
  if (skill() < min_skill) {
    char line[96];
    std::snprintf(line, sizeof line, "Brier skill %.3f below %.3f; ", skill(), min_skill);
    reasons += line;
  }
  if (exact_mismatches > 0) {
    reasons += std::to_string(exact_mismatches) + " exact fine-patch hooks differ from the truth; ";
  }
  if (estimated_hooks == 0) reasons += "no estimated hook scored; ";
  if (why != nullptr) *why = reasons;
  return reasons.empty();
}

std::string CalibrationReport::Table() const {
  std::string out;
  char line[200];
  std::snprintf(line, sizeof line,
                "%d walls, %d fine patches, %zu poses scored, %zu estimated hooks (observed catch "
                "rate %.3f), %zu exact fine-patch hooks (%zu differ from the truth)\n\n",
                walls, patches, poses, estimated_hooks, catch_rate, exact_hooks, exact_mismatches);
  out += line;
  out += "| predicted P(catch) | hooks | mean predicted | observed | difference |\n";
  out += "| --- | ---: | ---: | ---: | ---: |\n";
  for (const ReliabilityRow& r : deciles) {
    if (r.hooks == 0) {
      std::snprintf(line, sizeof line, "| %.1f - %.1f | 0 | | | |\n", r.lo, r.hi);
    } else {
      std::snprintf(line, sizeof line, "| %.1f - %.1f | %zu | %.3f | %.3f | %+.3f |\n", r.lo, r.hi,
                    r.hooks, r.mean_predicted, r.observed, r.observed - r.mean_predicted);
    }
    out += line;
  }
  std::snprintf(line, sizeof line,
                "\nBrier score %.4f; predicting the mean catch rate %.4f; skill %.1f %% "
                "(mean of the walls' smallest effective sample size %.1f; %.1f s)\n",
                brier, brier_baseline, 100 * skill(), mean_min_effective_sample_size, seconds);
  out += line;
  return out;
}

}  // namespace clawplan::calibration
