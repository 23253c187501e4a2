#include "robot/adapter/motion_protocol.h"

#include <chrono>

#include "robot/controller/claw_state.h"

namespace clawplan::adapter {
using nlohmann::json;

long long NowUnixMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

Result<MotionCommand> ParseCommand(const std::string& line) {
  json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return InvalidArgument("command line is not JSON");
  if (!j.is_object()) return InvalidArgument("command must be a JSON object");
  auto it = j.find("command");
  if (it == j.end() || !it->is_string()) {
    return InvalidArgument("command: missing or not a string");
  }
  MotionCommand c;
  c.name = it->get<std::string>();
  if (c.name == "grasp") {
    c.kind = CommandKind::kGrasp;
  } else if (c.name == "release") {
    c.kind = CommandKind::kRelease;
  } else if (c.name == "estop") {
    c.kind = CommandKind::kEmergencyStop;
  } else if (c.name == "reset") {
    c.kind = CommandKind::kReset;
  } else if (c.name == "status") {
    c.kind = CommandKind::kStatus;
  } else {
    return InvalidArgument("command: unknown \"" + c.name +
                           "\" (grasp, release, estop, reset, status)");
  }
  for (auto kv = j.begin(); kv != j.end(); ++kv) {
    if (kv.key() == "command") continue;
    if (kv.key() == "other_claws_holding" && c.kind == CommandKind::kRelease) {
      if (!kv.value().is_boolean()) {
        return InvalidArgument("other_claws_holding must be true or false");
      }
      c.other_claws_holding = kv.value().get<bool>();
      continue;
    }
    return InvalidArgument("unknown key \"" + kv.key() + "\" for command " + c.name);
  }
  return c;
}

json ControlEventJson(const claw_control::ControlEvent& e) {
  using claw_control::ControlEventKind;
  json j;
  switch (e.kind) {
    case ControlEventKind::kStateChange:
      j["event"] = "state";
      j["state"] = claw_control::ClawStateName(e.to);
      j["from"] = claw_control::ClawStateName(e.from);
      break;
    case ControlEventKind::kFault:
      j["event"] = "fault";
      j["fault"] = claw_control::FaultKindName(e.fault);
      j["state"] = claw_control::ClawStateName(e.to);
      break;
    case ControlEventKind::kFaultCleared:
      j["event"] = "fault_cleared";
      j["fault"] = claw_control::FaultKindName(e.fault);
      j["state"] = claw_control::ClawStateName(e.to);
      break;
    case ControlEventKind::kCommand:
    case ControlEventKind::kCommandRefused:
      j["event"] = "command";
      j["accepted"] = e.kind == ControlEventKind::kCommand;
      j["state"] = claw_control::ClawStateName(e.to);
      break;
    case ControlEventKind::kReadFailed:
    case ControlEventKind::kReadRecovered:
    case ControlEventKind::kIoCommandFailed:
      j["event"] = "io";
      j["kind"] = claw_control::ControlEventKindName(e.kind);
      j["state"] = claw_control::ClawStateName(e.to);
      break;
    case ControlEventKind::kValve:
      j["event"] = "valve";
      break;
  }
  if (e.cylinder >= 0) j["cylinder"] = e.cylinder;
  j["message"] = e.message;
  j["t_ms"] = NowUnixMs();
  return j;
}

json PoseJson(const grasp::v1::ClawPose& p) {
  return json{{"x_m", p.x_m()},
              {"y_m", p.y_m()},
              {"yaw_deg", p.yaw_deg()},
              {"feasible", p.feasible()},
              {"partial_coverage", p.partial_coverage()},
              {"claws_catching", p.claws_catching()},
              {"caught_hooks", p.caught_hooks()},
              {"min_stroke_reserve_m", p.min_stroke_reserve_m()},
              {"min_angle_margin_deg", p.min_angle_margin_deg()},
              {"holding_force_n", p.holding_force_n()},
              {"holding_force_down_n", p.holding_force_down_n()},
              {"weight_n", p.weight_n()},
              {"max_acceleration_mps2", p.max_acceleration_mps2()},
              {"infeasible_reason", p.infeasible_reason()},
              {"feasible_probability", p.feasible_probability()},
              {"estimated_hooks", p.estimated_hooks()}};
}

json PlanEventJson(const grasp::v1::PatchResult& r, const std::string& file) {
  json j;
  j["event"] = "plan";
  j["sequence_id"] = r.sequence_id();
  j["file"] = file;
  json poses = json::array();
  if (r.status_code() != 0) {
    j["error"] = {{"code", r.status_code()}, {"message", r.status_message()}};
  } else if (r.response().poses_size() > 0) {
    poses.push_back(PoseJson(r.response().poses(0)));  // the best pose
  }
  j["poses"] = std::move(poses);
  j["no_pose_reason"] = r.status_code() != 0 ? std::string() : r.response().no_pose_reason();
  j["t_ms"] = NowUnixMs();
  return j;
}

}  // namespace clawplan::adapter
