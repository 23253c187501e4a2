// ShutdownSignal: SIGINT / SIGTERM delivered to a thread, the safe way.
//
// The signal handler only write()s the signal number to a self-pipe (an
// async-signal-safe call); a normal thread blocks in Wait() and does the
// real work (gRPC's Shutdown is not async-signal-safe). One instance per
// process.
#pragma once

#include "clawplan/status.h"

namespace clawplan::service {

class ShutdownSignal {
 public:
  ShutdownSignal() = default;
  ~ShutdownSignal();  // restores the default dispositions, closes the pipe
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  // Creates the pipe and installs the handlers for SIGINT and SIGTERM.
  // INTERNAL (with errno's text) if either fails or another instance is
  // installed.
  Status Install();

  // Blocks until a signal arrives (returns its number) or Wake() is called
  // (returns 0).
  int Wait();

  // Makes one pending or future Wait() return 0. Thread-safe.
  void Wake();

 private:
  int read_fd_ = -1;
  int write_fd_ = -1;
  bool installed_ = false;
};

}  // namespace clawplan::service
