#include "api/plan_codec.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "clawplan/finite_points.h"
#include "clawplan/number_text.h"
#include "clawplan/units.h"

namespace clawplan::api {
namespace {

const char* const kArmNames[kSecondaryClawCount] = {"upper", "lower", "left", "right"};

bool Positive(double v) { return std::isfinite(v) && v > 0; }

const grasp::v1::ClawArm& Arm(const grasp::v1::ClawModel& c, int i) {
  switch (i) {
    case 0:
      return c.upper();
    case 1:
      return c.lower();
    case 2:
      return c.left();
    default:
      return c.right();
  }
}

grasp::v1::ClawArm* MutableArm(grasp::v1::ClawModel& c, int i) {
  switch (i) {
    case 0:
      return c.mutable_upper();
    case 1:
      return c.mutable_lower();
    case 2:
      return c.mutable_left();
    default:
      return c.mutable_right();
  }
}

Status DecodeArm(const grasp::v1::ClawArm& a, const std::string& p, SecondaryClawModel& out) {
  if (a.has_offset_m()) {
    const Eigen::Vector2d v(a.offset_m().u(), a.offset_m().v());
    if (!v.allFinite()) return InvalidArgument(p + "offset_m must be finite");
    out.arm_offset_m = v;
  }
  if (a.has_drag_direction()) {
    const Eigen::Vector2d d(a.drag_direction().u(), a.drag_direction().v());
    if (!d.allFinite() || d.squaredNorm() == 0 || !std::isfinite(d.norm())) {
      return InvalidArgument(p + "drag_direction must be finite and non-zero");
    }
    out.drag_direction = d;
  }
  if (a.has_hook_count()) {
    if (a.hook_count() < 1 || a.hook_count() > 10000) {
      return FieldOutOfRange(p + "hook_count", "in [1, 10000]", a.hook_count());
    }
    out.hook_count = a.hook_count();
  }
  if (a.has_hook_spacing_m()) {
    if (!std::isfinite(a.hook_spacing_m()) || a.hook_spacing_m() < 0) {
      return FieldOutOfRange(p + "hook_spacing_m", "finite and >= 0", a.hook_spacing_m());
    }
    out.hook_spacing_m = a.hook_spacing_m();
  }
  if (out.hook_count > 1 && !(out.hook_spacing_m > 0)) {
    return FieldOutOfRange(p + "hook_spacing_m", "> 0 when hook_count > 1", out.hook_spacing_m);
  }
  return Status::Ok();
}

Status CheckPositive(bool has, double v, const std::string& field) {
  if (has && !Positive(v)) return FieldOutOfRange(field, "finite and > 0", v);
  return Status::Ok();
}

// A range rule on an optional wire number: the field is named on failure.
Status CheckFinite(double v, const std::string& field) {
  if (!std::isfinite(v))
    return InvalidArgument(field + " must be finite (got " + NumberText(v) + ")");
  return Status::Ok();
}

void SetVec3(const Eigen::Vector3d& v, grasp::v1::Vec3* out) {
  out->set_x(v.x());
  out->set_y(v.y());
  out->set_z(v.z());
}

}  // namespace

PosePlannerOptions PlanJob::RelativeTo(const Eigen::Vector3d& origin) const {
  PosePlannerOptions o = options;
  if (centre_range) {
    o.position_range =
        PositionRange{centre_range->x_min - origin.x(), centre_range->x_max - origin.x(),
                      centre_range->y_min - origin.y(), centre_range->y_max - origin.y()};
  }
  return o;
}

Result<ClawModel> DecodeClawModel(const grasp::v1::ClawModel& c, const std::string& field) {
  const std::string p = field + ".";
  ClawModel m;
  for (int i = 0; i < kSecondaryClawCount; ++i) {
    CLAWPLAN_RETURN_IF_ERROR(
        DecodeArm(Arm(c, i), p + kArmNames[i] + ".", m.claws[static_cast<std::size_t>(i)]));
  }
  CLAWPLAN_RETURN_IF_ERROR(
      CheckPositive(c.has_hook_tip_radius_m(), c.hook_tip_radius_m(), p + "hook_tip_radius_m"));
  if (c.has_hook_tip_radius_m()) m.hook_tip_radius_m = c.hook_tip_radius_m();
  CLAWPLAN_RETURN_IF_ERROR(CheckPositive(c.has_stroke_m(), c.stroke_m(), p + "stroke_m"));
  if (c.has_stroke_m()) m.stroke_m = c.stroke_m();
  CLAWPLAN_RETURN_IF_ERROR(
      CheckPositive(c.has_driving_force_n(), c.driving_force_n(), p + "driving_force_n"));
  if (c.has_driving_force_n()) m.driving_force_n = c.driving_force_n();
  CLAWPLAN_RETURN_IF_ERROR(CheckPositive(c.has_mass_kg(), c.mass_kg(), p + "mass_kg"));
  if (c.has_mass_kg()) m.mass_kg = c.mass_kg();
  if (c.has_friction_coefficient()) {
    if (!std::isfinite(c.friction_coefficient()) || c.friction_coefficient() < 0) {
      return FieldOutOfRange(p + "friction_coefficient", "finite and >= 0",
                             c.friction_coefficient());
    }
    m.friction_coefficient = c.friction_coefficient();
  }
  if (c.has_theta_min_deg()) {
    if (!(c.theta_min_deg() >= 0 && c.theta_min_deg() < 90)) {
      return FieldOutOfRange(p + "theta_min_deg", "in [0, 90)", c.theta_min_deg());
    }
    m.theta_min_rad = DegToRad(c.theta_min_deg());
  }
  if (c.has_pull_angle_deg()) {
    if (!(c.pull_angle_deg() >= 0 && c.pull_angle_deg() <= 90)) {
      return FieldOutOfRange(p + "pull_angle_deg", "in [0, 90]", c.pull_angle_deg());
    }
    m.grasp_force_angle_rad = DegToRad(c.pull_angle_deg());
  }
  // The core's own check as a backstop (rounding at the ends of a range).
  if (Status s = ValidateClawModel(m); !s.ok()) {
    return InvalidArgument(field + ": " + s.message());
  }
  return m;
}

Result<PlanJob> DecodePlanJob(const grasp::v1::ClawModel& claw, const grasp::v1::PoseSearch& s,
                              const std::string& claw_field, const std::string& search_field) {
  PlanJob job;
  Result<ClawModel> model = DecodeClawModel(claw, claw_field);
  if (!model.ok()) return model.status();
  job.claw = *model;
  PosePlannerOptions& o = job.options;
  const std::string p = search_field + ".";
  if (s.has_position_step_m()) {
    if (!Positive(s.position_step_m())) {
      return FieldOutOfRange(p + "position_step_m", "finite and > 0", s.position_step_m());
    }
    o.position_step_m = s.position_step_m();
  }
  if (s.has_centre_range()) {
    const grasp::v1::Rect& r = s.centre_range();
    for (double v : {r.x_min_m(), r.x_max_m(), r.y_min_m(), r.y_max_m()}) {
      CLAWPLAN_RETURN_IF_ERROR(CheckFinite(v, p + "centre_range"));
    }
    if (r.x_min_m() > r.x_max_m())
      return FieldOutOfRange(p + "centre_range.x_min_m", "<= x_max_m", r.x_min_m());
    if (r.y_min_m() > r.y_max_m())
      return FieldOutOfRange(p + "centre_range.y_min_m", "<= y_max_m", r.y_min_m());
    job.centre_range = PositionRange{r.x_min_m(), r.x_max_m(), r.y_min_m(), r.y_max_m()};
  }
  const double yaw_min = s.has_yaw_min_deg() ? s.yaw_min_deg() : 0.0;
  const double yaw_max = s.has_yaw_max_deg() ? s.yaw_max_deg() : yaw_min;
  if (!(yaw_min >= -180 && yaw_min <= 180))
    return FieldOutOfRange(p + "yaw_min_deg", "in [-180, 180]", yaw_min);
  if (!(yaw_max >= yaw_min && yaw_max <= 180)) {
    return FieldOutOfRange(p + "yaw_max_deg", "in [yaw_min_deg, 180]", yaw_max);
  }
  o.yaw_min_rad = std::clamp(DegToRad(yaw_min), -std::numbers::pi, std::numbers::pi);
  o.yaw_max_rad = std::clamp(DegToRad(yaw_max), o.yaw_min_rad, std::numbers::pi);
  if (s.has_yaw_step_deg()) {
    if (!Positive(s.yaw_step_deg()))
      return FieldOutOfRange(p + "yaw_step_deg", "finite and > 0", s.yaw_step_deg());
    o.yaw_step_rad = DegToRad(s.yaw_step_deg());
  }
  if (s.has_top_k()) {
    if (s.top_k() < 1) return FieldOutOfRange(p + "top_k", ">= 1", s.top_k());
    o.top_k = s.top_k();
  }
  if (s.has_min_separation_m()) {
    if (!std::isfinite(s.min_separation_m()) || s.min_separation_m() < 0) {
      return FieldOutOfRange(p + "min_separation_m", "finite and >= 0", s.min_separation_m());
    }
    // The core reads 0 as "stroke_m"; a wire 0 means no suppression.
    o.nms_min_distance_m = s.min_separation_m() > 0 ? s.min_separation_m() : kNoMinimumSeparation;
  }
  if (s.has_min_longitudinal_hooks()) {
    if (s.min_longitudinal_hooks() < 1) {
      return FieldOutOfRange(p + "min_longitudinal_hooks", ">= 1", s.min_longitudinal_hooks());
    }
    o.min_longitudinal_hooks = s.min_longitudinal_hooks();
  }
  if (s.has_safety_factor()) {
    if (!(std::isfinite(s.safety_factor()) && s.safety_factor() >= 1)) {
      return FieldOutOfRange(p + "safety_factor", "finite and >= 1", s.safety_factor());
    }
    o.safety_factor = s.safety_factor();
  }
  if (s.has_allow_partial_coverage()) o.allow_partial_coverage = s.allow_partial_coverage();
  if (s.has_return_infeasible()) o.return_infeasible = s.return_infeasible();
  if (s.has_lateral_tolerance_m()) {
    if (!Positive(s.lateral_tolerance_m())) {
      return FieldOutOfRange(p + "lateral_tolerance_m", "finite and > 0", s.lateral_tolerance_m());
    }
    o.lateral_tolerance_m = s.lateral_tolerance_m();
  }
  if (s.has_coverage_cell_m()) {
    if (!Positive(s.coverage_cell_m())) {
      return FieldOutOfRange(p + "coverage_cell_m", "finite and > 0", s.coverage_cell_m());
    }
    o.coverage_cell_m = s.coverage_cell_m();
  }
  switch (s.footprint()) {
    case grasp::v1::PLAN_FOOTPRINT_UNSPECIFIED:
    case grasp::v1::PLAN_FOOTPRINT_OCCUPANCY:
      o.footprint = PlannerFootprint::kOccupancy;
      break;
    case grasp::v1::PLAN_FOOTPRINT_BOUNDING_BOX:
      o.footprint = PlannerFootprint::kBoundingBox;
      break;
    default:
      return InvalidArgument(p + "footprint: unknown value " + std::to_string(s.footprint()));
  }
  if (s.has_min_feasible_probability()) {
    const double v = s.min_feasible_probability();
    if (!(v > 0 && v <= 1)) return FieldOutOfRange(p + "min_feasible_probability", "in (0, 1]", v);
    o.min_feasible_probability = v;
  }
  if (s.has_fine_patch_cell_m()) {
    if (!Positive(s.fine_patch_cell_m())) {
      return FieldOutOfRange(p + "fine_patch_cell_m", "finite and > 0", s.fine_patch_cell_m());
    }
    o.fine_patch_cell_m = s.fine_patch_cell_m();
  }
  if (s.has_catch_model_max_slope_deg()) {
    const double v = s.catch_model_max_slope_deg();
    if (!(v > 0 && v <= 80)) return FieldOutOfRange(p + "catch_model_max_slope_deg", "in (0, 80]", v);
    o.catch_model_max_slope_rad = DegToRad(v);
  }
  if (s.has_catch_model_slope_step_deg()) {
    const double v = s.catch_model_slope_step_deg();
    if (!(std::isfinite(v) && v > 0 && DegToRad(v) <= o.catch_model_max_slope_rad)) {
      return FieldOutOfRange(p + "catch_model_slope_step_deg", "in (0, catch_model_max_slope_deg]",
                             v);
    }
    o.catch_model_slope_step_rad = DegToRad(v);
  }
  if (Status st = ValidatePosePlannerOptions(job.RelativeTo(Eigen::Vector3d::Zero())); !st.ok()) {
    return InvalidArgument(search_field + ": " + st.message());
  }
  return job;
}

Result<std::optional<PlanJob>> DecodeAnalyzePlanOption(const grasp::v1::AnalyzeRequest& request) {
  if (!request.has_plan()) {
    if (request.has_claw()) {
      return InvalidArgument("claw: set plan (a PoseSearch, may be empty) to plan claw poses");
    }
    return std::optional<PlanJob>();
  }
  Result<PlanJob> job = DecodePlanJob(request.claw(), request.plan(), "claw", "plan");
  if (!job.ok()) return job.status();
  return std::optional<PlanJob>(std::move(job).value());
}

grasp::v1::ClawModel EncodeClawModel(const ClawModel& m) {
  grasp::v1::ClawModel c;
  for (int i = 0; i < kSecondaryClawCount; ++i) {
    const SecondaryClawModel& s = m.claws[static_cast<std::size_t>(i)];
    grasp::v1::ClawArm* a = MutableArm(c, i);
    a->mutable_offset_m()->set_u(s.arm_offset_m.x());
    a->mutable_offset_m()->set_v(s.arm_offset_m.y());
    a->mutable_drag_direction()->set_u(s.drag_direction.x());
    a->mutable_drag_direction()->set_v(s.drag_direction.y());
    a->set_hook_count(s.hook_count);
    a->set_hook_spacing_m(s.hook_spacing_m);
  }
  c.set_hook_tip_radius_m(m.hook_tip_radius_m);
  c.set_stroke_m(m.stroke_m);
  c.set_driving_force_n(m.driving_force_n);
  c.set_mass_kg(m.mass_kg);
  c.set_friction_coefficient(m.friction_coefficient);
  c.set_theta_min_deg(RadToDegRoundTrip(m.theta_min_rad));
  c.set_pull_angle_deg(RadToDegRoundTrip(m.grasp_force_angle_rad));
  return c;
}

grasp::v1::PoseSearch EncodePoseSearch(const PosePlannerOptions& o) {
  grasp::v1::PoseSearch s;
  if (o.position_step_m > 0) s.set_position_step_m(o.position_step_m);
  if (o.position_range) {
    grasp::v1::Rect* r = s.mutable_centre_range();
    r->set_x_min_m(o.position_range->x_min);
    r->set_x_max_m(o.position_range->x_max);
    r->set_y_min_m(o.position_range->y_min);
    r->set_y_max_m(o.position_range->y_max);
  }
  s.set_yaw_min_deg(RadToDegRoundTrip(o.yaw_min_rad));
  s.set_yaw_max_deg(RadToDegRoundTrip(o.yaw_max_rad));
  s.set_yaw_step_deg(RadToDegRoundTrip(o.yaw_step_rad));
  s.set_top_k(o.top_k);
  if (o.nms_min_distance_m > 0) s.set_min_separation_m(o.nms_min_distance_m);
  s.set_min_longitudinal_hooks(o.min_longitudinal_hooks);
  s.set_safety_factor(o.safety_factor);
  s.set_allow_partial_coverage(o.allow_partial_coverage);
  s.set_return_infeasible(o.return_infeasible);
  if (o.lateral_tolerance_m > 0) s.set_lateral_tolerance_m(o.lateral_tolerance_m);
  if (o.coverage_cell_m > 0) s.set_coverage_cell_m(o.coverage_cell_m);
  s.set_footprint(o.footprint == PlannerFootprint::kBoundingBox
                      ? grasp::v1::PLAN_FOOTPRINT_BOUNDING_BOX
                      : grasp::v1::PLAN_FOOTPRINT_OCCUPANCY);
  s.set_min_feasible_probability(o.min_feasible_probability);
  if (o.fine_patch_cell_m > 0) s.set_fine_patch_cell_m(o.fine_patch_cell_m);
  s.set_catch_model_slope_step_deg(RadToDegRoundTrip(o.catch_model_slope_step_rad));
  s.set_catch_model_max_slope_deg(RadToDegRoundTrip(o.catch_model_max_slope_rad));
  return s;
}

grasp::v1::CatchSource EncodeCatchSource(CatchSource source) {
  switch (source) {
    case CatchSource::kScan:
      return grasp::v1::CATCH_SOURCE_SCAN;
    case CatchSource::kFinePatch:
      return grasp::v1::CATCH_SOURCE_FINE_PATCH;
    case CatchSource::kModel:
      return grasp::v1::CATCH_SOURCE_MODEL;
  }
  return grasp::v1::CATCH_SOURCE_UNSPECIFIED;
}

void EncodePosePlan(const PosePlan& plan, const Eigen::Vector3d& origin, bool contacts_reused,
                    google::protobuf::RepeatedPtrField<grasp::v1::ClawPose>* poses,
                    std::string* reason, grasp::v1::PlanSummary* summary,
                    const std::vector<std::uint32_t>& received_index) {
  if (poses != nullptr) {
    poses->Reserve(static_cast<int>(plan.poses.size()));
    for (const ClawPose& p : plan.poses) {
      grasp::v1::ClawPose* w = poses->Add();
      w->set_x_m(origin.x() + p.x_m);
      w->set_y_m(origin.y() + p.y_m);
      w->set_yaw_deg(RadToDegRoundTrip(p.yaw_rad));
      w->set_feasible(p.feasible);
      w->set_partial_coverage(p.partial_coverage);
      w->set_claws_catching(static_cast<std::uint32_t>(p.claws_catching));
      w->set_caught_hooks(static_cast<std::uint32_t>(p.caught_hooks));
      w->set_min_stroke_reserve_m(p.min_stroke_reserve_m);
      w->set_min_angle_margin_deg(RadToDeg(p.min_angle_margin_rad));
      w->set_holding_force_n(p.holding.holding_force_n);
      w->set_holding_force_down_n(p.holding.down_n);
      w->set_weight_n(p.holding.weight_n);
      w->set_max_acceleration_mps2(p.holding.max_wall_acceleration_mps2);
      for (const SecondaryClawResult& c : p.claws) {
        grasp::v1::SecondaryClawPose* wc = w->add_claws();
        wc->set_claw(SecondaryClawName(c.id));
        wc->set_drag_x(c.drag_wall.x());
        wc->set_drag_y(c.drag_wall.y());
        wc->set_caught_hooks(static_cast<std::uint32_t>(c.caught_hooks));
        wc->set_locking_hooks(static_cast<std::uint32_t>(c.locking_hooks));
        wc->set_holding_force_n(c.holding_force_n);
        wc->set_expected_caught_hooks(c.expected_caught_hooks);
        wc->set_enough_hooks_probability(c.enough_hooks_probability);
        wc->set_any_hook_probability(c.any_hook_probability);
        for (const HookResult& h : c.hooks) {
          grasp::v1::HookCatch* wh = wc->add_hooks();
          wh->set_hook(static_cast<std::uint32_t>(h.hook));
          wh->set_rest_x_m(origin.x() + h.rest_xy.x());
          wh->set_rest_y_m(origin.y() + h.rest_xy.y());
          wh->set_caught(h.contact.caught);
          wh->set_path_covered(h.path_covered);
          wh->set_source(EncodeCatchSource(h.source));
          wh->set_fine_patch(h.fine_patch);
          wh->set_catch_probability(h.catch_probability);
          wh->set_catch_probability_low(h.catch_probability_low);
          wh->set_catch_probability_high(h.catch_probability_high);
          wh->set_locking_share(h.locking_share);
          wh->set_model_travel_m(h.model_travel_m);
          wh->set_extrapolated(h.extrapolated);
          if (!h.contact.caught) continue;
          wh->set_travel_m(h.contact.travel_m);
          wh->set_lateral_offset_m(h.contact.lateral_offset_m);
          wh->set_theta_deg(RadToDeg(h.contact.theta_rad));
          SetVec3(origin + h.contact.contact_centre, wh->mutable_catch_point_m());
          wh->set_angle_margin_deg(RadToDeg(h.angle_margin_rad));
          wh->set_stroke_reserve_m(h.stroke_reserve_m);
          wh->set_self_locking(h.self_locking);
          SetVec3(h.contact.contact_normal, wh->mutable_catch_normal());
          // Scan triangles in the numbering the client sent (finite_points.h);
          // fine-patch triangles index the fine patch.
          const bool scan = h.source == CatchSource::kScan;
          for (std::uint32_t v : h.contact.triangle) {
            wh->add_triangle(scan ? ToReceivedIndex(received_index, v) : v);
          }
        }
      }
      w->set_infeasible_reason(p.infeasible_reason);
      w->set_column(static_cast<std::uint32_t>(p.column));
      w->set_row(static_cast<std::uint32_t>(p.row));
      w->set_yaw_index(static_cast<std::uint32_t>(p.yaw_index));
      w->set_feasible_probability(p.feasible_probability);
      w->set_estimated_hooks(static_cast<std::uint32_t>(p.estimated_hooks));
    }
  }
  if (reason != nullptr) *reason = plan.summary.reason;
  if (summary != nullptr) {
    const PosePlannerSummary& s = plan.summary;
    summary->set_contacts(s.contacts);
    summary->set_contacts_reused(contacts_reused);
    summary->set_poses_searched(s.poses_searched);
    summary->set_poses_covered(s.poses_covered);
    summary->set_poses_evaluated(s.poses_evaluated);
    summary->set_feasible_poses(s.feasible_poses);
    summary->set_yaws(static_cast<std::uint32_t>(s.yaws));
    summary->set_position_step_m(s.position_step_m);
    summary->set_lateral_tolerance_m(s.lateral_tolerance_m);
    summary->set_min_separation_m(s.nms_min_distance_m);
    summary->set_contacts_s(s.contacts_s);
    summary->set_grasp_s(s.grasp_s);
    summary->set_sweep_s(s.sweep_s);
    summary->set_total_s(s.total_s);
    SetVec3(origin, summary->mutable_origin_m());
    summary->set_footprint(s.footprint == PlannerFootprint::kBoundingBox
                               ? grasp::v1::PLAN_FOOTPRINT_BOUNDING_BOX
                               : grasp::v1::PLAN_FOOTPRINT_OCCUPANCY);
    summary->set_occupancy_cell_m(s.occupancy_cell_m);
    summary->set_footprint_dropped_contacts(s.footprint_dropped_contacts);
    summary->set_fine_patches(static_cast<std::uint32_t>(s.fine_patches));
    summary->set_fine_patch_points(s.fine_patch_points);
    summary->set_fine_patch_contacts(s.fine_patch_contacts);
    summary->set_fine_patch_cell_m(s.fine_patch_cell_m);
    summary->set_fine_patches_s(s.fine_patches_s);
    summary->set_catch_model_s(s.catch_model_s);
    if (s.fine_patches > 0) {
      grasp::v1::CatchModelSummary* m = summary->mutable_catch_model();
      m->set_targets(s.catch_model.targets);
      m->set_targets_without_slope(s.catch_model.targets_without_slope);
      m->set_lane_width_m(s.catch_model.lane_width_m);
      m->set_min_effective_sample_size(s.catch_model.min_effective_sample_size);
      m->set_build_s(s.catch_model.build_s);
    }
  }
}

}  // namespace clawplan::api

