#include "claw/pose_ranking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace clawplan {

std::int64_t QuantiseForRanking(double v) {
  const double q = v * 1e9;
  if (std::isnan(q)) return std::numeric_limits<std::int64_t>::min();
  constexpr double kLimit = 9.2e18;  // below 2^63
  return static_cast<std::int64_t>(std::llround(std::clamp(q, -kLimit, kLimit)));
}

PoseCandidate CandidateOf(const ClawPose& pose) {
  PoseCandidate cand;
  cand.feasible = pose.feasible;
  cand.feasible_q = QuantiseForRanking(pose.feasible_probability);
  cand.full = !pose.partial_coverage;
  double claws = 0, hooks = 0;
  for (const SecondaryClawResult& c : pose.claws) {
    claws += c.any_hook_probability;
    hooks += c.expected_caught_hooks;
  }
  cand.claws_q = QuantiseForRanking(claws);
  cand.hooks_q = QuantiseForRanking(hooks);
  cand.reserve_q = QuantiseForRanking(pose.min_stroke_reserve_m);
  cand.margin_q = QuantiseForRanking(pose.min_angle_margin_rad);
  cand.holding_q = QuantiseForRanking(pose.holding.holding_force_n);
  cand.yaw = pose.yaw_index;
  cand.row = pose.row;
  cand.col = pose.column;
  return cand;
}

bool RanksBefore(const PoseCandidate& a, const PoseCandidate& b) {
  // Larger is better for everything but the tie key: b's value on the left
  // (not a negation, which overflows for INT64_MIN); the tie key ascends.
  return std::make_tuple(!a.feasible, b.feasible_q, !a.full, b.claws_q, b.hooks_q, b.reserve_q,
                         b.margin_q, b.holding_q, a.yaw, a.row, a.col) <
         std::make_tuple(!b.feasible, a.feasible_q, !b.full, a.claws_q, a.hooks_q, a.reserve_q,
                         a.margin_q, a.holding_q, b.yaw, b.row, b.col);
}

void RankCandidates(std::vector<PoseCandidate>& candidates) {
  std::sort(candidates.begin(), candidates.end(), RanksBefore);
}

std::vector<PoseCandidate> SuppressNonMaxima(
    const std::vector<PoseCandidate>& ranked, int top_k, double min_distance,
    const std::function<Eigen::Vector2d(const PoseCandidate&)>& centre_of) {
  std::vector<PoseCandidate> kept;
  std::vector<Eigen::Vector2d> kept_centres;
  for (const PoseCandidate& cand : ranked) {
    if (static_cast<int>(kept.size()) >= top_k) break;
    const Eigen::Vector2d c = centre_of(cand);
    bool far = true;
    for (const Eigen::Vector2d& k : kept_centres) {
      if (std::hypot(k.x() - c.x(), k.y() - c.y()) < min_distance) {
        far = false;
        break;
      }
    }
    if (!far) continue;
    kept.push_back(cand);
    kept_centres.push_back(c);
  }
  return kept;
}

}  // namespace clawplan
