// The analysis flags shared by every command that analyses a cloud
// (analyze now; plan and the remote modes later), parsed into the core's
// AnalysisOptions so that every command means the same by the same flag.
#pragma once

#include <cstddef>
#include <string>

#include "clawplan/io/scan_reader.h"
#include "clawplan/pipeline/analysis.h"
#include "flags/flag_parser.h"

namespace clawplan::cli {

// Declares --hook-radius, --theta-min, --direction, --claw-directions,
// --resample, --resample-method, --crop, --wall-frame, --up,
// --include-boundary, --threads, --gaussian-cutoff, --no-roughness,
// --max-points, --units, --drop-non-finite.
void AddAnalysisFlags(flags::FlagParser& flags);

struct AnalysisConfig {
  ScanReadOptions read;
  std::string units_name = "m";
  AnalysisOptions analysis;
  // Points the reader dropped for a NaN/Inf coordinate (--drop-non-finite),
  // set by ReadInput; the JSON's input.dropped_non_finite_points.
  std::size_t dropped_non_finite = 0;
};

// ReadScan(file, config.read), counting the dropped points into
// config.dropped_non_finite.
Result<PointPatch> ReadInput(const std::string& file, AnalysisConfig& config);

// INVALID_ARGUMENT naming the flag for any value that does not parse or is
// out of range (the core re-validates, but a flag name is the better
// message for a person).
Result<AnalysisConfig> ParseAnalysisFlags(const flags::FlagParser& flags);

}  // namespace clawplan::cli
