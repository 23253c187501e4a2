// JSON form of an analysis (the CLI's --json output), documented field by
// field in the README ("JSON output"). The same document comes out of
// `analyze --local` and, later, of the remote mode for the same input.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/pipeline/analysis.h"

namespace clawplan::cli {

struct JsonReportOptions {
  // Add centre, normal and theta of every graspable triangle.
  bool triangle_details = false;
  // Echoed in "input".
  std::string input_file;
  std::string input_units;
};

nlohmann::json AnalysisToJson(const AnalysisReport& report, const AnalysisOptions& options,
                              const JsonReportOptions& json_options);

}  // namespace clawplan::cli
