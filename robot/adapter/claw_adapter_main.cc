// claw_adapter: the robot-side daemon between the planner (grasp_server,
// StreamAnalyze with claw-pose planning), the claw's valve controller
// (Modbus TCP) and the motion side (JSON lines on stdin/stdout).
// See PROTOCOL.md for the interface.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/plan_codec.h"
#include "api/request_codec.h"
#include "clawplan/claw/claw_model_json.h"
#include "clawplan/client/analyze_stream.h"
#include "clawplan/client/planner_client.h"
#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/io/scan_reader.h"
#include "clawplan/units.h"
#include "robot/adapter/driver_cylinder_io.h"
#include "robot/adapter/motion_protocol.h"
#include "robot/adapter/plan_streamer.h"
#include "robot/adapter/scan_source.h"
#include "robot/controller/claw_controller.h"
#include "robot/driver/modbus_claw_driver.h"

namespace {

using nlohmann::json;
using namespace clawplan;

constexpr const char* kUsage =
    "usage: claw_adapter --server HOST:PORT --modbus HOST:PORT --scans FILE|DIR|-\n"
    "                    [--rate HZ] [--claw FILE.json] [--units m|mm|um]\n"
    "                    [--tick-ms MS] [--top K] [--position-step M] [--min-separation M]\n"
    "                    [--modbus-unit ID] [--modbus-timeout-ms MS]\n"
    "Events on stdout, commands on stdin, one JSON object per line (PROTOCOL.md).\n";

std::mutex g_out_mu;
void Emit(const json& j) {
  std::lock_guard<std::mutex> lock(g_out_mu);
  const std::string line = j.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
  std::fwrite(line.data(), 1, line.size(), stdout);
  std::fflush(stdout);
}

int UsageError(const std::string& message) {
  std::fprintf(stderr, "claw_adapter: %s\n%s", message.c_str(), kUsage);
  return 2;
}

bool ParseHostPort(const std::string& text, std::string* host, int* port) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) return false;
  *host = text.substr(0, colon);
  try {
    std::size_t used = 0;
    const int p = std::stoi(text.substr(colon + 1), &used);
    if (used != text.size() - colon - 1 || p < 1 || p > 65535) return false;
    *port = p;
  } catch (...) {
    return false;
  }
  return true;
}

bool ParseNumber(const std::string& text, double* value) {
  try {
    std::size_t used = 0;
    *value = std::stod(text, &used);
    return used == text.size();
  } catch (...) {
    return false;
  }
}

struct Flags {
  std::string server, modbus, scans, claw, units = "m";
  double rate_hz = 1.0;
  double tick_ms = 20;
  double top = 1;
  double position_step_m = 0;    // 0: server default
  double min_separation_m = -1;  // < 0: server default
  double modbus_unit = 1;
  double modbus_timeout_ms = 200;
};

}  // namespace

