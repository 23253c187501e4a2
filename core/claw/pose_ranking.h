// Ranking and non-maximum suppression of the pose planner (pose_planner.h,
// steps 6 and 7), on the compact record every searched pose leaves.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "clawplan/claw/pose_planner.h"

namespace clawplan {

// What the ranking needs of one searched pose.
// Expectations are quantised (QuantiseForRanking) so that rounding noise
// does not reorder equal poses; for exact answers they are the integer
// counts and 0 / 1, so the order is the single-cloud planner's.
struct PoseCandidate {
  bool feasible = false;
  std::int64_t feasible_q = 0;    // P(feasible)
  bool full = true;               // full coverage
  std::int64_t claws_q = 0;       // expected secondary claws catching >= 1 hook
  std::int64_t hooks_q = 0;       // expected caught hooks
  std::int64_t reserve_q = 0;     // min stroke reserve, QuantiseForRanking
  std::int64_t margin_q = 0;      // min angle margin, QuantiseForRanking
  std::int64_t holding_q = 0;     // expected holding force
  int yaw = 0, row = 0, col = 0;  // the tie key
};

// v in units of 1e-9 (metres or radians), rounded, saturated at about
// +-9.2e18 (a huge stroke makes a reserve whose llround would be out of
// range); NaN gives INT64_MIN, so that it ranks lowest.
std::int64_t QuantiseForRanking(double v);

// The candidate of an evaluated pose.
PoseCandidate CandidateOf(const ClawPose& pose);

// The planner's order, a strict total order: true when `a` ranks before
// `b`. Feasible first, then larger P(feasible), full coverage, more
// (expected) claws catching, more (expected) caught hooks, larger reserve,
// larger margin, larger expected holding force; then the tie key (yaw, row,
// column) ascending.
bool RanksBefore(const PoseCandidate& a, const PoseCandidate& b);

// Sorts `candidates` best first (RanksBefore).
void RankCandidates(std::vector<PoseCandidate>& candidates);

// Non-maximum suppression down `ranked` (best first): a candidate is kept
// when its centre (`centre_of`) is at least `min_distance` from every kept
// one, until `top_k` are kept. The kept candidates, best first.
std::vector<PoseCandidate> SuppressNonMaxima(
    const std::vector<PoseCandidate>& ranked, int top_k, double min_distance,
    const std::function<Eigen::Vector2d(const PoseCandidate&)>& centre_of);

}  // namespace clawplan
