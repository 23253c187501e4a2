// `grasp_client analyze FILE --local [flags]`: read a scan, run the
// analysis pipeline in-process, print a summary, write JSON / points.
#pragma once

#include <string>
#include <vector>

namespace clawplan::cli {

// Returns the process exit code (see exit_codes.h); messages go to stderr,
// the summary to stdout.
int RunAnalyzeCommand(const std::vector<std::string>& args);

// The help text of the command (flags included).
std::string AnalyzeHelp();

}  // namespace clawplan::cli
