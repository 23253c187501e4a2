// CallRecord: what the server logs about one request, as one structured
// line (key=value pairs, stable keys, so a log shipper can parse it):
//
//   rpc=Analyze peer=ipv4:127.0.0.1:40404 points=10000 precision=f64
//   analysed=10000 hook_radius_m=1e-05 theta_min_deg=40 directions=1
//   boundary=excluded wall_frame=no resample_m=none status=OK
//   queue_s=0.000012 decode_s=0.000331 analysis_s=0.051200
//   encode_s=0.000140 total_s=0.051900 graspable=[123]
//
// StreamAnalyze logs one line per patch (with seq=ID) and one for the end
// of the stream. A status message, when present, comes last, quoted; so
// does frame="..." (cloud.frame.frame_id) when the client set one. Both are
// escaped and cut to kMaxQuotedBytes (log_line.h). With --log-format json
// the same keys are the members of one JSON object per line.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <grpcpp/support/status.h>

#include "grasp/v1/grasp.pb.h"
#include "server/log_line.h"

namespace clawplan::service {

struct CallRecord {
  std::string method;  // "Analyze", "StreamAnalyze", "GetServerInfo"
  std::string peer;
  std::optional<std::uint64_t> sequence_id;  // StreamAnalyze patches

  // From the request as received (defaults filled in for the log only).
  bool has_request = false;
  std::uint64_t points = 0;
  std::string precision;  // "f32", "f64" or "" (no points)
  std::string frame_id;   // cloud.frame.frame_id (the proto promises to echo it)
  double hook_radius_m = 0;
  double theta_min_deg = 0;
  int directions = 0;
  bool include_boundary = false;
  bool wall_frame = false;
  double resample_m = 0;  // 0: not resampled

  std::uint64_t points_analysed = 0;
  std::vector<std::uint64_t> graspable;  // per direction

  grpc::Status status;  // as sent to the client (after api::ToGrpcStatus)
  double queue_s = 0, decode_s = 0, analysis_s = 0, encode_s = 0, total_s = 0;

  // Extra key/value pairs the server chose, e.g. patches=5 failed=1 for a
  // stream's end (written as plain values, after the timings).
  std::vector<std::pair<std::string, std::string>> extra;

  // The answer's own stage times in seconds, for the metrics only (the log
  // line keeps analysis_s): ("wall_frame", s), ("crop", s), ("resample",
  // s), ("neighbours", s), ("triangles", s), ("discriminate", s),
  // ("roughness", s), ("plan", s), in that order, each only when the stage
  // ran (its time > 0). Empty unless DescribeAnswer was called (OK answers).
  std::vector<std::pair<std::string, double>> answer_stages;

  // Fills the request fields from `request`.
  void DescribeRequest(const grasp::v1::AnalyzeRequest& request);
  // Fills answer_stages from `response.timings` and, when a plan was made,
  // `plan->total_s` (nullptr: no plan).
  void DescribeAnswer(const grasp::v1::AnalyzeResponse& response,
                      const grasp::v1::PlanSummary* plan);
};

// The record as a log line (log_line.h: the client's strings, frame_id
// and any message quoting them, escaped and bounded), and as key=value text
// without a trailing newline.
LogLine CallRecordLine(const CallRecord& record);
std::string FormatCallRecord(const CallRecord& record);

// "OK", "INVALID_ARGUMENT", ... ("UNKNOWN_CODE" for a value gRPC does not define).
const char* GrpcCodeName(grpc::StatusCode code);

// Logs the line through spdlog: info for OK and client errors, warn for
// INTERNAL / UNKNOWN / UNAVAILABLE / DATA_LOSS.
void LogCallRecord(const CallRecord& record);

}  // namespace clawplan::service
