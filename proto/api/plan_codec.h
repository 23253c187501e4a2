// Claw-pose planning on the wire (grasp.v1.ClawModel, PoseSearch, ClawPose,
// PlanGraspRequest) <-> the core's ClawModel, PosePlannerOptions and
// PosePlan (core/claw/pose_planner.h).
//
// The server decodes with it (PlanGrasp and the plan option of Analyze /
// StreamAnalyze), the client library encodes with it, so that a claw and a
// search built in C++ mean on the server exactly what they mean in-process.
//
// Units on the wire are those of the field names (metres, newtons,
// kilograms, degrees); the core works in radians. Centres, rest positions
// and catch points are absolute on the wire (the analysed cloud's origin
// added) and relative to that origin in the core.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "clawplan/claw/claw_model.h"
#include "clawplan/claw/pose_planner.h"
#include "clawplan/status.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::api {

// A decoded claw and search, ready for PlanClawPoses once the patch is
// analysed (RelativeTo gives the options for the analysed patch's origin).
struct PlanJob {
  ClawModel claw;
  PosePlannerOptions options;  // position_range unset; see centre_range
  // PoseSearch.centre_range, absolute wall-frame metres.
  std::optional<PositionRange> centre_range;

  // `options` with centre_range made relative to `origin` (x, y used).
  PosePlannerOptions RelativeTo(const Eigen::Vector3d& origin) const;
};

// Validates and converts. Unset fields take the core's defaults (ClawModel(),
// PosePlannerOptions()). Errors are INVALID_ARGUMENT naming the field with
// the given prefix, e.g. "claw.stroke_m must be finite and > 0 (got 0)",
// "claw.lower.hook_count must be in [1, 10000] (got 0)",
// "search.top_k must be >= 1 (got 0)".
Result<ClawModel> DecodeClawModel(const grasp::v1::ClawModel& claw,
                                  const std::string& field = "claw");
Result<PlanJob> DecodePlanJob(const grasp::v1::ClawModel& claw, const grasp::v1::PoseSearch& search,
                              const std::string& claw_field = "claw",
                              const std::string& search_field = "search");

// The plan option of an AnalyzeRequest: nullopt when request.plan is unset
// (INVALID_ARGUMENT when request.claw is set without it); errors name
// "plan.*" / "claw.*".
Result<std::optional<PlanJob>> DecodeAnalyzePlanOption(const grasp::v1::AnalyzeRequest& request);

// The wire forms of the core's claw and options, every field set (the
// inverse of the decoders above, up to rad/deg rounding; RadToDegRoundTrip
// keeps exact degrees exact). The planner options' num_threads, max_poses,
// should_stop and discriminator_tolerance are not on the wire (the server
// uses its own settings and the analysis's tolerance).
grasp::v1::ClawModel EncodeClawModel(const ClawModel& claw);
grasp::v1::PoseSearch EncodePoseSearch(const PosePlannerOptions& options);

// The wire form of a hook's answer source.
grasp::v1::CatchSource EncodeCatchSource(CatchSource source);

// `plan` (computed on points relative to `origin`) into `poses`, `reason`
// and `summary` (each may be null). `contacts_reused` goes into the summary.
// `received_index` is the analysis's AnalysisReport::received_index: the
// triangles of CATCH_SOURCE_SCAN hooks are mapped through it (empty: as
// they are), so they number the points as the client sent them.
void EncodePosePlan(const PosePlan& plan, const Eigen::Vector3d& origin, bool contacts_reused,
                    google::protobuf::RepeatedPtrField<grasp::v1::ClawPose>* poses,
                    std::string* reason, grasp::v1::PlanSummary* summary,
                    const std::vector<std::uint32_t>& received_index = {});

// The inverse of EncodePosePlan, for clients: the plan relative to
// summary.origin_m (the analysed cloud's origin), as the planner returned
// it in-process, up to rounding of the absolute coordinates and of
// degrees. DATA_LOSS for a pose without four secondary claws or a
// non-finite origin.
Result<PosePlan> DecodePosePlan(const google::protobuf::RepeatedPtrField<grasp::v1::ClawPose>& poses,
                                const std::string& reason, const grasp::v1::PlanSummary& summary);

}  // namespace clawplan::api
