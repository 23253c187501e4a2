#include "server/patch_analyzer.h"

#include <chrono>
#include <cstdio>
#include <thread>
#include <utility>

#include <spdlog/spdlog.h>

#include "api/request_codec.h"
#include "api/response_codec.h"
#include "api/tile_codec.h"
#include "clawplan/claw/pose_planner.h"
#include "clawplan/compute/usable_cores.h"
#include "clawplan/pipeline/analysis.h"
#include "clawplan/pipeline/fine_patches.h"
#include "clawplan/tiling/tiled_discriminator.h"

namespace clawplan::service {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Status Prefixed(const Status& status, const std::string& prefix) {
  if (status.ok() || prefix.empty()) return status;
  return Status(status.code(), prefix + status.message());
}

// A planner error that names fine patches by their field ("fine_patches[i]
// ('name')", possibly two of them: overlapping patches) with every such
// field under `prefix`, so that both read as paths in the request.
Status PrefixFinePatchFields(const Status& status, const std::string& prefix) {
  if (status.ok() || prefix.empty() || status.message().rfind("fine_patches[", 0) != 0) {
    return status;
  }
  const std::string field = "fine_patches[";
  std::string message;
  const std::string& in = status.message();
  for (std::size_t at = 0;;) {
    const std::size_t next = in.find(field, at);
    message.append(in, at, next == std::string::npos ? std::string::npos : next - at);
    if (next == std::string::npos) break;
    message += prefix + field;
    at = next + field.size();
  }
  return Status(status.code(), message);
}

}  // namespace

Status PatchAnalyzer::Analyze(const grasp::v1::AnalyzeRequest& request, CallCancellation& cancel,
                              grasp::v1::AnalyzeResponse* response, CallRecord* record) {
  PlanOutput out{response->mutable_poses(), response->mutable_no_pose_reason(),
                 response->mutable_plan_summary()};
  const bool planning = request.has_plan() || request.has_claw();
  Status status = Run(
      request, "", [&request] { return api::DecodeAnalyzePlanOption(request); }, cancel, response,
      planning ? out : PlanOutput{}, record);
  if (!planning) response->clear_plan_summary();
  return status;
}

Status PatchAnalyzer::PlanGrasp(const grasp::v1::PlanGraspRequest& request,
                                CallCancellation& cancel, grasp::v1::PlanGraspResponse* response,
                                CallRecord* record) {
  auto decode = [&request]() -> Result<std::optional<api::PlanJob>> {
    if (request.analysis().has_tile()) {
      return InvalidArgument(
          "analysis.tile: PlanGrasp needs the whole scan (tiles are for Analyze only)");
    }
    if (request.analysis().has_plan() || request.analysis().has_claw()) {
      return InvalidArgument(
          "analysis.plan / analysis.claw: give the claw and the search in "
          "PlanGraspRequest.claw and .search");
    }
    Result<api::PlanJob> job = api::DecodePlanJob(request.claw(), request.search());
    if (!job.ok()) return job.status();
    return std::optional<api::PlanJob>(std::move(job).value());
  };
  PlanOutput out{response->mutable_poses(), response->mutable_no_pose_reason(),
                 response->mutable_summary()};
  return Run(request.analysis(), "analysis.", decode, cancel, response->mutable_analysis(), out,
             record);
}

Status PatchAnalyzer::Run(const grasp::v1::AnalyzeRequest& request,
                          const std::string& analysis_prefix, const PlanDecoder& decode_plan,
                          CallCancellation& cancel, grasp::v1::AnalyzeResponse* response,
                          const PlanOutput& plan_out, CallRecord* record) {
  CallRecord scratch;
  CallRecord& r = record != nullptr ? *record : scratch;
  r.DescribeRequest(request);

  Result<AdmissionControl::Slot> slot =
      admission_->Acquire([&cancel] { return cancel.ShouldStop(); }, &r.queue_s);
  if (!slot.ok()) return cancel.Explain(slot.status());
  LogDebug(LogLine()
               .Plain("admitted", "yes")
               .Plain("rpc", r.method)
               .Plain("peer", r.peer)
               .Plain("queue_s", fmt::format("{:.6f}", r.queue_s)));
  // The work itself runs on the compute pool's threads (niced below the
  // threads that answer the network); this handler thread waits.
  Status status;
  const std::function<void()> admitted = [&] {
    status = RunAdmitted(request, analysis_prefix, decode_plan, cancel, response, plan_out, r);
  };
  if (ComputePool* pool = admission_->compute_pool()) {
    pool->Run(admitted);
  } else {
    admitted();
  }
  return status;
}

