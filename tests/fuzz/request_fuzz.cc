#include "request_fuzz.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "api/plan_codec.h"
#include "api/request_codec.h"
#include "api/response_codec.h"
#include "clawplan/claw/pose_planner.h"
#include "clawplan/pipeline/analysis.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::fuzz {
namespace {

// Points per request, as received and after resampling (the server's
// --max-points, here small: the discriminator is superlinear in it).
constexpr std::size_t kMaxPoints = 2000;
// Unordered point pairs within 2r the discriminator may meet. A small cloud
// with a huge hook radius (every point a neighbour of every other) costs
// O(n^3) triangle tests: such inputs are skipped after decoding, they find
// nothing new and would trip libFuzzer's timeout.
constexpr std::size_t kMaxNeighbourPairs = 40'000;
// Poses x hooks the planner may sweep (the server's max_poses is 20 M; a
// small position_step_m or a 10,000-hook claw makes a small input slow).
// Beyond it the planner answers RESOURCE_EXHAUSTED, which is exercised too.
constexpr std::size_t kMaxHookSweeps = 100'000;
// Coverage grid cells of the planner (its own cap is 2^24, ~200 MB and a
// second per input): a tiny coverage_cell_m is clamped to reach at most
// this many cells over the analysed patch.
constexpr double kMaxCoverageCells = 1 << 16;

// CLAWPLAN_FUZZ_VERBOSE=1: one line per stage on stderr (to check what a
// seed reaches: build-fuzz/tests/fuzz/TARGET -runs=0 corpus/TARGET).
bool Verbose() {
  static const bool verbose = std::getenv("CLAWPLAN_FUZZ_VERBOSE") != nullptr;
  return verbose;
}

void Note(const char* stage, const std::string& what) {
  if (Verbose()) std::fprintf(stderr, "[fuzz] %s: %s\n", stage, what.c_str());
}

[[noreturn]] void Violated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz invariant violated: %s: %s\n", what, detail.c_str());
  std::abort();
}

// Pairs of points closer than `distance`, counting up to `budget` + 1.
std::size_t CountPairsWithin(const std::vector<Eigen::Vector3d>& points, double distance,
                             std::size_t budget) {
  if (!(distance > 0)) return 0;
  const double d2 = distance * distance;
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      if ((points[i] - points[j]).squaredNorm() <= d2 && ++pairs > budget) return pairs;
    }
  }
  return pairs;
}

// Whether the discriminator's work on `job` stays within the pair budget.
// Without resampling the pairs are counted (the wall frame is a rotation
// and the crop only removes points, neither adds pairs); with resampling
// they are estimated from the grid spacing: at most kMaxPoints grid points,
// each with about pi (2r/s + 1)^2 neighbours.
bool AnalysisWithinBudget(const api::AnalysisJob& job) {
  const double r = job.options.discriminator.hook_radius_m;
  if (!job.options.resample) {
    return CountPairsWithin(job.patch.points, 2 * r, kMaxNeighbourPairs) <= kMaxNeighbourPairs;
  }
  const double s = job.options.resample->spacing_m;
  Eigen::Vector3d lo = job.patch.points.front(), hi = lo;
  for (const Eigen::Vector3d& p : job.patch.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).norm() / s + 1;
  const double grid = std::min(static_cast<double>(kMaxPoints), extent * extent);
  const double per_point = std::min(grid, 3.15 * std::pow(2 * r / s + 1, 2));
  return grid * per_point / 2 <= static_cast<double>(kMaxNeighbourPairs);
}

std::size_t TotalHooks(const ClawModel& claw) {
  std::size_t hooks = 0;
  for (const SecondaryClawModel& c : claw.claws) hooks += static_cast<std::size_t>(c.hook_count);
  return std::max<std::size_t>(hooks, 1);
}

