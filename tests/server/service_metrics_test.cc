// ServiceMetrics on its own: what one CallRecord moves, the refusal
// reasons, which stages are observed, the load read at scrape time, and
// counts under concurrent calls. The scraped server: metrics_endpoint_test.
#include "server/service_metrics.h"

#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "prometheus_text.h"

namespace clawplan::service {
namespace {

using test_support::Labels;
using test_support::PrometheusSamples;

PrometheusSamples Scrape(const ServiceMetrics& metrics) {
  PrometheusSamples samples(metrics.Text());
  EXPECT_TRUE(samples.ok()) << samples.error();
  return samples;
}

double Value(const PrometheusSamples& s, const std::string& name, const Labels& labels = {}) {
  const std::optional<double> v = s.Value(name, labels);
  EXPECT_TRUE(v.has_value()) << name << " with the labels given is missing";
  return v.value_or(-1);
}

CallRecord Record(const std::string& method, grpc::StatusCode code) {
  CallRecord r;
  r.method = method;
  r.status = grpc::Status(code, code == grpc::StatusCode::OK ? "" : "why");
  r.total_s = 0.003;
  return r;
}

// An answered Analyze: request read, admitted, decoded, analysed, encoded.
CallRecord AnsweredAnalyze() {
  CallRecord r = Record("Analyze", grpc::StatusCode::OK);
  r.has_request = true;
  r.points = 100;
  r.points_analysed = 90;
  r.queue_s = 0.0001;
  r.decode_s = 0.0002;
  r.analysis_s = 0.002;
  r.encode_s = 0.0003;
  r.answer_stages = {{"neighbours", 0.0005}, {"discriminate", 0.001}};
  return r;
}

TEST(ServiceMetrics, FreshMetricsExportBuildInfoZeroRefusalsAndTheLoadOfEachScrape) {
  std::atomic<int> running{3};
  ServiceMetrics metrics("9.8.7", [&running] { return WorkLoad{running.load(), 2, 4, 8, 4, 1}; });
  PrometheusSamples s = Scrape(metrics);
  EXPECT_EQ(Value(s, "clawplan_build_info", {{"version", "9.8.7"}}), 1);
  EXPECT_EQ(s.Type("clawplan_build_info"), "gauge");
  for (const char* reason : {"busy", "shutdown", "limit", "auth"}) {
    EXPECT_EQ(Value(s, "clawplan_refusals_total", {{"reason", reason}}), 0) << reason;
  }
  EXPECT_EQ(s.Sum("clawplan_requests_total"), 0);
  EXPECT_EQ(Value(s, "clawplan_requests_total", {{"method", "PlanGrasp"}, {"code", "OK"}}), 0);
  EXPECT_EQ(Value(s, "clawplan_analyses_in_flight"), 3);
  EXPECT_EQ(Value(s, "clawplan_requests_queued"), 2);
  EXPECT_EQ(Value(s, "clawplan_workers"), 4);
  EXPECT_EQ(Value(s, "clawplan_queue_capacity"), 8);
  EXPECT_EQ(Value(s, "clawplan_compute_threads"), 4);
  EXPECT_EQ(Value(s, "clawplan_compute_threads_lent"), 1);
  EXPECT_EQ(s.Type("clawplan_analyses_in_flight"), "gauge");
  EXPECT_EQ(s.Type("clawplan_requests_total"), "counter");
  EXPECT_EQ(s.Type("clawplan_request_duration_seconds"), "histogram");
  EXPECT_EQ(s.Type("clawplan_stage_duration_seconds"), "histogram");
  // Every method's duration histogram exists before its first call.
  EXPECT_EQ(Value(s, "clawplan_request_duration_seconds_count", {{"method", "PlanGrasp"}}), 0);
  EXPECT_EQ(Value(s, "clawplan_stage_duration_seconds_count", {{"stage", "roughness"}}), 0);

  running = 0;  // read again at the next scrape
  EXPECT_EQ(Value(Scrape(metrics), "clawplan_analyses_in_flight"), 0);
}

TEST(ServiceMetrics, WithoutAProbeTheLoadReadsZero) {
  ServiceMetrics metrics("1", nullptr);
  EXPECT_EQ(Value(Scrape(metrics), "clawplan_workers"), 0);
}

TEST(ServiceMetrics, OneAnsweredCallMovesItsCountersPointsAndStagesOnce) {
  ServiceMetrics metrics("1", nullptr);
  metrics.Record(AnsweredAnalyze());
  const PrometheusSamples s = Scrape(metrics);
  EXPECT_EQ(Value(s, "clawplan_requests_total", {{"method", "Analyze"}, {"code", "OK"}}), 1);
  EXPECT_EQ(s.Sum("clawplan_requests_total"), 1);
  EXPECT_EQ(s.Sum("clawplan_refusals_total"), 0);
  EXPECT_EQ(Value(s, "clawplan_points_received_total"), 100);
  EXPECT_EQ(Value(s, "clawplan_points_analysed_total"), 90);
  EXPECT_EQ(Value(s, "clawplan_request_duration_seconds_count", {{"method", "Analyze"}}), 1);
  EXPECT_DOUBLE_EQ(Value(s, "clawplan_request_duration_seconds_sum", {{"method", "Analyze"}}),
                   0.003);
  for (const char* stage :
       {"queue", "decode", "analysis", "encode", "neighbours", "discriminate"}) {
    EXPECT_EQ(Value(s, "clawplan_stage_duration_seconds_count", {{"stage", stage}}), 1) << stage;
  }
  for (const char* stage : {"wall_frame", "crop", "resample", "triangles", "roughness", "plan"}) {
    EXPECT_EQ(Value(s, "clawplan_stage_duration_seconds_count", {{"stage", stage}}), 0) << stage;
  }
  EXPECT_DOUBLE_EQ(Value(s, "clawplan_stage_duration_seconds_sum", {{"stage", "analysis"}}), 0.002);
}

TEST(ServiceMetrics, BucketsAreCumulativeAndInSeconds) {
  ServiceMetrics metrics("1", nullptr);
  metrics.Record(AnsweredAnalyze());  // total 3 ms
  const PrometheusSamples s = Scrape(metrics);
  const auto bucket = [&](const char* le) {
    return Value(s, "clawplan_request_duration_seconds_bucket",
                 {{"method", "Analyze"}, {"le", le}});
  };
  EXPECT_EQ(bucket("0.0025"), 0);
  EXPECT_EQ(bucket("0.005"), 1);
  EXPECT_EQ(bucket("120"), 1);
  EXPECT_EQ(bucket("+Inf"), 1);
}

TEST(ServiceMetrics, RefusalsByReasonFollowTheWireCodes) {
  ServiceMetrics metrics("1", nullptr);
  CallRecord busy = Record("Analyze", grpc::StatusCode::RESOURCE_EXHAUSTED);
  busy.has_request = true;  // read, then refused at admission: no queue wait
  busy.points = 50;
  metrics.Record(busy);
  metrics.Record(Record("StreamAnalyze", grpc::StatusCode::UNAVAILABLE));
  metrics.Record(Record("PlanGrasp", grpc::StatusCode::FAILED_PRECONDITION));
  metrics.Record(Record("GetServerInfo", grpc::StatusCode::UNAUTHENTICATED));
  metrics.Record(Record("Analyze", grpc::StatusCode::INVALID_ARGUMENT));  // not a refusal
  metrics.Record(Record("Analyze", grpc::StatusCode::CANCELLED));         // nor this
  const PrometheusSamples s = Scrape(metrics);
  for (const char* reason : {"busy", "shutdown", "limit", "auth"}) {
    EXPECT_EQ(Value(s, "clawplan_refusals_total", {{"reason", reason}}), 1) << reason;
  }
  EXPECT_EQ(s.Sum("clawplan_refusals_total"), 4);
  EXPECT_EQ(s.Sum("clawplan_requests_total"), 6);
  EXPECT_EQ(
      Value(s, "clawplan_requests_total", {{"method", "Analyze"}, {"code", "RESOURCE_EXHAUSTED"}}),
      1);
  EXPECT_EQ(Value(s, "clawplan_points_received_total"), 50);
  EXPECT_EQ(Value(s, "clawplan_points_analysed_total"), 0);
  EXPECT_EQ(Value(s, "clawplan_stage_duration_seconds_count", {{"stage", "queue"}}), 0);
  EXPECT_EQ(ServiceMetrics::RefusalReason(grpc::StatusCode::OK), nullptr);
  EXPECT_EQ(ServiceMetrics::RefusalReason(grpc::StatusCode::DEADLINE_EXCEEDED), nullptr);
}

TEST(ServiceMetrics, StreamPatchesAndStreamsAreSeparateMethods) {
  ServiceMetrics metrics("1", nullptr);
  CallRecord patch = AnsweredAnalyze();
  patch.method = "StreamAnalyze";
  patch.sequence_id = 42;
  EXPECT_EQ(ServiceMetrics::MethodLabel(patch), "StreamAnalyzePatch");
  metrics.Record(patch);
  metrics.Record(patch);
  metrics.Record(Record("StreamAnalyze", grpc::StatusCode::OK));  // the stream's end
  const PrometheusSamples s = Scrape(metrics);
  EXPECT_EQ(Value(s, "clawplan_requests_total", {{"method", "StreamAnalyzePatch"}, {"code", "OK"}}),
            2);
  EXPECT_EQ(Value(s, "clawplan_requests_total", {{"method", "StreamAnalyze"}, {"code", "OK"}}), 1);
  EXPECT_EQ(Value(s, "clawplan_points_analysed_total"), 180);
}

TEST(ServiceMetrics, ConcurrentRecordsAreEachCountedOnce) {
  ServiceMetrics metrics("1", nullptr);
  constexpr int kThreads = 4, kEach = 2000;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&metrics, t] {
      const CallRecord ok = AnsweredAnalyze();
      const CallRecord busy =
          Record(t % 2 == 0 ? "Analyze" : "PlanGrasp", grpc::StatusCode::RESOURCE_EXHAUSTED);
      for (int i = 0; i < kEach; ++i) metrics.Record(i % 2 == 0 ? ok : busy);
    });
  }
  std::string during;
  for (int i = 0; i < 20; ++i) during = metrics.Text();  // scrapes while recording
  for (std::thread& t : threads) t.join();
  const PrometheusSamples s = Scrape(metrics);
  EXPECT_EQ(s.Sum("clawplan_requests_total"), kThreads * kEach);
  EXPECT_EQ(Value(s, "clawplan_refusals_total", {{"reason", "busy"}}), kThreads * kEach / 2);
  EXPECT_EQ(Value(s, "clawplan_points_analysed_total"), 90.0 * kThreads * kEach / 2);
  EXPECT_EQ(Value(s, "clawplan_stage_duration_seconds_count", {{"stage", "decode"}}),
            kThreads * kEach / 2);
  EXPECT_TRUE(PrometheusSamples(during).ok());
}

TEST(CallRecordAnswer, StagesThatRanInOrderWithThePlan) {
  grasp::v1::AnalyzeResponse response;
  grasp::v1::Timings* t = response.mutable_timings();
  t->set_wall_frame_s(0.1);
  t->set_neighbours_s(0.2);
  t->set_triangles_s(0.3);
  t->set_discriminate_s(0.4);
  t->set_roughness_s(0.5);
  t->set_total_s(9);  // the analysis as a whole is CallRecord::analysis_s
  t->set_queue_s(7);  // and the edge stages are the record's own
  grasp::v1::PlanSummary plan;
  plan.set_total_s(0.6);
  CallRecord r;
  r.DescribeAnswer(response, &plan);
  const std::vector<std::pair<std::string, double>> expected = {
      {"wall_frame", 0.1},   {"neighbours", 0.2}, {"triangles", 0.3},
      {"discriminate", 0.4}, {"roughness", 0.5},  {"plan", 0.6}};
  EXPECT_EQ(r.answer_stages, expected);
  r.DescribeAnswer(response, nullptr);
  EXPECT_EQ(r.answer_stages.size(), 5u);
  EXPECT_EQ(r.answer_stages.back().first, "roughness");
}

}  // namespace
}  // namespace clawplan::service