namespace clawplan::api {
namespace {

CatchSource DecodeCatchSource(grasp::v1::CatchSource s) {
  switch (s) {
    case grasp::v1::CATCH_SOURCE_FINE_PATCH:
      return CatchSource::kFinePatch;
    case grasp::v1::CATCH_SOURCE_MODEL:
      return CatchSource::kModel;
    default:
      return CatchSource::kScan;
  }
}

Eigen::Vector3d FromVec3(const grasp::v1::Vec3& v) { return {v.x(), v.y(), v.z()}; }

std::optional<SecondaryClawId> ClawIdOf(const std::string& name) {
  for (int k = 0; k < kSecondaryClawCount; ++k) {
    if (name == SecondaryClawName(k)) return static_cast<SecondaryClawId>(k);
  }
  return std::nullopt;
}

}  // namespace

Result<PosePlan> DecodePosePlan(const google::protobuf::RepeatedPtrField<grasp::v1::ClawPose>& poses,
                                const std::string& reason, const grasp::v1::PlanSummary& summary) {
  const Eigen::Vector3d origin = FromVec3(summary.origin_m());
  if (!origin.allFinite()) return DataLoss("plan summary: origin_m is not finite");
  PosePlan plan;
  for (int i = 0; i < poses.size(); ++i) {
    const grasp::v1::ClawPose& w = poses[i];
    if (w.claws_size() != kSecondaryClawCount) {
      return DataLoss("poses[" + std::to_string(i) + "]: " + std::to_string(w.claws_size()) +
                      " secondary claws, expected 4");
    }
    ClawPose p;
    p.x_m = w.x_m() - origin.x();
    p.y_m = w.y_m() - origin.y();
    p.yaw_rad = DegToRad(w.yaw_deg());
    p.column = static_cast<int>(w.column());
    p.row = static_cast<int>(w.row());
    p.yaw_index = static_cast<int>(w.yaw_index());
    p.feasible = w.feasible();
    p.partial_coverage = w.partial_coverage();
    p.claws_catching = static_cast<int>(w.claws_catching());
    p.caught_hooks = static_cast<int>(w.caught_hooks());
    p.min_stroke_reserve_m = w.min_stroke_reserve_m();
    p.min_angle_margin_rad = DegToRad(w.min_angle_margin_deg());
    p.holding.holding_force_n = p.holding.up_n = w.holding_force_n();
    p.holding.down_n = w.holding_force_down_n();
    p.holding.weight_n = w.weight_n();
    p.holding.max_wall_acceleration_mps2 = w.max_acceleration_mps2();
    p.infeasible_reason = w.infeasible_reason();
    p.feasible_probability = w.feasible_probability();
    p.estimated_hooks = static_cast<int>(w.estimated_hooks());
    for (int k = 0; k < kSecondaryClawCount; ++k) {
      const grasp::v1::SecondaryClawPose& wc = w.claws(k);
      SecondaryClawResult& c = p.claws[static_cast<std::size_t>(k)];
      const std::optional<SecondaryClawId> id = ClawIdOf(wc.claw());
      if (!id) {
        return DataLoss("poses[" + std::to_string(i) + "].claws[" + std::to_string(k) +
                        "]: unknown secondary claw '" + wc.claw() + "'");
      }
      c.id = *id;
      c.drag_wall = {wc.drag_x(), wc.drag_y()};
      c.caught_hooks = static_cast<int>(wc.caught_hooks());
      c.locking_hooks = static_cast<int>(wc.locking_hooks());
      c.holding_force_n = wc.holding_force_n();
      p.holding.claw_force_n[static_cast<std::size_t>(k)] = wc.holding_force_n();
      c.expected_caught_hooks = wc.expected_caught_hooks();
      c.enough_hooks_probability = wc.enough_hooks_probability();
      c.any_hook_probability = wc.any_hook_probability();
      for (const grasp::v1::HookCatch& wh : wc.hooks()) {
        HookResult h;
        h.hook = static_cast<int>(wh.hook());
        h.rest_xy = {wh.rest_x_m() - origin.x(), wh.rest_y_m() - origin.y()};
        h.path_covered = wh.path_covered();
        h.contact.caught = wh.caught();
        h.source = DecodeCatchSource(wh.source());
        h.fine_patch = wh.fine_patch();
        h.catch_probability = wh.catch_probability();
        h.catch_probability_low = wh.catch_probability_low();
        h.catch_probability_high = wh.catch_probability_high();
        h.locking_share = wh.locking_share();
        h.model_travel_m = wh.model_travel_m();
        h.extrapolated = wh.extrapolated();
        if (wh.caught()) {
          h.contact.travel_m = wh.travel_m();
          h.contact.lateral_offset_m = wh.lateral_offset_m();
          h.contact.theta_rad = DegToRad(wh.theta_deg());
          h.contact.contact_centre = FromVec3(wh.catch_point_m()) - origin;
          h.contact.contact_normal = FromVec3(wh.catch_normal());
          for (int t = 0; t < 3 && t < wh.triangle_size(); ++t) {
            h.contact.triangle[static_cast<std::size_t>(t)] = wh.triangle(t);
          }
          h.angle_margin_rad = DegToRad(wh.angle_margin_deg());
          h.stroke_reserve_m = wh.stroke_reserve_m();
          h.self_locking = wh.self_locking();
        }
        c.hooks.push_back(h);
      }
    }
    plan.poses.push_back(std::move(p));
  }
  PosePlannerSummary& s = plan.summary;
  s.contacts = summary.contacts();
  s.footprint = summary.footprint() == grasp::v1::PLAN_FOOTPRINT_BOUNDING_BOX
                    ? PlannerFootprint::kBoundingBox
                    : PlannerFootprint::kOccupancy;
  s.occupancy_cell_m = summary.occupancy_cell_m();
  s.footprint_dropped_contacts = summary.footprint_dropped_contacts();
  s.poses_searched = summary.poses_searched();
  s.poses_covered = summary.poses_covered();
  s.poses_evaluated = summary.poses_evaluated();
  s.feasible_poses = summary.feasible_poses();
  s.yaws = static_cast<int>(summary.yaws());
  s.position_step_m = summary.position_step_m();
  s.lateral_tolerance_m = summary.lateral_tolerance_m();
  s.nms_min_distance_m = summary.min_separation_m();
  s.contacts_s = summary.contacts_s();
  s.grasp_s = summary.grasp_s();
  s.sweep_s = summary.sweep_s();
  s.total_s = summary.total_s();
  s.fine_patches = summary.fine_patches();
  s.fine_patch_points = summary.fine_patch_points();
  s.fine_patch_contacts = summary.fine_patch_contacts();
  s.fine_patch_cell_m = summary.fine_patch_cell_m();
  s.fine_patches_s = summary.fine_patches_s();
  s.catch_model_s = summary.catch_model_s();
  s.catch_model.patches = summary.fine_patches();
  s.catch_model.targets = summary.catch_model().targets();
  s.catch_model.targets_without_slope = summary.catch_model().targets_without_slope();
  s.catch_model.lane_width_m = summary.catch_model().lane_width_m();
  s.catch_model.min_effective_sample_size = summary.catch_model().min_effective_sample_size();
  s.catch_model.build_s = summary.catch_model().build_s();
  s.reason = reason;
  return plan;
}

}  // namespace clawplan::api
