#include "cli/pose_json.h"

#include <algorithm>

#include "clawplan/units.h"

namespace clawplan::cli {
namespace {

using Json = nlohmann::json;

Json Vec(const Eigen::Vector2d& v) { return Json::array({v.x(), v.y()}); }
Json Vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

// One hook: rest, coverage, and the catch's details when it caught.
Json HookJson(const HookResult& h) {
  Json j = {{"hook", h.hook},
            {"rest_m", Vec(h.rest_xy)},
            {"path_covered", h.path_covered},
            {"caught", h.contact.caught},
            {"source", CatchSourceName(h.source)},
            {"catch_probability", h.catch_probability}};
  if (h.fine_patch >= 0) j["fine_patch"] = h.fine_patch;
  if (h.source == CatchSource::kModel) {
    j["catch_probability_low"] = h.catch_probability_low;
    j["catch_probability_high"] = h.catch_probability_high;
    j["locking_share"] = h.locking_share;
    j["model_travel_m"] = h.model_travel_m;
    j["extrapolated"] = h.extrapolated;
  }
  if (h.contact.caught) {
    j["travel_m"] = h.contact.travel_m;
    j["lateral_offset_m"] = h.contact.lateral_offset_m;
    j["theta_deg"] = RadToDeg(h.contact.theta_rad);
    j["stroke_reserve_m"] = h.stroke_reserve_m;
    j["angle_margin_deg"] = RadToDeg(h.angle_margin_rad);
    j["self_locking"] = h.self_locking;
    j["contact_centre_m"] = Vec(h.contact.contact_centre);
    j["contact_normal"] = Vec(h.contact.contact_normal);
    j["triangle"] = h.contact.triangle;
  }
  return j;
}

// One secondary claw: its figures and its hooks.
Json ClawJson(const SecondaryClawResult& c) {
  Json hooks = Json::array();
  for (const HookResult& h : c.hooks) hooks.push_back(HookJson(h));
  const ClawFigures f = ClawFiguresOf(c);
  return {
      {"name", SecondaryClawName(c.id)},      {"drag_wall", Vec(c.drag_wall)},
      {"caught_hooks", c.caught_hooks},       {"locking_hooks", c.locking_hooks},
      {"max_travel_m", f.max_travel_m},       {"min_angle_margin_deg", RadToDeg(f.min_margin_rad)},
      {"holding_force_n", c.holding_force_n},
      {"expected_caught_hooks", c.expected_caught_hooks},
      {"enough_hooks_probability", c.enough_hooks_probability},
      {"hooks", std::move(hooks)}};
}

}  // namespace

ClawFigures ClawFiguresOf(const SecondaryClawResult& c) {
  ClawFigures f;
  bool first = true;
  for (const HookResult& h : c.hooks) {
    if (!h.contact.caught) continue;
    f.max_travel_m = first ? h.contact.travel_m : std::max(f.max_travel_m, h.contact.travel_m);
    f.min_margin_rad = first ? h.angle_margin_rad : std::min(f.min_margin_rad, h.angle_margin_rad);
    first = false;
  }
  return f;
}

Json PlannedPoseJson(const ClawPose& p, int rank) {
  Json claws = Json::array();
  for (const SecondaryClawResult& c : p.claws) claws.push_back(ClawJson(c));
  return {{"rank", rank},
          {"x_m", p.x_m},
          {"y_m", p.y_m},
          {"yaw_deg", RadToDeg(p.yaw_rad)},
          {"feasible", p.feasible},
          {"feasible_probability", p.feasible_probability},
          {"estimated_hooks", p.estimated_hooks},
          {"infeasible_reason", p.infeasible_reason},
          {"partial_coverage", p.partial_coverage},
          {"claws_catching", p.claws_catching},
          {"caught_hooks", p.caught_hooks},
          {"min_stroke_reserve_m", p.min_stroke_reserve_m},
          {"min_angle_margin_deg", RadToDeg(p.min_angle_margin_rad)},
          {"holding_force_n", p.holding.holding_force_n},
          {"up_n", p.holding.up_n},
          {"down_n", p.holding.down_n},
          {"weight_n", p.holding.weight_n},
          {"max_wall_acceleration_mps2", p.holding.max_wall_acceleration_mps2},
          {"claws", std::move(claws)}};
}

}  // namespace clawplan::cli
