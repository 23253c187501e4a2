#include "robot/adapter/claw_adapter.h"

#include <cmath>
#include <filesystem>
#include <istream>
#include <thread>
#include <utility>
#include <vector>

#include "api/plan_codec.h"
#include "api/request_codec.h"
#include "clawplan/claw/claw_model_json.h"
#include "clawplan/client/planner_client.h"
#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/io/scan_reader.h"
#include "clawplan/pipeline/fine_patches.h"
#include "robot/adapter/motion_protocol.h"
#include "robot/controller/claw_state.h"

namespace clawplan::adapter {

namespace fs = std::filesystem;
namespace {

using nlohmann::json;

// The one PlannerClient configuration of the adapter: one attempt per call
// (the streamer does its own reconnecting) and a short deadline, so that the
// liveness probe of a dead or black-holed server returns quickly.
client::ClientOptions PlannerOptions(const ClawAdapter::Options& options) {
  client::ClientOptions o;
  o.address = options.server;
  o.token = options.token;
  o.tls = options.tls;
  o.tls_root_ca_file = options.tls_ca_file;
  o.tls_client_cert_file = options.tls_client_cert_file;
  o.tls_client_key_file = options.tls_client_key_file;
  o.tls_server_name = options.tls_server_name;
  o.deadline = std::chrono::milliseconds(2000);
  o.max_attempts = 1;
  // A robot must learn fast that its planner link is dead (a frozen server,
  // a pulled cable): a ping after 2 s of silence, dead after 2 s more, so
  // the stream fails and the link event says "down" within about 4 s.
  o.keepalive_time = kPlannerKeepaliveTime;
  o.keepalive_timeout = kPlannerKeepaliveTimeout;
  return o;
}

Status ValidateOptions(const ClawAdapter::Options& o) {
  auto bad = [](const std::string& flag, const std::string& rule) {
    return InvalidArgument("--" + flag + ": must be " + rule);
  };
  if (o.server.empty()) return bad("server", "given (HOST:PORT)");
  if (o.scans.empty()) return bad("scans", "given (FILE, DIR or -)");
  if (o.modbus_port < 1 || o.modbus_port > 65535) return bad("modbus", "HOST:PORT, PORT 1..65535");
  if (o.modbus_unit < 1 || o.modbus_unit > 247) return bad("modbus-unit", "in 1..247");
  if (o.modbus_timeout.count() < 1 || o.modbus_timeout.count() > 60000) {
    return bad("modbus-timeout-ms", "in 1..60000");
  }
  if (!(o.rate_hz > 0.0 && o.rate_hz <= 1000.0)) return bad("rate", "in (0, 1000]");
  if (o.tick_period.count() < 1 || o.tick_period.count() > 1000) {
    return bad("tick-ms", "in 1..1000");
  }
  if (o.top < 1 || o.top > 100) return bad("top", "in 1..100");
  if (!(std::isfinite(o.position_step_m) && o.position_step_m >= 0.0)) {
    return bad("position-step", "finite and > 0 (0: the server's default)");
  }
  if (!std::isfinite(o.min_separation_m)) return bad("min-separation", "finite");
  return Status::Ok();
}

}  // namespace

Result<std::unique_ptr<ClawAdapter>> ClawAdapter::Create(const Options& options,
                                                         std::unique_ptr<claw::ClawDriver> driver,
                                                         EventSink sink) {
  if (driver == nullptr) return InvalidArgument("ClawAdapter needs a ClawDriver");
  if (!sink) return InvalidArgument("ClawAdapter needs an event sink");
  CLAWPLAN_RETURN_IF_ERROR(ValidateOptions(options));

  std::optional<grasp::v1::ClawModel> claw_wire;
  if (!options.claw_file.empty()) {
    Result<ClawModel> claw = ReadClawModelFile(options.claw_file);
    if (!claw.ok()) {
      const std::string message = "--claw: " + claw.status().message();
      if (claw.status().code() == StatusCode::kNotFound) return NotFound(message);
      return DataLoss(message);
    }
    claw_wire = api::EncodeClawModel(*claw);
  }

  Result<std::unique_ptr<ScanSource>> source = ScanSource::Create(options.scans, options.rate_hz);
  if (!source.ok()) {
    return Status(source.status().code(), "--scans: " + source.status().message());
  }

  {
    // Checks the address (does not wait for the server).
    Result<std::unique_ptr<client::PlannerClient>> planner =
        client::PlannerClient::Connect(PlannerOptions(options));
    if (!planner.ok()) return InvalidArgument("--server: " + planner.status().message());
  }

  std::unique_ptr<ClawAdapter> adapter(
      new ClawAdapter(options, std::move(driver), std::move(sink)));
  ClawAdapter* self = adapter.get();
  adapter->claw_wire_ = std::move(claw_wire);
  adapter->source_ = std::move(source).value();

  adapter->link_ = std::make_unique<LinkWatchingDriver>(adapter->driver_.get());
  adapter->link_->SetCallback([self](bool up, const std::string& error) {
    json j{{"event", "link"}, {"link", "modbus"}, {"up", up}, {"t_ms", NowUnixMs()}};
    if (!up) j["error"] = error;
    self->Emit(j);
  });

  Result<std::unique_ptr<claw_control::ClawController>> controller =
      claw_control::ClawController::Create(adapter->link_.get(), options.controller);
  if (!controller.ok()) return controller.status();
  adapter->controller_ = std::move(controller).value();
  adapter->controller_->log().SetCallback(
      [self](const claw_control::ControlEvent& e) { self->Emit(ControlEventJson(e)); });

  PlanStreamerCallbacks callbacks;
  callbacks.on_result = [self](const grasp::v1::PatchResult& r, const std::string& file) {
    self->Emit(PlanEventJson(r, file));
  };
  callbacks.on_link = [self](bool up, const std::string& detail, int attempt) {
    json j{{"event", "link"},
           {"link", "planner"},
           {"up", up},
           {"attempt", attempt},
           {"t_ms", NowUnixMs()}};
    j[up ? "detail" : "error"] = detail;
    self->Emit(j);
  };
  const client::ClientOptions planner_options = PlannerOptions(options);
  adapter->streamer_ = std::make_unique<PlanStreamer>(
      [planner_options] { return client::PlannerClient::Connect(planner_options); },
      PlanStreamerOptions{}, std::move(callbacks));
  return adapter;
}

ClawAdapter::ClawAdapter(const Options& options, std::unique_ptr<claw::ClawDriver> driver,
                         EventSink sink)
    : options_(options), sink_(std::move(sink)), driver_(std::move(driver)) {}

ClawAdapter::~ClawAdapter() {
  Stop();
  if (streamer_) streamer_->Stop();  // Run() never ran: nothing started
}

void ClawAdapter::Emit(const json& event) {
  std::lock_guard<std::mutex> lock(sink_mu_);
  sink_(event);
}

void ClawAdapter::Stop() {
  {
    std::lock_guard<std::mutex> lock(commands_mu_);
    stop_ = true;
  }
  commands_cv_.notify_all();
  if (source_) source_->Close();
}

Status ClawAdapter::Run(std::istream& commands) {
  if (ran_.exchange(true)) return Internal("ClawAdapter::Run called twice");
  Emit(json{{"event", "started"},
            {"server", options_.server},
            {"modbus", options_.modbus_host + ":" + std::to_string(options_.modbus_port)},
            {"scans", options_.scans},
            {"state", claw_control::ClawStateName(controller_->state())},
            {"t_ms", NowUnixMs()}});
  streamer_->Start();
  std::thread scans([this] { ScanLoop(); });
  std::thread control([this] { ControlLoop(); });

  std::string line;
  while (!stop_ && std::getline(commands, line)) {
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos) continue;
    const auto e = line.find_last_not_of(" \t\r");
    line = line.substr(b, e - b + 1);
    if (line[0] == '{') {
      std::lock_guard<std::mutex> lock(commands_mu_);
      command_lines_.push_back(line);
    } else if (source_->from_stdin()) {
      source_->Push(line);
    } else {
      Emit(json{
          {"event", "error"}, {"error", "not a JSON command: " + line}, {"t_ms", NowUnixMs()}});
    }
  }

