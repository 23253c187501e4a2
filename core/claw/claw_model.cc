#include "clawplan/claw/claw_model.h"

#include <cmath>
#include <numbers>

#include "clawplan/number_text.h"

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

// The claw model's messages quote values with 17 significant digits.
constexpr int kMessageDigits = 17;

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
      return FieldOutOfRange(p + "hook_count", "in [1, 10000]",
                             NumberTextDigits(c.hook_count, kMessageDigits));
    }
    if (!std::isfinite(c.hook_spacing_m) || c.hook_spacing_m < 0 ||
        (c.hook_count > 1 && !(c.hook_spacing_m > 0))) {
      return FieldOutOfRange(p + "hook_spacing_m", "finite and > 0",
                             NumberTextDigits(c.hook_spacing_m, kMessageDigits));
    }
  }
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(m.hook_tip_radius_m)) {
    return FieldOutOfRange("hook_tip_radius_m", "finite and > 0",
                           NumberTextDigits(m.hook_tip_radius_m, kMessageDigits));
  }
  if (!positive(m.stroke_m))
    return FieldOutOfRange("stroke_m", "finite and > 0",
                           NumberTextDigits(m.stroke_m, kMessageDigits));
  if (!positive(m.driving_force_n)) {
    return FieldOutOfRange("driving_force_n", "finite and > 0",
                           NumberTextDigits(m.driving_force_n, kMessageDigits));
  }
  if (!positive(m.mass_kg))
    return FieldOutOfRange("mass_kg", "finite and > 0",
                           NumberTextDigits(m.mass_kg, kMessageDigits));
  if (!std::isfinite(m.friction_coefficient) || m.friction_coefficient < 0) {
    return FieldOutOfRange("friction_coefficient", "finite and >= 0",
                           NumberTextDigits(m.friction_coefficient, kMessageDigits));
  }
  if (!(m.theta_min_rad >= 0 && m.theta_min_rad < std::numbers::pi / 2)) {
    return FieldOutOfRange("theta_min_rad", "in [0, pi/2)",
                           NumberTextDigits(m.theta_min_rad, kMessageDigits));
  }
  if (!(m.grasp_force_angle_rad >= 0 && m.grasp_force_angle_rad <= std::numbers::pi / 2)) {
    return FieldOutOfRange("grasp_force_angle_rad", "in [0, pi/2]",
                           NumberTextDigits(m.grasp_force_angle_rad, kMessageDigits));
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
