// ClawModel: the cross-shaped grappling-hook claw of Xu et al. 2020, as the
// pose planner sees it.
//
// Frames and units. Everything is SI: metres, newtons, kilograms, radians.
// The claw frame (u, v) lies in the wall plane: at yaw 0, u = wall x (right)
// and v = wall y (up the wall); a pose with yaw psi rotates the claw frame
// counter-clockwise by psi about the wall normal z.
//
// The claw is a cross of four secondary claws (upper, lower, left, right).
// Each carries a straight row of `hook_count` hooks, `hook_spacing_m` apart,
// centred on its arm offset and perpendicular to its drag direction. When
// the claw closes, each secondary claw's cylinder drags its hooks along the
// drag direction by up to `stroke_m`; a hook catches on graspable ground
// (see hook_sweep.h). By default every secondary claw drags towards the
// centre: upper -v, lower +v, left +u, right -u.
//
// Defaults. Numbers the paper gives are used as they are: stroke 17.5 mm,
// driving force 12.7 N per cylinder, mass 431 g, theta_min 40° (the paper's
// discriminator threshold), hook tip radius 10 µm (one of the two radii the
// paper evaluates). Every other default is an ASSUMPTION, marked as such
// below: arm offsets (40 mm), hook count (8), spacing (2 mm), friction
// coefficient (tan 50°, consistent with theta_min) and the pulling angle alpha (pi/2, along the wall).
//
// Scale. Nothing is tied to the paper's scale: tests use a claw scaled down
// to tens of micrometres so that discrimination of the test walls stays fast.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include "clawplan/status.h"

namespace clawplan {

enum class SecondaryClawId { kUpper = 0, kLower = 1, kLeft = 2, kRight = 3 };
inline constexpr int kSecondaryClawCount = 4;

// "upper", "lower", "left", "right".
const char* SecondaryClawName(SecondaryClawId id);
inline const char* SecondaryClawName(int index) {
  return SecondaryClawName(static_cast<SecondaryClawId>(index));
}

struct SecondaryClawModel {
  // Centre of the hook row at rest, in the claw frame (metres).
  Eigen::Vector2d arm_offset_m = Eigen::Vector2d::Zero();
  // Drag direction in the claw frame; any finite non-zero vector (it is
  // normalised by the planner).
  Eigen::Vector2d drag_direction = Eigen::Vector2d(0, -1);
  // Hooks in the row (>= 1) and the distance between neighbours (> 0 when
  // hook_count > 1; ignored for a single hook). ASSUMPTION: 8 hooks, 2 mm.
  int hook_count = 8;
  double hook_spacing_m = 2e-3;
};

struct ClawModel {
  // Indexed by SecondaryClawId: upper, lower, left, right. The default arm
  // offsets (ASSUMPTION: 40 mm from the centre) and drag directions
  // (towards the centre) are set by the constructor.
  std::array<SecondaryClawModel, kSecondaryClawCount> claws;

  // Hook tip radius r (metres, > 0), shared by every hook: it is the ball
  // radius of the discriminator. Paper: 10 µm (and 20 µm).
  double hook_tip_radius_m = 10e-6;
  // Maximum hook travel along the drag direction (metres, > 0). Paper: 17.5 mm.
  double stroke_m = 17.5e-3;
  // Driving force of one secondary claw's cylinder (newtons, > 0), shared
  // by that claw's caught hooks. Paper: 12.7 N.
  double driving_force_n = 12.7;
  // Mass of the whole claw (kilograms, > 0). Paper: 431 g.
  double mass_kg = 0.431;
  // Friction coefficient mu between hook tip and wall (>= 0, finite).
  // ASSUMPTION: tan(50°) = 1.1918, the value for which Eq. 1 with alpha =
  // pi/2 gives exactly the paper's theta_min = 40° (ThetaMinFromFriction),
  // i.e. every graspable contact self-locks. A smaller mu makes the
  // shallower graspable contacts slip (they then add no holding force).
  double friction_coefficient = 1.19175359259421;
  // Minimum graspable angle theta_min (radians, [0, pi/2)). Paper: 40°.
  double theta_min_rad = 0.6981317007977318;
  // Angle alpha between a hook's pulling force and the wall normal, used
  // by the self-locking test of Eq. 1 (radians, [0, pi/2]). ASSUMPTION:
  // pi/2, the cylinder pulls along the wall.
  double grasp_force_angle_rad = 1.5707963267948966;

  ClawModel();
};

// The paper's claw with the defaults above (same as ClawModel()).
ClawModel PaperClawModel();

// OK, or INVALID_ARGUMENT naming the first bad field, e.g.
// "claws[lower].hook_spacing_m must be finite and > 0 (got 0)". Checks:
// every number finite; arm offsets finite; drag directions finite and
// non-zero; hook_count in [1, 10000]; hook_spacing_m > 0 when hook_count
// > 1 (>= 0 otherwise); hook_tip_radius_m, stroke_m, driving_force_n,
// mass_kg > 0; friction_coefficient >= 0; theta_min_rad in [0, pi/2);
// grasp_force_angle_rad in [0, pi/2].
Status ValidateClawModel(const ClawModel& model);

// Rest position of hook `hook` (0-based) of secondary claw `claw` in the
// claw frame. Hooks are ordered along the row direction p = (-d_v, d_u),
// i.e. the drag direction d turned by +90°: hook k sits at
// arm_offset + (k - (n - 1) / 2) * spacing * p. Preconditions: the model is
// valid and 0 <= hook < hook_count.
Eigen::Vector2d HookRestInClawFrame(const SecondaryClawModel& claw, int hook);

// Unit drag direction of `claw` in the claw frame. Precondition: valid.
Eigen::Vector2d UnitDragDirection(const SecondaryClawModel& claw);

}  // namespace clawplan
