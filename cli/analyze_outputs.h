// What `grasp_client analyze` writes once it has an AnalyzeResponse, in
// either mode: --local encodes its in-process report into the same message
// (api::EncodeAnalyzeResponse), so summary, JSON, points, SVG and PLY are
// produced by one code path and cannot drift apart between the modes.
#pragma once

#include <string>

#include "clawplan/status.h"
#include "cli/analysis_flags.h"
#include "flags/flag_parser.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::cli {

// Declares --json, --triangle-details, --dump-points, --svg, --ply, --quiet.
void AddAnalyzeOutputFlags(flags::FlagParser& flags);

// The optional parts the response must carry for the flags given.
grasp::v1::ResultDetail DetailForOutputs(const flags::FlagParser& flags);

// The analysed cloud a response carries (detail.analysed_cloud, xyz_f64),
// named `file`.
PointPatch AnalysedCloud(const grasp::v1::PointCloud& cloud, const std::string& file);

// Writes every output the flags ask for and prints the summary on stdout
// (unless --quiet or --json -). Errors name the file that could not be
// written.
Status EmitAnalyzeOutputs(const flags::FlagParser& flags, const std::string& file,
                          const AnalysisConfig& config, const grasp::v1::AnalyzeResponse& response);

}  // namespace clawplan::cli
