// `grasp_client analyze FILE --server HOST:PORT [flags]`: read a scan here,
// analyse it on a grasp_server, print the same summary and write the same
// JSON document as `analyze FILE --local` (timing_s apart).
#pragma once

#include <string>
#include <vector>

#include "clawplan/pipeline/analysis.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::cli {

// `args` are the analyze command's arguments (FILE, --server and the
// flags of --local; --threads is accepted and has no effect: the server
// chooses). Returns the process exit code (exit_codes.h).
int RunRemoteAnalyze(const std::vector<std::string>& args);

std::string RemoteAnalyzeHelp();

// The summary `analyze` prints, from a response (text_output for people).
void PrintResponseSummary(const std::string& file, const std::string& units,
                          const grasp::v1::AnalyzeResponse& response);

}  // namespace clawplan::cli
