// The adapter's JSON-lines interface to the motion side (PROTOCOL.md):
// commands in on stdin, events out on stdout, one JSON object per line.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "clawplan/status.h"
#include "grasp/v1/grasp.pb.h"
#include "robot/controller/control_event_log.h"

namespace clawplan::adapter {

enum class CommandKind { kGrasp, kRelease, kEmergencyStop, kReset, kStatus };

struct MotionCommand {
  CommandKind kind = CommandKind::kStatus;
  bool other_claws_holding = false;  // release only
  std::string name;                  // as given ("grasp")
};

// INVALID_ARGUMENT naming the problem: not JSON, not an object, no or an
// unknown "command", a non-boolean "other_claws_holding", an unknown key.
Result<MotionCommand> ParseCommand(const std::string& line);

// One controller log record as an event: "state", "fault", "fault_cleared",
// "command", "io", "valve".
nlohmann::json ControlEventJson(const claw_control::ControlEvent& event);

// {"event":"plan","sequence_id":..,"file":..,"poses":[best],"no_pose_reason":..}
// or, for a patch the server refused, "error":{"code":..,"message":..}.
nlohmann::json PlanEventJson(const grasp::v1::PatchResult& result, const std::string& file);

// One ClawPose as JSON (units in the key names): the pose's totals without
// its claws and hooks, P(feasible) and the number of hooks the catch model
// estimated (multi-scale plans) included.
nlohmann::json PoseJson(const grasp::v1::ClawPose& pose);

// Milliseconds since the Unix epoch (the "t_ms" of every event).
long long NowUnixMs();

}  // namespace clawplan::adapter
