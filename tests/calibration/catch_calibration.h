// Calibration of the multi-scale planner's catch model against exact ground
// truth (issue 12's "Must show"): on generated two-scale walls
// (synth/two_scale_wall.h) the planner sees a claw-scale scan and a few fine
// patches; every hook it answers with the catch model (source kModel) is
// swept exactly on the wall's full 4 µm ground truth, and the predictions
// are scored (reliability by decile of predicted P(catch), Brier score
// against predicting the mean catch rate).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "clawplan/claw/claw_model.h"
#include "clawplan/status.h"

namespace clawplan::calibration {

struct CalibrationOptions {
  int walls = 15;
  std::uint64_t first_seed = 1;
  double wall_size_m = 4e-3;           // square ground-truth region
  double macro_rms_m = 0.1e-3;         // claw-scale surface
  double macro_correlation_m = 0.5e-3;
  double texture_rms_m = 7e-6;         // µm texture (seeded per wall)
  double texture_correlation_m = 30e-6;
  std::size_t claw_scale_stride = 25;  // claw-scale spacing = stride x 4 µm
  double patch_side_m = 0.8e-3;
  int patches = 2;                     // on the wall's diagonal
  double stroke_m = 250e-6;
  double arm_m = 1.0e-3;
  int hooks = 3;
  double hook_spacing_m = 120e-6;
  double position_step_m = 0.25e-3;
  double yaw_max_deg = 30, yaw_step_deg = 15;
  int threads = 0;
  bool verbose = false;  // one line per wall on stderr
};

struct ReliabilityRow {
  double lo = 0, hi = 0;   // predicted P(catch) in [lo, hi)
  std::size_t hooks = 0;
  double mean_predicted = 0;
  double observed = 0;     // share of those hooks the exact sweep catches
};

struct CalibrationReport {
  int walls = 0, patches = 0;
  std::size_t poses = 0;            // evaluated poses scored
  std::size_t estimated_hooks = 0;  // kModel hooks scored
  std::size_t exact_hooks = 0;      // kFinePatch hooks, checked against the truth
  std::size_t exact_mismatches = 0;
  double catch_rate = 0;            // observed, over the estimated hooks
  double brier = 0, brier_baseline = 0;  // model; predicting catch_rate
  double mean_min_effective_sample_size = 0;
  double seconds = 0;
  std::array<ReliabilityRow, 10> deciles{};

  // Brier skill: 1 - brier / brier_baseline.
  double skill() const { return brier_baseline > 0 ? 1 - brier / brier_baseline : 0; }
  // The criteria: every decile with at least `min_hooks` hooks
  // within `tolerance` of its mean prediction, skill >= min_skill, no exact
  // mismatch. `why` says which failed.
  bool MeetsTargets(std::size_t min_hooks, double tolerance, double min_skill,
                    std::string* why) const;
  // The reliability table and scores, Markdown.
  std::string Table() const;
};

ClawModel CalibrationClaw(const CalibrationOptions& options);

Result<CalibrationReport> RunCatchCalibration(const CalibrationOptions& options);

}  // namespace clawplan::calibration
