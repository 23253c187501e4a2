// PipeProcess: a child process with its stdin and stdout on pipes (stderr
// to a file), for tests that talk to a daemon line by line.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace clawplan::testing {

class PipeProcess {
 public:
  // Starts argv[0] with argv (execv, no shell); stderr goes to `stderr_path`
  // ("" = inherit).
  PipeProcess(const std::vector<std::string>& argv, const std::string& stderr_path = "");
  ~PipeProcess();  // SIGKILL and reap if still running
  PipeProcess(const PipeProcess&) = delete;
  PipeProcess& operator=(const PipeProcess&) = delete;

  bool ok() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }

  bool WriteLine(const std::string& line);
  void CloseStdin();
  // The next stdout line (without '\n'); nullopt on timeout or EOF.
  std::optional<std::string> ReadLine(std::chrono::milliseconds timeout);
  // Sends `signal`, waits up to `timeout`; waitpid status, -1 on timeout.
  int SignalAndWait(int signal, std::chrono::milliseconds timeout);
  // Waits for exit without signalling; -1 on timeout.
  int Wait(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int in_fd_ = -1;
  int out_fd_ = -1;
  bool eof_ = false;
  std::string buffer_;
};

}  // namespace clawplan::testing