// The clamps above on the planner options the server would use.
void ClampPlannerOptions(const std::vector<Eigen::Vector3d>& points, const ClawModel& claw,
                         PosePlannerOptions& po) {
  po.max_poses = std::max<std::size_t>(1, kMaxHookSweeps / TotalHooks(claw));
  if (po.coverage_cell_m > 0 && !points.empty()) {
    double x0 = points[0].x(), x1 = x0, y0 = points[0].y(), y1 = y0;
    for (const Eigen::Vector3d& p : points) {
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
    const double side = std::max(x1 - x0, y1 - y0);
    if (std::isfinite(side)) {
      po.coverage_cell_m = std::max(po.coverage_cell_m, side / std::sqrt(kMaxCoverageCells));
    }
  }
}

void CheckDecodeError(const Status& status, const char* stage) {
  const StatusCode c = status.code();
  if (c != StatusCode::kInvalidArgument && c != StatusCode::kResourceExhausted) {
    Violated(stage, "unexpected code: " + status.message());
  }
  if (status.message().empty()) Violated(stage, "error without a message");
}

// PatchAnalyzer::Run without admission, cancellation and timings.
// `decode_plan` returns the plan job (nullopt: no planning) or an error.
template <typename PlanDecoder>
void RunRequest(const grasp::v1::AnalyzeRequest& request, const PlanDecoder& decode_plan,
                bool planning, grasp::v1::AnalyzeResponse* response,
                google::protobuf::RepeatedPtrField<grasp::v1::ClawPose>* poses, std::string* reason,
                grasp::v1::PlanSummary* summary) {
  api::RequestLimits limits;
  limits.max_points = kMaxPoints;
  Result<api::AnalysisJob> job = api::DecodeAnalyzeRequest(request, limits);
  if (!job.ok()) {
    Note("decode", job.status().message());
    CheckDecodeError(job.status(), "DecodeAnalyzeRequest");
    return;
  }
  if (job->patch.size() < 3 || job->patch.size() > kMaxPoints) {
    Violated("DecodeAnalyzeRequest", "accepted " + std::to_string(job->patch.size()) + " points");
  }
  std::optional<api::PlanJob> plan_job;
  if (planning) {
    Result<std::optional<api::PlanJob>> decoded = decode_plan();
    if (!decoded.ok()) {
      Note("plan decode", decoded.status().message());
      CheckDecodeError(decoded.status(), "plan decoding");
      return;
    }
    plan_job = std::move(decoded).value();
  }
  if (!AnalysisWithinBudget(*job)) {
    Note("skipped", "over the neighbour-pair budget");
    return;
  }

  AnalysisOptions& options = job->options;
  options.discriminator.num_threads = 1;  // the server's --threads-per-request
  Result<AnalysisReport> report = RunAnalysis(std::move(job->patch), options);
  if (!report.ok()) {
    Note("analysis", report.status().message());
    const StatusCode c = report.status().code();
    if (c == StatusCode::kInternal || c == StatusCode::kOk) {
      Violated("RunAnalysis", report.status().message());
    }
    return;
  }

  std::optional<PosePlan> plan;
  bool contacts_reused = false;
  if (plan_job) {
    const PointPatch& patch = report->analysed;
    PosePlannerOptions po = plan_job->RelativeTo(patch.origin);
    po.num_threads = 1;
    po.discriminator_tolerance = options.discriminator.tolerance;
    const DiscriminatorOptions& d = options.discriminator;
    contacts_reused =
        d.hook_radius_m == plan_job->claw.hook_tip_radius_m && !d.include_boundary && !d.footprint;
    ClampPlannerOptions(patch.points, plan_job->claw, po);
    // Fresh contacts at the claw's radius: the same pair budget.
    if (!contacts_reused && CountPairsWithin(patch.points, 2 * plan_job->claw.hook_tip_radius_m,
                                             kMaxNeighbourPairs) > kMaxNeighbourPairs) {
      Note("planning skipped", "over the neighbour-pair budget");
      plan_job.reset();
    } else {
      Result<PosePlan> planned =
          contacts_reused ? PlanClawPosesWithContacts(patch.points, report->discrimination.contacts,
                                                      plan_job->claw, po)
                          : PlanClawPoses(patch.points, plan_job->claw, po);
      if (!planned.ok()) {
        Note("plan", planned.status().message());
        const StatusCode c = planned.status().code();
        if (c == StatusCode::kInternal || c == StatusCode::kOk) {
          Violated("PlanClawPoses", planned.status().message());
        }
        return;
      }
      plan = std::move(planned).value();
      Note("plan", std::to_string(plan->poses.size()) + " poses, " +
                       std::to_string(plan->summary.feasible_poses) + " feasible");
    }
  }

  Note("analysis", std::to_string(report->analysed.size()) + " points, " +
                       std::to_string(report->discrimination.contacts.contacts.size()) +
                       " contacts");
  api::EncodeAnalyzeResponse(*report, options, job->detail, response);
  if (plan) {
    api::EncodePosePlan(*plan, report->analysed.origin, contacts_reused, poses, reason, summary,
                        report->received_index);
  }
  // The answer must serialize (and reparse) like any gRPC reply.
  std::string wire;
  if (!response->SerializeToString(&wire)) Violated("AnalyzeResponse", "does not serialize");
  grasp::v1::AnalyzeResponse back;
  if (!back.ParseFromString(wire)) Violated("AnalyzeResponse", "does not reparse");
}

}  // namespace

int FuzzAnalyzeRequest(const std::uint8_t* data, std::size_t size) {
  grasp::v1::AnalyzeRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return 0;
  grasp::v1::AnalyzeResponse response;
  const bool planning = request.has_plan() || request.has_claw();
  RunRequest(
      request, [&request] { return api::DecodeAnalyzePlanOption(request); }, planning, &response,
      response.mutable_poses(), response.mutable_no_pose_reason(), response.mutable_plan_summary());
  return 0;
}

int FuzzPlanGraspRequest(const std::uint8_t* data, std::size_t size) {
  grasp::v1::PlanGraspRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return 0;
  auto decode = [&request]() -> Result<std::optional<api::PlanJob>> {
    if (request.analysis().has_plan() || request.analysis().has_claw()) {
      return InvalidArgument("analysis.plan / analysis.claw: give them in PlanGraspRequest");
    }
    Result<api::PlanJob> job = api::DecodePlanJob(request.claw(), request.search());
    if (!job.ok()) return job.status();
    return std::optional<api::PlanJob>(std::move(job).value());
  };
  grasp::v1::PlanGraspResponse response;
  RunRequest(request.analysis(), decode, true, response.mutable_analysis(),
             response.mutable_poses(), response.mutable_no_pose_reason(),
             response.mutable_summary());
  return 0;
}

}  // namespace clawplan::fuzz
