// ClawAdapter: the robot-side daemon between the planner (grasp_server,
// StreamAnalyze with claw-pose planning), the claw (a claw::ClawDriver:
// Modbus in claw_adapter, a simulated driver in tests) and the motion side
// (JSON-lines commands in, events out; PROTOCOL.md).
//
//   ClawAdapter::Options options;            // or ParseAdapterFlags(args)
//   options.server = "127.0.0.1:50051";
//   options.scans = "/data/scans";
//   auto adapter = ClawAdapter::Create(options, std::move(driver), EmitLine);
//   Status s = (*adapter)->Run(std::cin);    // until stdin ends
//
// Run() starts three threads it owns (the control loop, the scan reader,
// the plan streamer's) and joins all of them before it returns; the
// calling thread reads the command stream. Nothing outlives Run() but the
// valves: they stay as last commanded (a holding claw keeps holding; the
// adapter never vents on exit).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "clawplan/status.h"
#include "clawplan/units.h"
#include "grasp/v1/grasp.pb.h"
#include "robot/adapter/link_watching_driver.h"
#include "robot/adapter/plan_streamer.h"
#include "robot/adapter/scan_source.h"
#include "robot/controller/claw_controller.h"
#include "robot/controller/claw_controller_options.h"
#include "robot/driver/claw_driver.h"

namespace clawplan::adapter {

// The planner link's keepalive (ClientOptions): a stream over a dead link
// fails, and the "link" event says planner down, within about the sum.
inline constexpr std::chrono::milliseconds kPlannerKeepaliveTime{2000};
inline constexpr std::chrono::milliseconds kPlannerKeepaliveTimeout{2000};

class ClawAdapter {
 public:
  struct Options {
    // grasp_server address, "HOST:PORT" (any gRPC target). Required.
    std::string server;
    // How to reach it: bearer token (read from --token-file) and TLS, as
    // the client library's ClientOptions (empty: plaintext, no token).
    std::string token;
    bool tls = false;
    std::string tls_ca_file, tls_client_cert_file, tls_client_key_file, tls_server_name;
    // The claw's valve controller, Modbus TCP: what main() connects the
    // driver to, and the "modbus" of the started event.
    std::string modbus_host = "127.0.0.1";
    int modbus_port = 502;                          // 1..65535
    int modbus_unit = 1;                            // Modbus unit id, 1..247
    std::chrono::milliseconds modbus_timeout{200};  // reply timeout, 1..60000 ms
    // A scan file (sent once), a directory (every scan file, name order) or
    // "-" (scan paths on the command stream). Required.
    std::string scans;
    double rate_hz = 1.0;  // at most this many scans per second, (0, 1000]
    // Claw model JSON sent with every patch; "" = the server's (the paper's).
    std::string claw_file;
    LengthUnit units = LengthUnit::kMetre;           // of the scan files' coordinates
    std::chrono::milliseconds tick_period{20};       // controller period, 1..1000 ms
    int top = 1;                                     // poses the planner ranks, 1..100
    double position_step_m = 0.0;                    // pose grid step, m; 0: server default
    double min_separation_m = -1.0;                  // pose separation, m; < 0: server default
    claw_control::ClawControllerOptions controller;  // not a flag: the defaults
  };

  // Receives every event (one JSON object, PROTOCOL.md) from several
  // threads, one call at a time, in the order the events happen.
  using EventSink = std::function<void(const nlohmann::json& event)>;

  // Checks `options`, reads the claw file, opens the scan source and
  // prepares the planner client; connects nothing yet (the driver connects
  // lazily, the planner stream opens in Run()). Errors, chosen so that
  // flags::ExitCodeFor gives the documented exit code:
  //   INVALID_ARGUMENT  an option out of range, a null driver or sink, an
  //                     empty scan directory, a bad server address (2);
  //   NOT_FOUND         the claw file or the --scans path does not exist (3);
  //   DATA_LOSS         the claw file cannot be read or is not a claw (3).
  static Result<std::unique_ptr<ClawAdapter>> Create(const Options& options,
                                                     std::unique_ptr<claw::ClawDriver> driver,
                                                     EventSink sink);

  ~ClawAdapter();  // Stop(); joins nothing: Run() already did
  ClawAdapter(const ClawAdapter&) = delete;
  ClawAdapter& operator=(const ClawAdapter&) = delete;

  // Emits "started", runs until `commands` ends (EOF) or Stop() is called,
  // then stops scanning, applies the commands already read, stops the plan
  // streamer (patches in flight stay unanswered), joins every thread and
  // emits "exit" as the last event. Each line of `commands` is a JSON
  // command or, with scans "-", a scan path. OK, or FAILED_PRECONDITION
  // when called a second time.
  Status Run(std::istream& commands);

  // Makes Run() return: at once when it waits for scans or ticks, after the
  // line being read when it reads `commands` (a blocking stream such as
  // std::cin is not interrupted). Thread-safe; idempotent.
  void Stop();

 private:
  ClawAdapter(const Options& options, std::unique_ptr<claw::ClawDriver> driver, EventSink sink);

  void Emit(const nlohmann::json& event);
  void ScanLoop();
  void ControlLoop();
  void Apply(const std::string& line);
  nlohmann::json StatusEvent() const;

  const Options options_;
  EventSink sink_;
  std::mutex sink_mu_;

  std::optional<grasp::v1::ClawModel> claw_wire_;
  std::unique_ptr<claw::ClawDriver> driver_;
  std::unique_ptr<LinkWatchingDriver> link_;
  std::unique_ptr<claw_control::ClawController> controller_;  // control thread only
  std::unique_ptr<ScanSource> source_;
  std::unique_ptr<PlanStreamer> streamer_;

  std::mutex commands_mu_;
  std::condition_variable commands_cv_;  // wakes the control loop
  std::deque<std::string> command_lines_;
  bool input_ended_ = false;  // under commands_mu_
  std::atomic<bool> stop_{false};
  std::atomic<bool> ran_{false};
};

}  // namespace clawplan::adapter
