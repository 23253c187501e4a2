// PatchAnalyzer: one AnalyzeRequest to one AnalyzeResponse, the work both
// Analyze and each patch of StreamAnalyze do:
//   1. admission: a worker slot (AdmissionControl), else RESOURCE_EXHAUSTED
//      at once, or a wait in the queue;
//   2. api::DecodeAnalyzeRequest with the server's point limit;
//   3. RunAnalysis, polling the call's CallCancellation between chunks;
//   4. api::EncodeAnalyzeResponse, with timings.queue_s / decode_s /
//      encode_s filled in (seconds).
#pragma once

#include <cstddef>

#include "core/status.h"
#include "grasp/v1/grasp.pb.h"
#include "service/admission_control.h"
#include "service/call_cancellation.h"
#include "service/call_log.h"

namespace clawplan::service {

struct AnalyzerSettings {
  std::size_t max_points = 5'000'000;  // as received and after resampling
  int threads_per_request = 0;         // discriminator threads, 0 = all cores
};

class PatchAnalyzer {
 public:
  // `admission` must outlive the analyzer.
  PatchAnalyzer(AnalyzerSettings settings, AdmissionControl* admission)
      : settings_(settings), admission_(admission) {}

  // Runs the steps above. On OK `response` holds the answer. Errors, as
  // core statuses (the caller maps them to gRPC once):
  //   RESOURCE_EXHAUSTED  no worker and the queue full; more points than
  //                       max_points (received or after resampling)
  //   INVALID_ARGUMENT    from DecodeAnalyzeRequest / RunAnalysis, naming
  //                       the field
  //   DEADLINE_EXCEEDED   the call's deadline passed while waiting or
  //                       analysing; CANCELLED the client cancelled;
  //                       UNAVAILABLE the server is being stopped
  // `record` (optional; its method and peer set by the caller) receives
  // the request description, counts and timings for the log; its status is
  // left to the caller. Logs "admitted rpc=... peer=..." at debug level
  // when a worker slot is obtained.
  Status Analyze(const grasp::v1::AnalyzeRequest& request, CallCancellation& cancel,
                 grasp::v1::AnalyzeResponse* response, CallRecord* record);

 private:
  const AnalyzerSettings settings_;
  AdmissionControl* const admission_;
};

}  // namespace clawplan::service
