// Inputs of the CLI's multi-scale plan tests (grasp_client_test,
// remote_cli_test): scans as XYZ text and the claw they plan for.
#pragma once

#include <sstream>
#include <string>

#include <Eigen/Core>

#include "clawplan/point_patch.h"

namespace clawplan::test_support {

// `patch` as XYZ text in micrometres (absolute coordinates, 17 digits).
inline std::string XyzMicrometres(const PointPatch& patch) {
  std::ostringstream s;
  s.precision(17);
  for (const auto& p : patch.points) {
    const Eigen::Vector3d a = patch.origin + p;
    s << a.x() * 1e6 << " " << a.y() * 1e6 << " " << a.z() * 1e6 << "\n";
  }
  return s.str();
}

// tests/core/claw/claw_test_walls.h's SmallClaw with a 60 µm stroke, as a
// claw file: the claw of the multi-scale planner tests.
inline constexpr char kSmallClaw60Json[] = R"({
  "hook_tip_radius_m": 1e-5,
  "stroke_m": 6e-5,
  "arms": {
    "upper": {"offset_m": [0, 8e-5], "hook_count": 3, "hook_spacing_m": 2.4e-5},
    "lower": {"offset_m": [0, -8e-5], "hook_count": 3, "hook_spacing_m": 2.4e-5},
    "left": {"offset_m": [-8e-5, 0], "hook_count": 3, "hook_spacing_m": 2.4e-5},
    "right": {"offset_m": [8e-5, 0], "hook_count": 3, "hook_spacing_m": 2.4e-5}
  }
})";

}  // namespace clawplan::test_support
