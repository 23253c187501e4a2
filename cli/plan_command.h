// `grasp_client plan FILE --local [flags]`: recommended claw poses on a
// scanned wall (the pose planner of core/claw/pose_planner.h).
//
// Pipeline (the simplest path that means the same as `analyze`): the scan
// is read and RunAnalysis prepares it exactly as analyze does (--wall-frame,
// --crop, --resample, the same flags through AddAnalysisFlags), discriminating
// with the claw's tip radius and theta_min for the claw's four drag
// directions at yaw 0 (the graspability map of --svg). The planner then
// reuses that analysis's contacts (PlanClawPosesWithContacts on the analysed
// cloud), so contacts are found once. --hook-radius and --theta-min, when
// given, override the claw file's values; --direction, --claw-directions and
// --include-boundary are refused (the claw defines the directions, the
// planner excludes boundary contacts).
//
// Output: a ranking on stdout, best first (centre in mm in the analysed
// cloud's coordinates, yaw, holding force, tolerated wall acceleration next
// to the paper's 13.9 m/s^2, and per secondary claw the caught hooks,
// travel used and angle margin), or "no feasible pose: REASON" (exit 0: an
// answer, not an error). --json writes every per-claw and per-hook detail,
// --svg the graspability map with the poses drawn. --print-claw prints the
// claw as JSON (the default one, or --claw's) and exits, to start a claw
// file from.
//
// Exit codes (exit_codes.h): a bad flag 2; a bad scan or claw file 3 (the
// message names the file and the key); other errors as flags::ExitCodeFor.
#pragma once

#include <string>
#include <vector>

namespace clawplan::cli {

// Returns the process exit code; messages go to stderr, the ranking to
// stdout.
int RunPlanCommand(const std::vector<std::string>& args);

// The help text of the command (flags included).
std::string PlanHelp();

}  // namespace clawplan::cli
