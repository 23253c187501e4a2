// Hook sweep: where a hook dragged along the wall catches.
//
// Model (documented simplification). The hook tip is a ball of radius r
// that follows the surface; in the wall plane its centre moves on the
// straight segment rest + s * d, 0 <= s <= stroke, d the unit drag
// direction (wall x, y). The graspable contacts for that drag direction are
// the discriminator's graspable triangles (EvaluateGrasp with the same d);
// each is represented by the centre o of its resting ball (the tip centre
// when the hook rests there) and its contact angle theta. The hook catches
// at the contact whose ball centre, projected on the wall plane, has
//   lateral offset |(o - rest) . p| <= lateral_tolerance  (p = d turned +90°)
//   travel s = (o - rest) . d in [0, stroke],
// with the smallest travel; ties go to the smaller lateral offset, then to
// the lexicographically smaller triangle. z is ignored: a hook is assumed to
// ride over the surface until it meets a graspable contact.
//
// Reported: travel at catch, stroke reserve (stroke - travel), theta and the
// contact angle margin (pi/2 - theta) - theta_min (>= 0 for any graspable
// contact at that theta_min).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "clawplan/discriminator/discriminator_3d.h"

namespace clawplan {

struct HookCatch {
  bool caught = false;
  double travel_m = 0;                                       // s at catch
  double lateral_offset_m = 0;                               // signed (o - rest) . p
  double theta_rad = 0;                                      // contact angle of the caught contact
  std::array<std::uint32_t, 3> triangle{};                   // caught graspable triangle
  Eigen::Vector3d contact_centre = Eigen::Vector3d::Zero();  // ball centre o
  Eigen::Vector3d contact_normal = Eigen::Vector3d::Zero();
};

// The graspable contacts of one drag direction, indexed for sweeps along
// that direction. Build once per direction (O(n log n)); each Sweep costs
// O(b log n + m) for b lateral bins of width `bin_width_m` within the
// tolerance and m contacts scanned in the travel window.
class HookSweepIndex {
 public:
  HookSweepIndex() = default;
  // `drag` is the wall-plane drag direction (normalised here; must be
  // finite and non-zero); `grasp` must come from EvaluateGrasp with the
  // same direction (its z component zero). bin_width_m > 0: the lateral bin
  // width, best about the lateral tolerance of the sweeps.
  HookSweepIndex(const DirectionResult& grasp, const Eigen::Vector2d& drag, double bin_width_m);

  // First catch of a hook at `rest` (wall x, y, metres) dragged by up to
  // stroke_m, within lateral_tolerance_m; see the model above.
  HookCatch Sweep(const Eigen::Vector2d& rest, double stroke_m, double lateral_tolerance_m) const;

  const Eigen::Vector2d& drag() const { return d_; }
  std::size_t size() const { return targets_.size(); }

 private:
  struct Target {
    double s = 0, l = 0;      // along d, along p
    std::uint32_t index = 0;  // into grasp triangles
  };
  Eigen::Vector2d d_ = Eigen::Vector2d(0, -1), p_ = Eigen::Vector2d(1, 0);
  double bin_width_ = 1;
  double l_min_ = 0;      // smallest l of the targets
  double l_abs_max_ = 0;  // largest |l|, for the rounding pad
  // By floor((l - l_min_) / bin_width_), sorted by (s, index). At most
  // 4n + 16 bins: the width grows when the targets spread wider.
  std::vector<std::vector<Target>> bins_;
  std::vector<GraspableTriangle> targets_;
};

// One-off sweep without an index (linear scan over `grasp`): same result as
// HookSweepIndex(grasp, drag, any).Sweep(rest, stroke, tol).
HookCatch SweepHook(const DirectionResult& grasp, const Eigen::Vector2d& drag,
                    const Eigen::Vector2d& rest, double stroke_m, double lateral_tolerance_m);

// Contact angle margin (pi/2 - theta) - theta_min (radians).
inline double AngleMargin(double theta_rad, double theta_min_rad) {
  return (1.5707963267948966 - theta_rad) - theta_min_rad;
}

}  // namespace clawplan
