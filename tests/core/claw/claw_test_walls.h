// Constructed walls and a scaled-down claw shared by the claw tests.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "clawplan/claw/claw_model.h"
#include "clawplan/point_patch.h"
#include "clawplan/synth/synthetic_wall.h"

namespace clawplan::claw_test_walls {

// The paper's claw scaled down ~500x so that test walls stay small: arms at
// 80 µm, 3 hooks 24 µm apart, stroke 40 µm, tip radius 10 µm. Forces and
// mass stay the paper's.
inline ClawModel SmallClaw() {
  ClawModel c;
  const double arm = 80e-6;
  c.claws[0].arm_offset_m = {0, arm};
  c.claws[1].arm_offset_m = {0, -arm};
  c.claws[2].arm_offset_m = {-arm, 0};
  c.claws[3].arm_offset_m = {arm, 0};
  for (auto& s : c.claws) {
    s.hook_count = 3;
    s.hook_spacing_m = 24e-6;  // > 2 r: tips do not overlap
  }
  c.stroke_m = 40e-6;
  c.hook_tip_radius_m = 10e-6;
  return c;
}

// Two raised ridges (height h) across the whole width of an n x n grid,
// 4 µm spacing, centred on 0 (rows at y = (j - (n-1)/2) * 4 µm): an upper
// ridge whose top face (facing +y: an upward-facing ledge, what the upper
// claw dragging down catches) is at y = up_face, and a lower ridge whose
// bottom face (facing -y: downward-facing, caught by the lower claw
// dragging up) is at y = down_face. Each ridge spans `width` in y; both of
// its faces are vertical columns of points every 4 µm at a grid row, so the
// faces must lie on grid rows. Unorganized.
inline PointPatch TwoBandWall(std::size_t n, double up_face, double down_face, double width = 24e-6,
                              double h = 28e-6) {
  constexpr double s = 4e-6;
  PointPatch p;
  p.source = "two-band wall";
  auto near = [](double a, double b) { return std::abs(a - b) < 1e-3 * s; };
  for (std::size_t j = 0; j < n; ++j) {
    const double y = (static_cast<double>(j) - (n - 1) / 2.0) * s;
    const bool face = near(y, up_face) || near(y, up_face - width) || near(y, down_face) ||
                      near(y, down_face + width);
    const bool raised =
        (y < up_face && y > up_face - width) || (y > down_face && y < down_face + width);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = (static_cast<double>(i) - (n - 1) / 2.0) * s;
      if (face) {
        for (double z = 0; z <= h + 1e-3 * s; z += s) p.points.emplace_back(x, y, z);
      } else {
        p.points.emplace_back(x, y, raised ? h : 0.0);
      }
    }
  }
  return p;
}

// TwoBandWall plus two vertical ridges: a square frame of four ridges whose
// outer faces are at y = +-f (facing +-y) and x = +-f (facing +-x), so
// that at yaw 0 every secondary claw of SmallClaw catches (left hooks
// dragging +x meet the face at x = -f, facing -x). Ridges run across the
// whole patch; faces on grid lines (odd multiples of 2 µm for even n).
inline PointPatch FrameWall(std::size_t n, double f, double width = 24e-6, double h = 28e-6) {
  constexpr double s = 4e-6;
  PointPatch p;
  p.source = "frame wall";
  auto near = [](double a, double b) { return std::abs(a - b) < 1e-3 * s; };
  auto face = [&](double v) {
    return near(v, f) || near(v, f - width) || near(v, -f) || near(v, -f + width);
  };
  auto inside = [&](double v) { return (v < f && v > f - width) || (v > -f && v < -f + width); };
  for (std::size_t j = 0; j < n; ++j) {
    const double y = (static_cast<double>(j) - (n - 1) / 2.0) * s;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = (static_cast<double>(i) - (n - 1) / 2.0) * s;
      if ((face(x) && !inside(y)) || (face(y) && !inside(x))) {
        for (double z = 0; z <= h + 1e-3 * s; z += s) p.points.emplace_back(x, y, z);
      } else {
        p.points.emplace_back(x, y, (inside(x) || inside(y)) ? h : 0.0);
      }
    }
  }
  return p;
}

// A multi-scale scene for SmallClaw (as tests/core/claw/multiscale_planner_test.cc
// builds it): a flat claw-scale n x n grid at `spacing`, centred on 0 (at
// 24 µm no pair lies within 2 r = 20 µm, so it resolves no contact) ...
inline PointPatch FlatClawScale(std::size_t n = 17, double spacing = 24e-6) {
  PlaneWallOptions o;
  o.nx = o.ny = n;
  o.spacing_m = spacing;
  return MakePlaneWall(o);
}

// ... and a fine patch on it: an n x n Gaussian texture at 4 µm, centred on
// 0 (97: 0.384 mm square), RMS 7 µm, correlation 30 µm. Organized.
inline PointPatch FineTexture(std::uint64_t seed, std::size_t n = 97) {
  RoughWallOptions o;
  o.nx = o.ny = n;
  o.spacing_m = 4e-6;
  o.rms_height_m = 7e-6;
  o.correlation_length_m = 30e-6;
  o.seed = seed;
  return MakeGaussianRoughWall(o);
}

// Rotates x, y of every point by `yaw` about the origin (counter-clockwise).
inline void RotateWall(PointPatch& p, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (auto& q : p.points) {
    const double x = q.x(), y = q.y();
    q.x() = c * x - s * y;
    q.y() = s * x + c * y;
  }
  p.width = p.height = 0;
}

}  // namespace clawplan::claw_test_walls
