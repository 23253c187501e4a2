// GraspService: grasp.v1.GraspPlanner on gRPC's synchronous API.
//
// Every method first checks the bearer token (token_auth.h) and answers
// UNAUTHENTICATED without one. Errors are the core's statuses mapped once,
// here, with api::ToGrpcStatus. Every request is logged as one structured
// line (call_log.h) and, with metrics on, counted once (service_metrics.h).
//
//  Analyze        PatchAnalyzer: admission (RESOURCE_EXHAUSTED at once when
//                 workers and queue are full), decode, analysis, encode. A
//                 call whose client cancels or whose deadline passes stops
//                 within a few milliseconds of work: CANCELLED or
//                 DEADLINE_EXCEEDED. With AnalyzeRequest.plan it also plans
//                 claw poses on the analysed patch (patch_analyzer.h).
//  PlanGrasp      Analyze's steps for request.analysis, then the pose
//                 planner with request.claw and request.search on the
//                 analysed patch, contacts computed once: the same admission,
//                 cancellation and logging (one line, rpc=PlanGrasp, with
//                 poses=N feasible=M). No feasible pose is OK with
//                 no_pose_reason; a bad claw or search is INVALID_ARGUMENT
//                 naming the field ("claw.stroke_m", "search.top_k").
//  StreamAnalyze  a reader thread assembles chunks into patches
//                 (PatchAssembler) and queues them, at most
//                 config.stream_pending waiting (then it stops reading:
//                 backpressure); the handler thread analyses them in order
//                 and writes one PatchResult each, while the client goes on
//                 sending. A bad patch (protocol or decoding error, a full
//                 server: RESOURCE_EXHAUSTED) gets its code and message in its
//                 PatchResult and the stream goes on. The call ends OK when
//                 the client has half-closed and every patch is answered;
//                 CANCELLED / DEADLINE_EXCEEDED when the client cancels or
//                 the deadline passes. A patch whose request sets plan gets
//                 its poses in its PatchResult.response.
//  GetServerInfo  version, limits, workers, queue, defaults, auth, TLS.
#pragma once

#include <atomic>
#include <string>

#include <grpcpp/grpcpp.h>

#include "grasp/v1/grasp.grpc.pb.h"
#include "server/admission_control.h"
#include "server/patch_analyzer.h"
#include "server/server_config.h"
#include "server/service_metrics.h"
#include "server/token_auth.h"

namespace clawplan::service {

// The project version grasp_server reports (CMake's PROJECT_VERSION).
const char* ServerVersion();

class GraspService final : public grasp::v1::GraspPlanner::Service {
 public:
  // `auth`, `admission`, `stopping` and `metrics` must outlive the service.
  // When `stopping` becomes true every call in flight stops (UNAVAILABLE).
  // Every call's record goes to `metrics` (null: no metrics).
  GraspService(const ServerConfig& config, const TokenAuth* auth, AdmissionControl* admission,
               const std::atomic<bool>* stopping, ServiceMetrics* metrics = nullptr);

  grpc::Status Analyze(grpc::ServerContext* context, const grasp::v1::AnalyzeRequest* request,
                       grasp::v1::AnalyzeResponse* response) override;
  grpc::Status PlanGrasp(grpc::ServerContext* context, const grasp::v1::PlanGraspRequest* request,
                         grasp::v1::PlanGraspResponse* response) override;
  grpc::Status StreamAnalyze(
      grpc::ServerContext* context,
      grpc::ServerReaderWriter<grasp::v1::PatchResult, grasp::v1::PatchChunk>* stream) override;
  grpc::Status GetServerInfo(grpc::ServerContext* context,
                             const grasp::v1::GetServerInfoRequest* request,
                             grasp::v1::ServerInfo* response) override;

 private:
  // Logs `record` and counts it in the metrics: once per call, patch or
  // stream.
  void Finish(const CallRecord& record);

  const ServerConfig config_;
  const TokenAuth* const auth_;
  AdmissionControl* const admission_;
  const std::atomic<bool>* const stopping_;
  ServiceMetrics* const metrics_;
  PatchAnalyzer analyzer_;
};

}  // namespace clawplan::service