  // Shutdown, in dependency order: the control loop applies what was read
  // and ends; no more scans; the streamer cancels its stream. The valves
  // are not touched.
  {
    std::lock_guard<std::mutex> lock(commands_mu_);
    input_ended_ = true;
  }
  commands_cv_.notify_all();
  control.join();
  source_->Close();
  scans.join();
  streamer_->Stop();
  Emit(json{{"event", "exit"},
            {"state", claw_control::ClawStateName(controller_->state())},
            {"unanswered_patches", streamer_->unanswered()},
            {"t_ms", NowUnixMs()}});
  return Status::Ok();
}

void ClawAdapter::ScanLoop() {
  std::uint64_t sequence = 0;
  AnalysisOptions analysis;
  analysis.discriminator.drag_directions = ClawDragDirections();
  ScanReadOptions read;
  read.units = options_.units;
  while (std::optional<std::string> path = source_->Next()) {
    if (stop_) return;
    Result<PointPatch> patch = ReadScan(*path, read);
    if (!patch.ok()) {
      Emit(json{{"event", "scan_error"},
                {"file", *path},
                {"error", patch.status().ToString()},
                {"t_ms", NowUnixMs()}});
      continue;
    }
    std::vector<NamedFinePatch> fine;
    bool fine_failed = false;
    for (const std::string& f : FinePatchFilesOf(*path)) {
      Result<PointPatch> fp = ReadScan(f, read);
      if (!fp.ok()) {
        Emit(json{{"event", "scan_error"},
                  {"file", f},
                  {"error", fp.status().ToString()},
                  {"t_ms", NowUnixMs()}});
        fine_failed = true;
        break;
      }
      fine.push_back({fs::path(f).filename().string(), std::move(fp).value()});
    }
    if (fine_failed) continue;  // the planning unit is incomplete: not sent
    grasp::v1::AnalyzeRequest request =
        api::EncodeAnalyzeRequest(*patch, analysis, grasp::v1::ResultDetail{});
    api::AddFinePatches(fine, false, &request);
    request.mutable_plan()->set_top_k(options_.top);
    if (options_.position_step_m > 0) {
      request.mutable_plan()->set_position_step_m(options_.position_step_m);
    }
    if (options_.min_separation_m >= 0) {
      request.mutable_plan()->set_min_separation_m(options_.min_separation_m);
    }
    if (claw_wire_) *request.mutable_claw() = *claw_wire_;
    ++sequence;
    Emit(json{{"event", "scan"},
              {"sequence_id", sequence},
              {"file", *path},
              {"points", patch->size()},
              {"fine_patches", fine.size()},
              {"t_ms", NowUnixMs()}});
    streamer_->Enqueue(sequence, std::move(request), *path);
  }
}

