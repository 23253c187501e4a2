// ServerProcess: a real grasp_server started by a test on a free loopback
// port and stopped (SIGTERM, then SIGKILL after a grace period) when the
// object goes away. The server is asked for port 0 and reports the port it
// bound on its first stdout line: "listening on 127.0.0.1:PORT". With
// "--metrics-listen" among the arguments it also reads the second line,
// "metrics on http://HOST:PORT/metrics" (metrics_address()).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace clawplan::test_support {

class ServerProcess {
 public:
  // Starts `binary` with `--listen 127.0.0.1:0` and `args`, waits up to
  // `startup` for the "listening on" line. On failure address() is empty
  // and error() says why (the server's stderr included).
  ServerProcess(const std::string& binary, const std::vector<std::string>& args,
                std::chrono::milliseconds startup = std::chrono::seconds(20));
  ~ServerProcess();

  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  bool ok() const { return !address_.empty(); }
  const std::string& address() const { return address_; }  // "127.0.0.1:PORT"
  // "HOST:PORT" of /metrics; empty without --metrics-listen.
  const std::string& metrics_address() const { return metrics_address_; }
  const std::string& error() const { return error_; }
  pid_t pid() const { return pid_; }

  // Sends `signal` (e.g. SIGTERM) and waits up to `timeout` for the exit.
  // Returns the exit status as from waitpid (-1 on timeout: then it kills).
  int SignalAndWait(int signal, std::chrono::milliseconds timeout);

  // Everything the server wrote to stderr so far (its logs).
  std::string Logs() const;

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  std::string address_;
  std::string metrics_address_;
  std::string error_;
  std::string log_path_;
};

}  // namespace clawplan::test_support
