// JSON report built from an AnalyzeResponse: the document of
// `grasp_client analyze --json`, with the field names of json_report.h (and
// the README's "JSON report" table), so that `--server` and `--local` give
// the same document for the same input (timing_s apart).
//
// The response alone does not say everything the report echoes: the input
// file and its units, and what was asked for (wall frame, resampling,
// triangle details). JsonContext carries those.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "clawplan/pipeline/analysis.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::cli {

struct JsonContext {
  std::string input_file;         // "input.file"
  std::string input_units = "m";  // "input.units"
  // "parameters.wall_frame", "parameters.resample_spacing_m" (null if unset).
  bool estimate_wall_frame = false;
  std::optional<double> resample_spacing_m;
  // "roughness.plane_removed" (the pipeline's RoughnessOptions::remove_plane).
  bool roughness_plane_removed = true;
  // Add "graspable_triangle_details" to each direction (the response must
  // have been asked for detail.triangle_details).
  bool triangle_details = false;
  // Points the reader dropped before the analysis (--drop-non-finite);
  // "input.dropped_non_finite_points" adds AnalyzeResponse's own count.
  std::uint64_t reader_dropped_non_finite = 0;
};

// The context for a run of `options` on `input_file`.
JsonContext MakeJsonContext(const std::string& input_file, const std::string& input_units,
                            const AnalysisOptions& options, bool triangle_details);

// "graspable_triangles" comes from DirectionResult.graspable_triangles,
// so ask for detail.triangles to get them (an empty list otherwise).
nlohmann::json ResponseToJson(const grasp::v1::AnalyzeResponse& response,
                              const JsonContext& context);

}  // namespace clawplan::cli
