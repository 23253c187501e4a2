#include "clawplan/claw/claw_model.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace clawplan {

const char* SecondaryClawName(SecondaryClawId id) {
  switch (id) {
    case SecondaryClawId::kUpper:
      return "upper";
    case SecondaryClawId::kLower:
      return "lower";
    case SecondaryClawId::kLeft:
      return "left";
    case SecondaryClawId::kRight:
      return "right";
  }
  return "unknown";
}

ClawModel::ClawModel() {
  constexpr double kArm = 40e-3;  // ASSUMPTION
  claws[0].arm_offset_m = {0, kArm};
  claws[0].drag_direction = {0, -1};
  claws[1].arm_offset_m = {0, -kArm};
  claws[1].drag_direction = {0, 1};
  claws[2].arm_offset_m = {-kArm, 0};
  claws[2].drag_direction = {1, 0};
  claws[3].arm_offset_m = {kArm, 0};
  claws[3].drag_direction = {-1, 0};
}

ClawModel PaperClawModel() { return ClawModel(); }

namespace {

std::string Num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

Status Bad(const std::string& field, const std::string& rule, double got) {
  return InvalidArgument(field + " must be " + rule + " (got " + Num(got) + ")");
}

}  // namespace

Status ValidateClawModel(const ClawModel& m) {
  for (int i = 0; i < kSecondaryClawCount; ++i) {
    const SecondaryClawModel& c = m.claws[i];
    const std::string p = std::string("claws[") + SecondaryClawName(i) + "].";
    if (!c.arm_offset_m.allFinite()) {
      return InvalidArgument(p + "arm_offset_m must be finite");
    }
    if (!c.drag_direction.allFinite() || c.drag_direction.norm() == 0 ||
        !std::isfinite(c.drag_direction.norm())) {
      return InvalidArgument(p + "drag_direction must be finite and non-zero");
    }
    if (c.hook_count < 1 || c.hook_count > 10000) {
      return Bad(p + "hook_count", "in [1, 10000]", c.hook_count);
    }
    if (!std::isfinite(c.hook_spacing_m) || c.hook_spacing_m < 0 ||
        (c.hook_count > 1 && !(c.hook_spacing_m > 0))) {
      return Bad(p + "hook_spacing_m", "finite and > 0", c.hook_spacing_m);
    }
  }
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(m.hook_tip_radius_m)) {
    return Bad("hook_tip_radius_m", "finite and > 0", m.hook_tip_radius_m);
  }
  if (!positive(m.stroke_m)) return Bad("stroke_m", "finite and > 0", m.stroke_m);
  if (!positive(m.driving_force_n)) {
    return Bad("driving_force_n", "finite and > 0", m.driving_force_n);
  }
  if (!positive(m.mass_kg)) return Bad("mass_kg", "finite and > 0", m.mass_kg);
  if (!std::isfinite(m.friction_coefficient) || m.friction_coefficient < 0) {
    return Bad("friction_coefficient", "finite and >= 0", m.friction_coefficient);
  }
  if (!(m.theta_min_rad >= 0 && m.theta_min_rad < std::numbers::pi / 2)) {
    return Bad("theta_min_rad", "in [0, pi/2)", m.theta_min_rad);
  }
  if (!(m.grasp_force_angle_rad >= 0 && m.grasp_force_angle_rad <= std::numbers::pi / 2)) {
    return Bad("grasp_force_angle_rad", "in [0, pi/2]", m.grasp_force_angle_rad);
  }
  return Status::Ok();
}

Eigen::Vector2d UnitDragDirection(const SecondaryClawModel& claw) {
  return claw.drag_direction.normalized();
}

Eigen::Vector2d HookRestInClawFrame(const SecondaryClawModel& claw, int hook) {
  const Eigen::Vector2d d = UnitDragDirection(claw);
  const Eigen::Vector2d row(-d.y(), d.x());
  const double k = hook - 0.5 * (claw.hook_count - 1);
  return claw.arm_offset_m + (k * claw.hook_spacing_m) * row;
}

}  // namespace clawplan
