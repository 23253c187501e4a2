// Claw model files: a ClawModel (claw_model.h) as JSON, so that a claw
// other than the paper's can be described without recompiling.
//
// Format. One JSON object; every key is optional and a missing key keeps
// the default of ClawModel{} (the paper's claw). Units are in the key
// names:
//   {
//     "hook_tip_radius_m": 1e-05,
//     "stroke_m": 0.0175,
//     "driving_force_n": 12.7,
//     "mass_kg": 0.431,
//     "friction_coefficient": 1.19175359259421,
//     "theta_min_deg": 40,
//     "grasp_force_angle_deg": 90,
//     "arms": {
//       "upper": {"offset_m": [0, 0.04], "drag_direction": [0, -1],
//                 "hook_count": 8, "hook_spacing_m": 0.002},
//       "lower": {...}, "left": {...}, "right": {...}
//     }
//   }
// Arm vectors are [u, v] in the claw frame (claw_model.h); an arm given in
// part keeps the defaults of its missing keys.
//
// Strictness. Every key means something, and a typo must not silently
// become a default: an unknown key, at the top level or in an arm, is
// INVALID_ARGUMENT naming it ("NAME: unknown key 'strok_m' (known: ...)").
// There is no comment key: "$comment" is refused like any other unknown key
// (describe a claw file beside it, e.g. in a README).
// A value of the wrong type or out of range is INVALID_ARGUMENT naming the
// key path ("NAME: arms.lower.hook_count: expected a whole number in [1,
// 10000] (got 0)"). The parsed model is finally checked by
// ValidateClawModel (its message prefixed with NAME).
//
// Angles travel as degrees chosen so that the round trip is exact:
// ParseClawModelJson(ClawModelToJson(m)) gives a model equal to m, bit for
// bit, for every valid m.
#pragma once

#include <string>
#include <string_view>

#include "clawplan/claw/claw_model.h"
#include "clawplan/status.h"

namespace clawplan {

// Parses `text` as above; `name` (a file name, say) starts every message.
// Malformed JSON is INVALID_ARGUMENT "NAME: not valid JSON: ...".
Result<ClawModel> ParseClawModelJson(std::string_view text, std::string_view name);

// Reads and parses the file at `path` (named in messages). A missing file
// is NOT_FOUND, an unreadable one UNAVAILABLE; otherwise as above.
Result<ClawModel> ReadClawModelFile(const std::string& path);

// Every key of the format, pretty-printed with two-space indentation and a
// final newline. Precondition: none (an invalid model is written as it is).
std::string ClawModelToJson(const ClawModel& model);

}  // namespace clawplan
