// LocalAnswer and ClearRunDependentFields: what grasp_server must answer,
// computed in the test's own process, and the fields two correct answers to
// the same request may still differ in, cleared before comparing them.
#pragma once

#include <optional>

#include "clawplan/pipeline/analysis.h"
#include "clawplan/point_patch.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::test_support {

// RunAnalysis + EncodeAnalyzeResponse in process. Empty optional if the
// analysis fails.
std::optional<grasp::v1::AnalyzeResponse> LocalAnswer(const PointPatch& patch,
                                                      const AnalysisOptions& options,
                                                      const grasp::v1::ResultDetail& detail = {});

// Drops what legitimately differs between two runs: timings, per
// direction grasp_s, the thread count.
void ClearRunDependentFields(grasp::v1::AnalyzeResponse& response);

}  // namespace clawplan::test_support