int main(int argc, char** argv) {
  Flags f;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (i + 1 >= argc) return UsageError(a + ": missing value or unknown flag");
    const std::string v = argv[++i];
    bool ok = true;
    if (a == "--server")
      f.server = v;
    else if (a == "--modbus")
      f.modbus = v;
    else if (a == "--scans")
      f.scans = v;
    else if (a == "--claw")
      f.claw = v;
    else if (a == "--units")
      f.units = v;
    else if (a == "--rate")
      ok = ParseNumber(v, &f.rate_hz);
    else if (a == "--tick-ms")
      ok = ParseNumber(v, &f.tick_ms) && f.tick_ms >= 1 && f.tick_ms <= 1000;
    else if (a == "--top")
      ok = ParseNumber(v, &f.top) && f.top >= 1 && f.top <= 100;
    else if (a == "--position-step")
      ok = ParseNumber(v, &f.position_step_m) && f.position_step_m > 0;
    else if (a == "--min-separation")
      ok = ParseNumber(v, &f.min_separation_m) && f.min_separation_m >= 0;
    else if (a == "--modbus-unit")
      ok = ParseNumber(v, &f.modbus_unit);
    else if (a == "--modbus-timeout-ms")
      ok = ParseNumber(v, &f.modbus_timeout_ms) && f.modbus_timeout_ms >= 1;
    else
      return UsageError("unknown flag " + a);
    if (!ok) return UsageError(a + ": bad value \"" + v + "\"");
  }
  if (f.server.empty()) return UsageError("--server is required");
  if (f.modbus.empty()) return UsageError("--modbus is required");
  if (f.scans.empty()) return UsageError("--scans is required");
  std::string modbus_host;
  int modbus_port = 0;
  if (!ParseHostPort(f.modbus, &modbus_host, &modbus_port)) {
    return UsageError("--modbus: expected HOST:PORT (got \"" + f.modbus + "\")");
  }
  Result<LengthUnit> units = ParseLengthUnit(f.units);
  if (!units.ok()) return UsageError("--units: " + units.status().message());

  // Claw model for the plan option.
  std::optional<grasp::v1::ClawModel> claw_wire;
  if (!f.claw.empty()) {
    Result<ClawModel> claw = ReadClawModelFile(f.claw);
    if (!claw.ok()) {
      std::fprintf(stderr, "claw_adapter: %s\n", claw.status().ToString().c_str());
      return 3;
    }
    claw_wire = api::EncodeClawModel(*claw);
  }

  Result<std::unique_ptr<adapter::ScanSource>> source_or =
      adapter::ScanSource::Create(f.scans, f.rate_hz);
  if (!source_or.ok()) {
    std::fprintf(stderr, "claw_adapter: %s\n", source_or.status().ToString().c_str());
    return source_or.status().code() == StatusCode::kNotFound ? 3 : 2;
  }
  adapter::ScanSource* source = source_or->release();  // lives until exit

  // Modbus driver -> CylinderIo -> controller.
  claw::ModbusClawDriverOptions mopt;
  mopt.host = modbus_host;
  mopt.port = modbus_port;
  mopt.unit_id = static_cast<int>(f.modbus_unit);
  mopt.response_timeout = std::chrono::milliseconds(static_cast<long>(f.modbus_timeout_ms));
  Result<std::unique_ptr<claw::ModbusClawDriver>> driver = claw::ModbusClawDriver::Create(mopt);
  if (!driver.ok()) return UsageError(driver.status().message());
  adapter::DriverCylinderIo io(driver->get());
  io.SetLinkCallback([&](bool up, const std::string& error) {
    json j{{"event", "link"}, {"link", "modbus"}, {"up", up}, {"t_ms", adapter::NowUnixMs()}};
    if (!up) j["error"] = error;
    Emit(j);
  });
  claw_control::ClawControllerOptions copt;
  Result<std::unique_ptr<claw_control::ClawController>> controller_or =
      claw_control::ClawController::Create(&io, copt);
  if (!controller_or.ok()) {
    std::fprintf(stderr, "claw_adapter: %s\n", controller_or.status().ToString().c_str());
    return 1;
  }
  claw_control::ClawController& controller = **controller_or;
  controller.log().SetCallback(
      [](const claw_control::ControlEvent& e) { Emit(adapter::ControlEventJson(e)); });

  // Planner.
  client::ClientOptions popt;
  popt.address = f.server;
  {
    // Validates the options (does not wait for the server).
    Result<std::unique_ptr<client::PlannerClient>> planner = client::PlannerClient::Connect(popt);
    if (!planner.ok()) return UsageError("--server: " + planner.status().message());
  }
  adapter::PlanStreamerCallbacks callbacks;
  callbacks.on_result = [](const grasp::v1::PatchResult& r, const std::string& file) {
    Emit(adapter::PlanEventJson(r, file));
  };
  callbacks.on_link = [](bool up, const std::string& detail, int attempt) {
    json j{{"event", "link"},
           {"link", "planner"},
           {"up", up},
           {"attempt", attempt},
           {"t_ms", adapter::NowUnixMs()}};
    j[up ? "detail" : "error"] = detail;
    Emit(j);
  };
  auto* streamer =
      new adapter::PlanStreamer([popt] { return client::PlannerClient::Connect(popt); },
                                client::StreamOptions{}, std::move(callbacks));
  streamer->Start();  // lives until exit (see PlanStreamer::Stop)

  Emit(json{{"event", "started"},
            {"server", f.server},
            {"modbus", f.modbus},
            {"scans", f.scans},
            {"state", claw_control::ClawStateName(controller.state())},
            {"t_ms", adapter::NowUnixMs()}});

  // Scans -> requests -> streamer.
  std::thread scans([&, source, streamer] {
    std::uint64_t sequence = 0;
    AnalysisOptions options;
    options.discriminator.drag_directions = ClawDragDirections();
    ScanReadOptions read;
    read.units = *units;
    while (std::optional<std::string> path = source->Next()) {
      Result<PointPatch> patch = ReadScan(*path, read);
      if (!patch.ok()) {
        Emit(json{{"event", "scan_error"},
                  {"file", *path},
                  {"error", patch.status().ToString()},
                  {"t_ms", adapter::NowUnixMs()}});
        continue;
      }
      grasp::v1::AnalyzeRequest request =
          api::EncodeAnalyzeRequest(*patch, options, grasp::v1::ResultDetail{});
      request.mutable_plan()->set_top_k(static_cast<std::int32_t>(f.top));
      if (f.position_step_m > 0) request.mutable_plan()->set_position_step_m(f.position_step_m);
      if (f.min_separation_m >= 0) request.mutable_plan()->set_min_separation_m(f.min_separation_m);
      if (claw_wire) *request.mutable_claw() = *claw_wire;
      ++sequence;
      Emit(json{{"event", "scan"},
                {"sequence_id", sequence},
                {"file", *path},
                {"points", patch->size()},
                {"t_ms", adapter::NowUnixMs()}});
      streamer->Enqueue(sequence, std::move(request), *path);
    }
  });
  scans.detach();

  // Stdin: commands (and scan paths with --scans -).
  std::mutex cmd_mu;
  std::deque<std::string> command_lines;
  std::atomic<bool> stdin_closed{false};
  std::thread input([&] {
    std::string line;
    while (std::getline(std::cin, line)) {
      const auto b = line.find_first_not_of(" \t\r");
      if (b == std::string::npos) continue;
      const auto e = line.find_last_not_of(" \t\r");
      line = line.substr(b, e - b + 1);
      if (line[0] == '{') {
        std::lock_guard<std::mutex> lock(cmd_mu);
        command_lines.push_back(line);
      } else if (source->from_stdin()) {
        source->Push(line);
      } else {
        Emit(json{{"event", "error"},
                  {"error", "not a JSON command: " + line},
                  {"t_ms", adapter::NowUnixMs()}});
      }
    }
    source->EndOfInput();
    stdin_closed = true;
  });
  input.detach();

  // The control loop: commands, then Tick, every tick_ms.
  const auto period = std::chrono::microseconds(static_cast<long>(f.tick_ms * 1000));
  auto next = std::chrono::steady_clock::now();
  while (!stdin_closed) {
    std::deque<std::string> lines;
    {
      std::lock_guard<std::mutex> lock(cmd_mu);
      lines.swap(command_lines);
    }
    for (const std::string& line : lines) {
      const auto now = claw_control::ControlClock::now();
      Result<adapter::MotionCommand> cmd = adapter::ParseCommand(line);
      if (!cmd.ok()) {
        Emit(json{{"event", "error"},
                  {"error", cmd.status().message()},
                  {"line", line},
                  {"t_ms", adapter::NowUnixMs()}});
        continue;
      }
      Status s;
      switch (cmd->kind) {
        case adapter::CommandKind::kGrasp:
          s = controller.Grasp(now);
          break;
        case adapter::CommandKind::kRelease:
          s = controller.Release(now, cmd->other_claws_holding);
          break;
        case adapter::CommandKind::kEmergencyStop:
          s = controller.EmergencyStop(now);
          break;
        case adapter::CommandKind::kReset:
          s = controller.ResetFault(now);
          break;
        case adapter::CommandKind::kStatus: {
          json pressures = json::array();
          for (int c = 0; c < claw_control::kCylinderCount; ++c) {
            auto p = controller.pressure_kpa(c);
            pressures.push_back(p ? json(*p) : json(nullptr));
          }
          Emit(json{{"event", "status"},
                    {"state", claw_control::ClawStateName(controller.state())},
                    {"fault", claw_control::FaultKindName(controller.fault().kind)},
                    {"pressures_kpa", pressures},
                    {"modbus_up", io.link_up()},
                    {"unanswered_patches", streamer->unanswered()},
                    {"t_ms", adapter::NowUnixMs()}});
          continue;
        }
      }
      json j{{"event", "command_result"},
             {"command", cmd->name},
             {"ok", s.ok()},
             {"state", claw_control::ClawStateName(controller.state())},
             {"t_ms", adapter::NowUnixMs()}};
      if (!s.ok()) j["error"] = s.ToString();
      Emit(j);
    }
    controller.Tick(claw_control::ControlClock::now());
    next += period;
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now;
    std::this_thread::sleep_until(next);
  }
  Emit(json{{"event", "exit"},
            {"state", claw_control::ClawStateName(controller.state())},
            {"unanswered_patches", streamer->unanswered()},
            {"t_ms", adapter::NowUnixMs()}});
  std::fflush(stdout);
  // The valves stay as last commanded (a holding claw keeps holding).
  std::_Exit(0);
}
