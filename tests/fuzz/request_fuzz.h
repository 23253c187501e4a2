// Shared body of the request-path fuzz targets (analyze_request_fuzzer.cc,
// plan_grasp_request_fuzzer.cc): what grasp_server does with the bytes of
// one Analyze / PlanGrasp call, minus gRPC and the admission queue
// (server/patch_analyzer.cc, PatchAnalyzer::Run):
//   1. parse the bytes as the message (protobuf);
//   2. api::DecodeAnalyzeRequest (and DecodeAnalyzePlanOption /
//      DecodePlanJob) with the server's checks;
//   3. RunAnalysis on the decoded job, then PlanClawPoses(WithContacts)
//      exactly as the server picks between them;
//   4. api::EncodeAnalyzeResponse / EncodePosePlan into the response.
// Limits that keep one input fast (each is a server setting or an explicit
// clamp, see request_fuzz.cc): at most kMaxPoints points (decode limit,
// also bounds the resample grid), one thread, a neighbour-pair budget for
// the discriminator, a pose budget and a coarse-enough coverage cell for
// the planner.
#pragma once

#include <cstddef>
#include <cstdint>

namespace clawplan::fuzz {

// The bytes are a serialized grasp.v1.AnalyzeRequest.
int FuzzAnalyzeRequest(const std::uint8_t* data, std::size_t size);
// The bytes are a serialized grasp.v1.PlanGraspRequest.
int FuzzPlanGraspRequest(const std::uint8_t* data, std::size_t size);

}  // namespace clawplan::fuzz
