#include "robot/controller/control_event_log.h"

#include <utility>

namespace clawplan::claw_control {

const char* ControlEventKindName(ControlEventKind kind) {
  switch (kind) {
    case ControlEventKind::kCommand:
      return "command";
    case ControlEventKind::kCommandRefused:
      return "command_refused";
    case ControlEventKind::kStateChange:
      return "state_change";
    case ControlEventKind::kFault:
      return "fault";
    case ControlEventKind::kFaultCleared:
      return "fault_cleared";
    case ControlEventKind::kReadFailed:
      return "read_failed";
    case ControlEventKind::kReadRecovered:
      return "read_recovered";
    case ControlEventKind::kValve:
      return "valve";
    case ControlEventKind::kIoCommandFailed:
      return "io_command_failed";
  }
  return "unknown";
}

void ControlEventLog::Append(ControlEvent event) {
  ++total_;
  if (callback_) callback_(event);
  if (events_.size() >= max_events_) {
    events_.erase(events_.begin(), events_.begin() + static_cast<std::ptrdiff_t>(max_events_ / 2));
  }
  events_.push_back(std::move(event));
}

}  // namespace clawplan::claw_control
