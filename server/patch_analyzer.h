// PatchAnalyzer: one AnalyzeRequest to one AnalyzeResponse, the work both
// Analyze and each patch of StreamAnalyze do:
//   1. admission: a worker slot (AdmissionControl), else RESOURCE_EXHAUSTED
//      at once, or a wait in the queue; the steps below then run on the
//      admission's ComputePool (the calling handler thread waits), whose
//      idle threads the analysis's parallel loops borrow;
//   2. api::DecodeAnalyzeRequest with the server's point limit;
//   3. RunAnalysis, polling the call's CallCancellation between chunks;
//   4. with a claw-pose plan asked for (AnalyzeRequest.plan, or PlanGrasp):
//      the pose planner on the analysed patch (after wall frame, crop,
//      resample), polling the same CallCancellation. The analysis's contacts
//      are reused (PlanClawPosesWithContacts) when they are the planner's:
//      discriminator.hook_radius_m == claw.hook_tip_radius_m, boundary
//      contacts excluded, no footprint; otherwise the planner finds its own;
//   3a. a large cloud (more than AnalyzerSettings::tile_points) has its
//      contacts found in exact tiles spread over the request's threads; a
//      request that is itself a tile (AnalyzeRequest.tile) gets its owned
//      contacts in AnalyzeResponse.tile_contacts;
//   5. api::EncodeAnalyzeResponse (and api::EncodePosePlan), with
//      timings.queue_s / decode_s / encode_s filled in (seconds).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "api/plan_codec.h"
#include "api/request_codec.h"
#include "clawplan/status.h"
#include "grasp/v1/grasp.pb.h"
#include "server/admission_control.h"
#include "server/call_cancellation.h"
#include "server/call_log.h"

namespace clawplan::service {

struct AnalyzerSettings {
  std::size_t max_points = api::RequestLimits{}.max_points;  // as received and after resampling
  int threads_per_request = 0;  // most threads one analysis uses, 0 = all
  // A cloud of more points than this is discriminated in exact tiles of
  // about this many points (FindContactsTiled): same answer, peak memory of
  // a few tiles instead of the whole cloud. On the compute pool the tiles
  // run one after another, each on the threads the pool lends; without one
  // (tests), threads_per_request tiles at once, each on one thread. 0: never
  // tile.
  std::size_t tile_points = 250'000;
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
  // With request.plan set, also plans claw poses into response.poses,
  // no_pose_reason and plan_summary (no feasible pose is OK, with the
  // reason); INVALID_ARGUMENT names "plan.*" / "claw.*" fields.
  Status Analyze(const grasp::v1::AnalyzeRequest& request, CallCancellation& cancel,
                 grasp::v1::AnalyzeResponse* response, CallRecord* record);

  // PlanGrasp: the steps above for request.analysis, with request.claw and
  // request.search. Errors as Analyze; those of the analysis name its fields
  // with "analysis." in front ("analysis.cloud: ..."), and request.analysis
  // must not carry its own plan / claw (INVALID_ARGUMENT "analysis.plan").
  // `record` also gets "poses=N feasible=M contacts_reused=yes|no plan_s=S"
  // in record->extra (so does Analyze's with a plan).
  Status PlanGrasp(const grasp::v1::PlanGraspRequest& request, CallCancellation& cancel,
                   grasp::v1::PlanGraspResponse* response, CallRecord* record);

 private:
  // Where a plan's answer goes (all null: no plan).
  struct PlanOutput {
    google::protobuf::RepeatedPtrField<grasp::v1::ClawPose>* poses = nullptr;
    std::string* reason = nullptr;
    grasp::v1::PlanSummary* summary = nullptr;
  };
  using PlanDecoder = std::function<Result<std::optional<api::PlanJob>>()>;

  // The shared steps: `analysis_prefix` is put before the analysis's
  // decoding errors; `decode_plan` gives the plan to run (nullopt: none).
  Status Run(const grasp::v1::AnalyzeRequest& request, const std::string& analysis_prefix,
             const PlanDecoder& decode_plan, CallCancellation& cancel,
             grasp::v1::AnalyzeResponse* response, const PlanOutput& plan_out, CallRecord* record);
  // Steps 2-5, once admitted (on a compute pool thread when there is one).
  Status RunAdmitted(const grasp::v1::AnalyzeRequest& request, const std::string& analysis_prefix,
                     const PlanDecoder& decode_plan, CallCancellation& cancel,
                     grasp::v1::AnalyzeResponse* response, const PlanOutput& plan_out,
                     CallRecord& r);

  const AnalyzerSettings settings_;
  AdmissionControl* const admission_;
};

}  // namespace clawplan::service
