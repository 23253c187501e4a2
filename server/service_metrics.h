// ServiceMetrics: what grasp_server counts about its calls, as Prometheus
// metrics (served in the text format by MetricsEndpoint, at /metrics on
// --metrics-listen). Units are seconds and points; every name starts with
// clawplan_:
//
//   clawplan_build_info{version}             gauge, always 1
//   clawplan_requests_total{method,code}     counter: answers, by gRPC code
//   clawplan_refusals_total{reason}          counter: answers refused as
//                                            busy, shutdown, limit or auth
//   clawplan_request_duration_seconds{method}  histogram: a call's total time
//   clawplan_stage_duration_seconds{stage}   histogram: queue, decode,
//                                            analysis, encode, and the
//                                            analysis's own stages
//   clawplan_points_received_total           counter: points in requests
//   clawplan_points_analysed_total           counter: points analysed (OK)
//   clawplan_analyses_in_flight              gauge: analyses running
//   clawplan_requests_queued                 gauge: requests waiting
//   clawplan_workers, clawplan_queue_capacity  gauges: the configured bounds
//
// The unit counted is one CallRecord (call_log.h), the same unit as one
// log line: a unary call (method Analyze, PlanGrasp, GetServerInfo), one
// patch of a stream (method StreamAnalyzePatch), and a whole stream when it
// ends (method StreamAnalyze). Calls gRPC answers without the service (an
// unknown method, a message over the receive limit) are not counted, nor
// are the health and reflection services.
//
// Refusal reasons follow the wire codes of status_codec.h: busy =
// RESOURCE_EXHAUSTED (workers and queue full), shutdown = UNAVAILABLE (the
// server is stopping), limit = FAILED_PRECONDITION (over max_points, the
// resample grid or the pose count), auth = UNAUTHENTICATED. Every reason,
// every method's OK count and every method's and stage's histogram are
// exported from the start, at 0 (other codes appear with their first use).
//
// Stage histograms observe a stage only when the call reached it (its
// recorded time > 0): a busy refusal has no queue wait, a request refused
// while decoding has no analysis. queue, decode, analysis (planning
// included) and encode come from the CallRecord; wall_frame, crop,
// resample, neighbours, triangles, discriminate, roughness and plan from
// the answer (CallRecord::answer_stages, OK answers only).
//
// No label takes a client's value (no peer, no frame id), so the number of
// series stays bounded. Thread-safe.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <grpcpp/support/status.h>

#include "server/call_log.h"

namespace prometheus {
class Collectable;
}  // namespace prometheus

namespace clawplan::service {

// The work a server holds at one moment, read at every scrape.
struct WorkLoad {
  int running = 0;          // analyses holding a worker
  int waiting = 0;          // requests queued for one
  int workers = 0;          // the most that run at once
  int queue_capacity = 0;   // the most that wait
  int compute_threads = 0;  // the compute-thread budget (--compute-threads)
  int threads_lent = 0;     // pool threads lent to analyses' parallel loops now
};
using WorkLoadProbe = std::function<WorkLoad()>;

class ServiceMetrics {
 public:
  // `load` is called at every scrape, from the scraping thread, as long as
  // the metrics are served (it must stay callable that long); empty: the
  // four load gauges read 0. `version` labels clawplan_build_info.
  ServiceMetrics(const std::string& version, WorkLoadProbe load);
  ~ServiceMetrics();
  ServiceMetrics(const ServiceMetrics&) = delete;
  ServiceMetrics& operator=(const ServiceMetrics&) = delete;

  // Counts one finished call, patch or stream (see above).
  void Record(const CallRecord& record);

  // Every metric in the Prometheus text exposition format (0.0.4): what
  // /metrics serves, but for the endpoint's own exposer_* metrics.
  std::string Text() const;

  // What MetricsEndpoint serves: the same families as Text(), collected
  // at each scrape.
  std::shared_ptr<prometheus::Collectable> collectable() const;

  // The method label of `record`: its method, or "StreamAnalyzePatch" for
  // a stream's patch (a record with a sequence id).
  static std::string MethodLabel(const CallRecord& record);
  // "busy", "shutdown", "limit", "auth", or nullptr when an answer with
  // `code` is not a refusal.
  static const char* RefusalReason(grpc::StatusCode code);

 private:
  class Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace clawplan::service