Status PatchAnalyzer::RunAdmitted(const grasp::v1::AnalyzeRequest& request,
                                  const std::string& analysis_prefix,
                                  const PlanDecoder& decode_plan, CallCancellation& cancel,
                                  grasp::v1::AnalyzeResponse* response, const PlanOutput& plan_out,
                                  CallRecord& r) {
  if (cancel.ShouldStop()) return cancel.Explain(Cancelled("stopped before decoding"));

  auto start = std::chrono::steady_clock::now();
  api::RequestLimits limits;
  limits.max_points = settings_.max_points;
  Result<api::AnalysisJob> job = api::DecodeAnalyzeRequest(request, limits);
  if (!job.ok()) {
    r.decode_s = SecondsSince(start);
    return Prefixed(job.status(), analysis_prefix);
  }
  std::optional<api::PlanJob> plan_job;
  if (plan_out.poses != nullptr) {
    Result<std::optional<api::PlanJob>> decoded = decode_plan();
    if (!decoded.ok()) {
      r.decode_s = SecondsSince(start);
      return decoded.status();
    }
    plan_job = std::move(decoded).value();
  }
  if (!job->fine_patches.empty() && !plan_job) {
    r.decode_s = SecondsSince(start);
    return Prefixed(
        InvalidArgument("fine_patches: only the planner uses fine patches (set plan, or "
                        "call PlanGrasp)"),
        analysis_prefix);
  }
  r.decode_s = SecondsSince(start);

  AnalysisOptions& options = job->options;
  options.discriminator.num_threads = settings_.threads_per_request;
  options.discriminator.compute_pool = admission_->compute_pool();
  options.discriminator.should_stop = [&cancel] { return cancel.ShouldStop(); };
  TiledStats tiled;
  // The occupancy footprint needs the whole cloud's grid: not tiled.
  if (!job->tile && settings_.tile_points > 0 && options.discriminator.occupancy_cell_m == 0) {
    TilingOptions tiling;
    tiling.target_tile_points = settings_.tile_points;
    // Without a compute pool (tests) the tiles run threads_per_request at
    // once; with one, one after another on the threads the pool lends.
    tiling.concurrent_tiles =
        settings_.threads_per_request > 0 ? settings_.threads_per_request : UsableCores();
    const std::size_t limit = settings_.tile_points;
    options.find_contacts = [tiling, limit, &tiled](PointsView points,
                                                    const DiscriminatorOptions& o) {
      return points.size() > limit ? FindContactsTiled(points, o, tiling, &tiled)
                                   : FindContacts(points, o);
    };
  }
  start = std::chrono::steady_clock::now();
  Result<AnalysisReport> report = RunAnalysis(std::move(job->patch), options);
  if (!report.ok()) {
    r.analysis_s = SecondsSince(start);
    return cancel.Explain(report.status());
  }

  std::optional<PosePlan> plan;
  bool contacts_reused = false;
  double plan_s = 0;
  if (plan_job) {
    if (cancel.ShouldStop()) return cancel.Explain(Cancelled("stopped before planning"));
    const auto plan_start = std::chrono::steady_clock::now();
    const PointPatch& patch = report->analysed;
    PosePlannerOptions po = plan_job->RelativeTo(patch.origin);
    po.num_threads = settings_.threads_per_request;
    po.compute_pool = admission_->compute_pool();
    po.discriminator_tolerance = options.discriminator.tolerance;
    po.should_stop = [&cancel] { return cancel.ShouldStop(); };
    const DiscriminatorOptions& d = options.discriminator;
    // The planner takes the bounding-box rule's contacts (it applies its
    // own footprint): reusable when the analysis found exactly those.
    contacts_reused = d.hook_radius_m == plan_job->claw.hook_tip_radius_m && !d.include_boundary &&
                      !d.footprint && d.occupancy_cell_m == 0;
    if (Status s = PlaceFinePatches(*report, job->fine_patches); !s.ok()) {
      return Prefixed(s, analysis_prefix);
    }
    const PlanningScene scene = MakePlanningScene(*report, job->fine_patches, contacts_reused);
    Result<PosePlan> planned = PlanClawPoses(scene, plan_job->claw, po);
    plan_s = SecondsSince(plan_start);
    if (!planned.ok()) {
      r.analysis_s = SecondsSince(start);
      // The planner names a bad fine patch by its field in the request.
      return cancel.Explain(PrefixFinePatchFields(planned.status(), analysis_prefix));
    }
    plan = std::move(planned).value();
  }
  r.analysis_s = SecondsSince(start);

  start = std::chrono::steady_clock::now();
  api::EncodeAnalyzeResponse(*report, options, job->detail, response);
  if (job->tile) {
    api::EncodeTileContacts(report->discrimination.contacts, response->mutable_tile_contacts());
  }
  if (plan) {
    api::EncodePosePlan(*plan, report->analysed.origin, contacts_reused, plan_out.poses,
                        plan_out.reason, plan_out.summary, report->received_index);
  }
  r.encode_s = SecondsSince(start);

  grasp::v1::Timings* t = response->mutable_timings();
  t->set_queue_s(r.queue_s);
  t->set_decode_s(r.decode_s);
  t->set_encode_s(r.encode_s);
  r.points_analysed = response->points_analysed();
  for (const grasp::v1::DirectionResult& d : response->directions()) {
    r.graspable.push_back(d.graspable_point_count());
  }
  if (plan) {
    char plan_s_text[32];
    std::snprintf(plan_s_text, sizeof plan_s_text, "%.6f", plan_s);
    r.extra.push_back({"poses", std::to_string(plan->poses.size())});
    r.extra.push_back({"feasible", std::to_string(plan->summary.feasible_poses)});
    r.extra.push_back({"contacts_reused", contacts_reused ? "yes" : "no"});
    r.extra.push_back({"fine_patches", std::to_string(plan->summary.fine_patches)});
    r.extra.push_back({"plan_s", plan_s_text});
  }
  if (job->tile) {
    r.extra.push_back({"tile", "yes"});
    r.extra.push_back(
        {"contacts", std::to_string(report->discrimination.contacts.contacts.size())});
  } else if (tiled.tiles_run > 0) {
    r.extra.push_back({"tiles", std::to_string(tiled.tiles_run)});
    r.extra.push_back({"tile_points", std::to_string(tiled.tile_points)});
  }
  return Status::Ok();
}

}  // namespace clawplan::service
