#include "server/grasp_service.h"

#include <chrono>
#include <optional>
#include <thread>

#include "api/request_codec.h"
#include "api/status_codec.h"
#include "server/bounded_queue.h"
#include "server/call_cancellation.h"
#include "server/call_log.h"
#include "server/patch_assembler.h"

#ifndef CLAWPLAN_VERSION
#define CLAWPLAN_VERSION "unknown"
#endif

namespace clawplan::service {
namespace {

using Clock = std::chrono::steady_clock;

// How often an idle stream handler checks whether its call is still alive.
constexpr auto kStreamPoll = std::chrono::milliseconds(50);

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The wire status of a call's outcome (api::ToGrpcStatus, its field named
// in `request`), with the grpc-retry-pushback-ms trailer when the server
// advises a retry (busy, shutting down).
grpc::Status Answer(grpc::ServerContext* context, const Status& status,
                    const api::RequestTypes& request) {
  if (status.retry_after()) {
    context->AddTrailingMetadata("grpc-retry-pushback-ms",
                                 std::to_string(status.retry_after()->count()));
  }
  return api::ToGrpcStatus(status, request);
}

const api::RequestTypes& StreamRequestTypes() {
  static const api::RequestTypes types = {grasp::v1::PatchChunk::descriptor(),
                                          grasp::v1::AnalyzeRequest::descriptor()};
  return types;
}

}  // namespace

const char* ServerVersion() { return CLAWPLAN_VERSION; }

GraspService::GraspService(const ServerConfig& config, const TokenAuth* auth,
                           AdmissionControl* admission, const std::atomic<bool>* stopping,
                           ServiceMetrics* metrics)
    : config_(config),
      auth_(auth),
      admission_(admission),
      stopping_(stopping),
      metrics_(metrics),
      analyzer_(AnalyzerSettings{config.max_points, config.threads_per_request, config.tile_points},
                admission) {}

void GraspService::Finish(const CallRecord& record) {
  LogCallRecord(record);
  if (metrics_ != nullptr) metrics_->Record(record);
}

grpc::Status GraspService::Analyze(grpc::ServerContext* context,
                                   const grasp::v1::AnalyzeRequest* request,
                                   grasp::v1::AnalyzeResponse* response) {
  const auto start = Clock::now();
  CallRecord record;
  record.method = "Analyze";
  record.peer = context->peer();
  grpc::Status status = auth_->Check(*context);
  if (status.ok()) {
    CallCancellation cancel(context, stopping_);
    status = Answer(context, analyzer_.Analyze(*request, cancel, response, &record),
                    {grasp::v1::AnalyzeRequest::descriptor()});
  }
  if (status.ok()) {
    record.DescribeAnswer(*response,
                          response->has_plan_summary() ? &response->plan_summary() : nullptr);
  } else {
    response->Clear();
  }
  record.status = status;
  record.total_s = SecondsSince(start);
  Finish(record);
  return status;
}

grpc::Status GraspService::PlanGrasp(grpc::ServerContext* context,
                                     const grasp::v1::PlanGraspRequest* request,
                                     grasp::v1::PlanGraspResponse* response) {
  const auto start = Clock::now();
  CallRecord record;
  record.method = "PlanGrasp";
  record.peer = context->peer();
  grpc::Status status = auth_->Check(*context);
  if (status.ok()) {
    CallCancellation cancel(context, stopping_);
    status = Answer(context, analyzer_.PlanGrasp(*request, cancel, response, &record),
                    {grasp::v1::PlanGraspRequest::descriptor()});
  }
  if (status.ok()) {
    record.DescribeAnswer(response->analysis(), &response->summary());
  } else {
    response->Clear();
  }
  record.status = status;
  record.total_s = SecondsSince(start);
  Finish(record);
  return status;
}

grpc::Status GraspService::StreamAnalyze(
    grpc::ServerContext* context,
    grpc::ServerReaderWriter<grasp::v1::PatchResult, grasp::v1::PatchChunk>* stream) {
  const auto start = Clock::now();
  CallRecord summary;
  summary.method = "StreamAnalyze";
  summary.peer = context->peer();
  if (grpc::Status denied = auth_->Check(*context); !denied.ok()) {
    summary.status = denied;
    summary.total_s = SecondsSince(start);
    Finish(summary);
    return denied;
  }
  CallCancellation cancel(context, stopping_);
  BoundedQueue<AssembledPatch> pending(static_cast<std::size_t>(config_.stream_pending));

  // Reader: chunks -> completed patches, in stream order. Blocks on a full
  // queue (backpressure); ends when the client half-closes, the call dies
  // or the handler closes the queue.
  std::thread reader([&] {
    PatchAssembler assembler(config_.max_points);
    grasp::v1::PatchChunk chunk;
    bool open = true;
    while (open && stream->Read(&chunk)) {
      for (AssembledPatch& patch : assembler.Add(chunk)) {
        if (!pending.Push(std::move(patch))) {
          open = false;
          break;
        }
      }
      chunk.Clear();
    }
    if (open) {
      if (std::optional<AssembledPatch> unfinished = assembler.Finish()) {
        pending.Push(std::move(*unfinished));
      }
    }
    pending.Close();
  });

  // Handler: analyse and answer each patch in order.
  int patches = 0, failed = 0;
  Status end;
  while (true) {
    std::optional<AssembledPatch> patch;
    const auto popped = pending.PopFor(kStreamPoll, patch);
    if (popped == BoundedQueue<AssembledPatch>::PopResult::kClosed) break;
    if (popped == BoundedQueue<AssembledPatch>::PopResult::kTimeout) {
      if (cancel.ShouldStop()) {
        end = cancel.Explain(Cancelled("the stream was stopped"));
        break;
      }
      continue;
    }
    const auto patch_start = Clock::now();
    grasp::v1::PatchResult result;
    result.set_sequence_id(patch->sequence_id);
    CallRecord record;
    record.method = "StreamAnalyze";
    record.peer = summary.peer;
    record.sequence_id = patch->sequence_id;
    Status status = patch->status;
    if (status.ok()) {
      status = analyzer_.Analyze(patch->request, cancel, result.mutable_response(), &record);
    }
    patch.reset();  // free the points before writing the answer
    const grpc::Status wire = api::ToGrpcStatus(status, StreamRequestTypes());
    if (status.ok()) {
      const grasp::v1::AnalyzeResponse& answer = result.response();
      record.DescribeAnswer(answer, answer.has_plan_summary() ? &answer.plan_summary() : nullptr);
    }
    record.status = wire;
    record.total_s = SecondsSince(patch_start);
    Finish(record);
    ++patches;
    if (!status.ok()) {
      ++failed;
      result.clear_response();
      result.set_status_code(static_cast<int>(wire.error_code()));
      result.set_status_message(wire.error_message());
      *result.mutable_status() = api::ToRpcStatus(status, StreamRequestTypes());
    }
    if (cancel.ShouldStop()) {  // the client is gone or out of time
      end = cancel.Explain(Cancelled("the stream was stopped"));
      break;
    }
    if (!stream->Write(result)) {
      end = Cancelled("the client went away (write failed)");
      break;
    }
  }
  if (!end.ok()) {
    // Unblock the reader: a pending Read returns false once the call is
    // cancelled, a pending Push once the queue is closed.
    cancel.Cancel();
    context->TryCancel();
  }
  pending.Close();
  reader.join();

  summary.status = Answer(context, end, {});
  summary.total_s = SecondsSince(start);
  summary.extra = {{"patches", std::to_string(patches)}, {"failed", std::to_string(failed)}};
  Finish(summary);
  return summary.status;
}

grpc::Status GraspService::GetServerInfo(grpc::ServerContext* context,
                                         const grasp::v1::GetServerInfoRequest* /*request*/,
                                         grasp::v1::ServerInfo* response) {
  const auto start = Clock::now();
  CallRecord record;
  record.method = "GetServerInfo";
  record.peer = context->peer();
  grpc::Status status = auth_->Check(*context);
  if (status.ok()) {
    response->set_version(ServerVersion());
    response->set_max_points(config_.max_points);
    response->set_max_message_bytes(static_cast<std::uint64_t>(config_.max_message_bytes));
    response->set_worker_threads(static_cast<std::uint32_t>(admission_->workers()));
    response->set_queue_capacity(static_cast<std::uint32_t>(admission_->queue_capacity()));
    *response->mutable_defaults() = api::DefaultDiscriminatorParams();
    response->set_auth_required(auth_->required());
    response->set_tls(config_.tls());
  }
  record.status = status;
  record.total_s = SecondsSince(start);
  Finish(record);
  return status;
}

}  // namespace clawplan::service
