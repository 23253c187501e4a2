#include "local_answer.h"

#include "api/response_codec.h"

namespace clawplan::test_support {

std::optional<grasp::v1::AnalyzeResponse> LocalAnswer(const PointPatch& patch,
                                                      const AnalysisOptions& options,
                                                      const grasp::v1::ResultDetail& detail) {
  Result<AnalysisReport> report = RunAnalysis(patch, options);
  if (!report.ok()) return std::nullopt;
  grasp::v1::AnalyzeResponse response;
  api::EncodeAnalyzeResponse(*report, options, detail, &response);
  return response;
}

void ClearRunDependentFields(grasp::v1::AnalyzeResponse& response) {
  response.clear_timings();
  response.clear_threads();
  for (grasp::v1::DirectionResult& d : *response.mutable_directions()) d.clear_grasp_s();
}

}  // namespace clawplan::test_support
