#include "server/service_metrics.h"

#include <prometheus/collectable.h>
#include <prometheus/counter.h>
#include <prometheus/family.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/metric_family.h>
#include <prometheus/registry.h>
#include <prometheus/text_serializer.h>

#include <map>
#include <mutex>
#include <utility>
#include <vector>

namespace clawplan::service {
namespace {

// Bucket upper bounds of every duration histogram, seconds: from a refusal
// or a GetServerInfo (~0.1 ms) to the largest analyses (minutes).
const prometheus::Histogram::BucketBoundaries& DurationBuckets() {
  static const prometheus::Histogram::BucketBoundaries kBuckets = {
      0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1,
      0.25,   0.5,     1,      2.5,   5,      10,    30,   60,    120};
  return kBuckets;
}

// The label values exported from the start, so that rate() and increase()
// see a series from 0 rather than appearing with the first event.
constexpr const char* kMethods[] = {"Analyze", "PlanGrasp", "StreamAnalyzePatch", "StreamAnalyze",
                                    "GetServerInfo"};
constexpr const char* kReasons[] = {"busy", "shutdown", "limit", "auth"};
constexpr const char* kStages[] = {"queue",      "decode",       "analysis",  "encode",
                                   "wall_frame", "crop",         "resample",  "neighbours",
                                   "triangles",  "discriminate", "roughness", "plan"};

prometheus::MetricFamily GaugeFamily(const std::string& name, const std::string& help,
                                     double value) {
  prometheus::MetricFamily family;
  family.name = name;
  family.help = help;
  family.type = prometheus::MetricType::Gauge;
  family.metric.emplace_back();
  family.metric.back().gauge.value = value;
  return family;
}

}  // namespace

class ServiceMetrics::Impl : public prometheus::Collectable {
 public:
  Impl(const std::string& version, WorkLoadProbe load)
      : load_(std::move(load)),
        registry_(std::make_shared<prometheus::Registry>()),
        requests_(prometheus::BuildCounter()
                      .Name("clawplan_requests_total")
                      .Help("Answers sent, by method and gRPC status code (one per unary call, "
                            "per StreamAnalyze patch and per stream at its end).")
                      .Register(*registry_)),
        refusals_(prometheus::BuildCounter()
                      .Name("clawplan_refusals_total")
                      .Help("Answers refused: busy (RESOURCE_EXHAUSTED), shutdown (UNAVAILABLE), "
                            "limit (FAILED_PRECONDITION), auth (UNAUTHENTICATED).")
                      .Register(*registry_)),
        durations_(prometheus::BuildHistogram()
                       .Name("clawplan_request_duration_seconds")
                       .Help("Total time of a call, a patch or a stream, seconds, from its "
                             "arrival at the service to its answer.")
                       .Register(*registry_)),
        stages_(prometheus::BuildHistogram()
                    .Name("clawplan_stage_duration_seconds")
                    .Help("Time of one stage of a request, seconds, when the request reached "
                          "it: queue (waiting for a worker), decode, analysis (planning "
                          "included), encode, and the analysis's own stages of OK answers.")
                    .Register(*registry_)),
        points_received_(prometheus::BuildCounter()
                             .Name("clawplan_points_received_total")
                             .Help("Points in the clouds of the requests received, as sent.")
                             .Register(*registry_)
                             .Add({})),
        points_analysed_(prometheus::BuildCounter()
                             .Name("clawplan_points_analysed_total")
                             .Help("Points analysed by OK answers (after resampling).")
                             .Register(*registry_)
                             .Add({})) {
    prometheus::BuildGauge()
        .Name("clawplan_build_info")
        .Help("Always 1; the version label is grasp_server's.")
        .Register(*registry_)
        .Add({{"version", version}})
        .Set(1);
    for (const char* reason : kReasons)
      refusal_by_reason_[reason] = &refusals_.Add({{"reason", reason}});
    for (const char* method : kMethods) {
      Requests(method, "OK");
      Duration(method);
    }
    for (const char* stage : kStages) Stage(stage);
  }

