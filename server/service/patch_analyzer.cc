#include "service/patch_analyzer.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <utility>

#include "api/request_codec.h"
#include "api/response_codec.h"
#include "core/pipeline/analysis.h"

namespace clawplan::service {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Status PatchAnalyzer::Analyze(const grasp::v1::AnalyzeRequest& request, CallCancellation& cancel,
                              grasp::v1::AnalyzeResponse* response, CallRecord* record) {
  CallRecord scratch;
  CallRecord& r = record != nullptr ? *record : scratch;
  r.DescribeRequest(request);

  Result<AdmissionControl::Slot> slot =
      admission_->Acquire([&cancel] { return cancel.ShouldStop(); }, &r.queue_s);
  if (!slot.ok()) return cancel.Explain(slot.status());
  spdlog::debug("admitted rpc={} peer={} queue_s={:.6f}", r.method, r.peer, r.queue_s);
  if (cancel.ShouldStop()) return cancel.Explain(Cancelled("stopped before decoding"));

  auto start = std::chrono::steady_clock::now();
  api::RequestLimits limits;
  limits.max_points = settings_.max_points;
  Result<api::AnalysisJob> job = api::DecodeAnalyzeRequest(request, limits);
  r.decode_s = SecondsSince(start);
  if (!job.ok()) return job.status();

  AnalysisOptions& options = job->options;
  options.discriminator.num_threads = settings_.threads_per_request;
  options.discriminator.should_stop = [&cancel] { return cancel.ShouldStop(); };
  start = std::chrono::steady_clock::now();
  Result<AnalysisReport> report = RunAnalysis(std::move(job->patch), options);
  r.analysis_s = SecondsSince(start);
  if (!report.ok()) return cancel.Explain(report.status());

  start = std::chrono::steady_clock::now();
  api::EncodeAnalyzeResponse(*report, options, job->detail, response);
  r.encode_s = SecondsSince(start);

  grasp::v1::Timings* t = response->mutable_timings();
  t->set_queue_s(r.queue_s);
  t->set_decode_s(r.decode_s);
  t->set_encode_s(r.encode_s);
  r.points_analysed = response->points_analysed();
  for (const grasp::v1::DirectionResult& d : response->directions()) {
    r.graspable.push_back(d.graspable_point_count());
  }
  return Status::Ok();
}

}  // namespace clawplan::service
