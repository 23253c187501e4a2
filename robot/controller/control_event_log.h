// ControlEventLog: the timestamped record of everything ClawController
// does: every command it is given (accepted or refused), every state change,
// every fault, every failed read or valve command, every valve it moves.
// The adapter daemon turns the records into JSON lines through the
// callback (or by reading events()).
//
//   log.SetCallback([](const ControlEvent& e) { EmitJsonLine(e); });
//
// The vector keeps at most max_events records; when full, the oldest half
// is dropped (the callback has seen every record).
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "robot/controller/claw_state.h"

namespace clawplan::claw_control {

// The controller's clock: Tick() and the commands take its time points, so
// a test drives it with a fake time.
using ControlClock = std::chrono::steady_clock;

enum class ControlEventKind {
  kCommand,          // Grasp / Release / EmergencyStop / ResetFault accepted
  kCommandRefused,   // ... refused; message says why
  kStateChange,      // from -> to
  kFault,            // fault raised; fault names it, cylinder says where
  kFaultCleared,     // a holding_degraded fault cleared (link back, reset)
  kReadFailed,       // a cylinder's reads started failing (first failure)
  kReadRecovered,    // a cylinder's reads are valid again
  kValve,            // a valve command sent (message: "inflate on")
  kIoCommandFailed,  // a valve or set-point command failed
};

const char* ControlEventKindName(ControlEventKind kind);

struct ControlEvent {
  ControlClock::time_point time;
  ControlEventKind kind = ControlEventKind::kCommand;
  ClawState from = ClawState::kIdle;  // state before (== to unless a change)
  ClawState to = ClawState::kIdle;    // state after
  FaultKind fault = FaultKind::kNone;
  int cylinder = -1;    // -1: not about one cylinder
  std::string message;  // "Grasp", "cylinder 2: ..."
};

class ControlEventLog {
 public:
  explicit ControlEventLog(std::size_t max_events = 10000)
      : max_events_(max_events < 2 ? 2 : max_events) {}

  // Runs synchronously inside Append(), on the controller's thread.
  void SetCallback(std::function<void(const ControlEvent&)> callback) {
    callback_ = std::move(callback);
  }

  void Append(ControlEvent event);

  const std::vector<ControlEvent>& events() const { return events_; }
  // Records appended since construction, including dropped ones.
  std::size_t total_appended() const { return total_; }

 private:
  std::size_t max_events_;
  std::vector<ControlEvent> events_;
  std::size_t total_ = 0;
  std::function<void(const ControlEvent&)> callback_;
};

}  // namespace clawplan::claw_control
