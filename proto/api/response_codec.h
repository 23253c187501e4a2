// AnalysisReport -> AnalyzeResponse.
//
// Used by the server for every answer and by `grasp_client analyze
// --local`, so the JSON a person gets is built from the same message in
// both modes.
#pragma once

#include "clawplan/pipeline/analysis.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::api {

// Fills `out` from `report`; `detail` says which optional parts to add.
// `options` are the options the analysis ran with (echoed as `effective`).
// Point indices (graspable points, triangles, the analysed cloud's order)
// are mapped through report.received_index, so that with dropped
// non-finite points they number the points as the client sent them.
void EncodeAnalyzeResponse(const AnalysisReport& report, const AnalysisOptions& options,
                           const grasp::v1::ResultDetail& detail, grasp::v1::AnalyzeResponse* out);

}  // namespace clawplan::api
