// `grasp_client stream DIR --server HOST:PORT [analysis flags]`: streams
// every scan file of DIR (.pcd .ply .xyz .txt .csv .asc, sorted by name) to
// the server as patches with sequence ids 1..N over one StreamAnalyze call,
// and prints one line per answer as it arrives:
//   [1] a.xyz: 900 points, graspable (+0,-1,+0) 120; 0.034 s
//   [2] b.xyz: INVALID_ARGUMENT: cloud: 2 points; the discriminator needs at least 3
// A file that cannot be read is reported on its own line and not sent (its
// sequence id is skipped). Exit 0 when every patch was answered OK, else the
// exit code of the first failure.
#pragma once

#include <string>
#include <vector>

namespace clawplan::cli {

int RunStreamCommand(const std::vector<std::string>& args);

}  // namespace clawplan::cli