  void Record(const CallRecord& record) {
    const std::string method = MethodLabel(record);
    const grpc::StatusCode code = record.status.error_code();
    Requests(method, GrpcCodeName(code)).Increment();
    if (const char* reason = RefusalReason(code)) refusal_by_reason_.at(reason)->Increment();
    Duration(method).Observe(record.total_s);
    if (record.has_request) {
      const std::pair<const char*, double> edge[] = {{"queue", record.queue_s},
                                                     {"decode", record.decode_s},
                                                     {"analysis", record.analysis_s},
                                                     {"encode", record.encode_s}};
      for (const auto& [stage, seconds] : edge) {
        if (seconds > 0) Stage(stage).Observe(seconds);
      }
      points_received_.Increment(static_cast<double>(record.points));
    }
    for (const auto& [stage, seconds] : record.answer_stages) {
      if (seconds > 0) Stage(stage).Observe(seconds);
    }
    points_analysed_.Increment(static_cast<double>(record.points_analysed));
  }

  std::vector<prometheus::MetricFamily> Collect() const override {
    std::vector<prometheus::MetricFamily> families = registry_->Collect();
    const WorkLoad load = load_ ? load_() : WorkLoad{};
    families.push_back(
        GaugeFamily("clawplan_analyses_in_flight", "Analyses holding a worker now.", load.running));
    families.push_back(GaugeFamily("clawplan_requests_queued", "Requests waiting for a worker now.",
                                   load.waiting));
    families.push_back(GaugeFamily("clawplan_workers", "Analyses that may run at once (--workers).",
                                   load.workers));
    families.push_back(GaugeFamily("clawplan_queue_capacity",
                                   "Requests that may wait for a worker (--queue).",
                                   load.queue_capacity));
    families.push_back(GaugeFamily("clawplan_compute_threads",
                                   "Compute threads the server runs at most (--compute-threads).",
                                   load.compute_threads));
    families.push_back(GaugeFamily("clawplan_compute_threads_lent",
                                   "Compute threads lent to the analyses' parallel loops now.",
                                   load.threads_lent));
    return families;
  }

 private:
  prometheus::Counter& Requests(const std::string& method, const std::string& code) {
    std::lock_guard<std::mutex> lock(mu_);
    prometheus::Counter*& counter = request_series_[{method, code}];
    if (counter == nullptr) counter = &requests_.Add({{"method", method}, {"code", code}});
    return *counter;
  }
  prometheus::Histogram& Duration(const std::string& method) {
    std::lock_guard<std::mutex> lock(mu_);
    prometheus::Histogram*& h = duration_series_[method];
    if (h == nullptr) h = &durations_.Add({{"method", method}}, DurationBuckets());
    return *h;
  }
  prometheus::Histogram& Stage(const std::string& stage) {
    std::lock_guard<std::mutex> lock(mu_);
    prometheus::Histogram*& h = stage_series_[stage];
    if (h == nullptr) h = &stages_.Add({{"stage", stage}}, DurationBuckets());
    return *h;
  }

  const WorkLoadProbe load_;
  const std::shared_ptr<prometheus::Registry> registry_;
  prometheus::Family<prometheus::Counter>& requests_;
  prometheus::Family<prometheus::Counter>& refusals_;
  prometheus::Family<prometheus::Histogram>& durations_;
  prometheus::Family<prometheus::Histogram>& stages_;
  prometheus::Counter& points_received_;
  prometheus::Counter& points_analysed_;

  // The series made so far (the families own them); Family::Add would
  // find them too, but builds a throwaway metric on every call.
  std::mutex mu_;
  std::map<std::pair<std::string, std::string>, prometheus::Counter*> request_series_;
  std::map<std::string, prometheus::Histogram*> duration_series_;
  std::map<std::string, prometheus::Histogram*> stage_series_;
  std::map<std::string, prometheus::Counter*> refusal_by_reason_;  // fixed after construction
};

ServiceMetrics::ServiceMetrics(const std::string& version, WorkLoadProbe load)
    : impl_(std::make_shared<Impl>(version, std::move(load))) {}

ServiceMetrics::~ServiceMetrics() = default;

void ServiceMetrics::Record(const CallRecord& record) { impl_->Record(record); }

std::string ServiceMetrics::Text() const {
  return prometheus::TextSerializer().Serialize(impl_->Collect());
}

std::shared_ptr<prometheus::Collectable> ServiceMetrics::collectable() const { return impl_; }

std::string ServiceMetrics::MethodLabel(const CallRecord& record) {
  return record.sequence_id ? record.method + "Patch" : record.method;
}

const char* ServiceMetrics::RefusalReason(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
      return "busy";
    case grpc::StatusCode::UNAVAILABLE:
      return "shutdown";
    case grpc::StatusCode::FAILED_PRECONDITION:
      return "limit";
    case grpc::StatusCode::UNAUTHENTICATED:
      return "auth";
    default:
      return nullptr;
  }
}

}  // namespace clawplan::service