void ClawAdapter::ControlLoop() {
  auto next = std::chrono::steady_clock::now();
  while (true) {
    std::deque<std::string> lines;
    bool ending;
    {
      std::lock_guard<std::mutex> lock(commands_mu_);
      lines.swap(command_lines_);
      ending = input_ended_ || stop_;
    }
    for (const std::string& line : lines) Apply(line);
    if (ending) return;
    controller_->Tick(claw_control::ControlClock::now());
    next += options_.tick_period;
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now;
    std::unique_lock<std::mutex> lock(commands_mu_);
    commands_cv_.wait_until(lock, next, [&] { return input_ended_ || stop_; });
  }
}

json ClawAdapter::StatusEvent() const {
  json pressures = json::array();
  for (int c = 0; c < claw::kCylinderCount; ++c) {
    std::optional<double> p = controller_->pressure_kpa(c);
    pressures.push_back(p ? json(*p) : json(nullptr));
  }
  return json{{"event", "status"},
              {"state", claw_control::ClawStateName(controller_->state())},
              {"fault", claw_control::FaultKindName(controller_->fault().kind)},
              {"pressures_kpa", pressures},
              {"modbus_up", link_->link_up()},
              {"unanswered_patches", streamer_->unanswered()},
              {"t_ms", NowUnixMs()}};
}

void ClawAdapter::Apply(const std::string& line) {
  const auto now = claw_control::ControlClock::now();
  Result<MotionCommand> cmd = ParseCommand(line);
  if (!cmd.ok()) {
    Emit(json{{"event", "error"},
              {"error", cmd.status().message()},
              {"line", line},
              {"t_ms", NowUnixMs()}});
    return;
  }
  Status s;
  switch (cmd->kind) {
    case CommandKind::kGrasp:
      s = controller_->Grasp(now);
      break;
    case CommandKind::kRelease:
      s = controller_->Release(now, cmd->other_claws_holding);
      break;
    case CommandKind::kEmergencyStop:
      s = controller_->EmergencyStop(now);
      break;
    case CommandKind::kReset:
      s = controller_->ResetFault(now);
      break;
    case CommandKind::kStatus:
      Emit(StatusEvent());
      return;
  }
  json j{{"event", "command_result"},
         {"command", cmd->name},
         {"ok", s.ok()},
         {"state", claw_control::ClawStateName(controller_->state())},
         {"t_ms", NowUnixMs()}};
  if (!s.ok()) j["error"] = s.ToString();
  Emit(j);
}

}  // namespace clawplan::adapter
