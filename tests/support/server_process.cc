#include "support/server_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

namespace clawplan::test_support {

ServerProcess::ServerProcess(const std::string& binary, const std::vector<std::string>& args,
                             std::chrono::milliseconds startup) {
  char log_template[] = "/tmp/grasp_server_log_XXXXXX";
  const int log_fd = mkstemp(log_template);
  log_path_ = log_template;
  int out[2];
  if (log_fd < 0 || pipe(out) != 0) {
    error_ = "cannot create pipes for the server";
    return;
  }
  std::vector<std::string> argv_s = {binary, "--listen", "127.0.0.1:0"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  pid_ = fork();
  if (pid_ == 0) {
    dup2(out[1], STDOUT_FILENO);
    dup2(log_fd, STDERR_FILENO);
    close(out[0]);
    close(out[1]);
    std::vector<char*> argv;
    for (std::string& s : argv_s) argv.push_back(s.data());
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    std::fprintf(stderr, "execv %s: %s\n", binary.c_str(), std::strerror(errno));
    _exit(127);
  }
  close(out[1]);
  close(log_fd);
  // Read the first line (and the metrics line) with a deadline.
  fcntl(out[0], F_SETFL, O_NONBLOCK);
  const auto deadline = std::chrono::steady_clock::now() + startup;
  auto read_line = [&] {
    std::string line;
    while (std::chrono::steady_clock::now() < deadline) {
      char c;
      const ssize_t n = read(out[0], &c, 1);
      if (n == 1) {
        if (c == '\n') break;
        line.push_back(c);
        continue;
      }
      if (n == 0) break;  // the server exited
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return line;
  };
  const std::string line = read_line();
  const bool metrics = std::find(args.begin(), args.end(), "--metrics-listen") != args.end();
  const std::string metrics_line = metrics && !reaped_ ? read_line() : "";
  close(out[0]);
  const std::string prefix = "listening on ";
  if (line.compare(0, prefix.size(), prefix) != 0) {
    error_ =
        "grasp_server did not report its address (first line: '" + line + "'); stderr:\n" + Logs();
    return;
  }
  if (metrics) {
    // "metrics on http://HOST:PORT/metrics"
    const std::string head = "metrics on http://", tail = "/metrics";
    const bool shaped =
        metrics_line.compare(0, head.size(), head) == 0 &&
        metrics_line.size() > head.size() + tail.size() &&
        metrics_line.compare(metrics_line.size() - tail.size(), tail.size(), tail) == 0;
    if (!shaped) {
      error_ = "grasp_server did not report its metrics address (second line: '" + metrics_line +
               "'); stderr:\n" + Logs();
      return;
    }
    metrics_address_ =
        metrics_line.substr(head.size(), metrics_line.size() - head.size() - tail.size());
  }
  address_ = line.substr(prefix.size());
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0 && !reaped_) SignalAndWait(SIGTERM, std::chrono::seconds(10));
  if (!log_path_.empty()) unlink(log_path_.c_str());
}

int ServerProcess::SignalAndWait(int signal, std::chrono::milliseconds timeout) {
  if (pid_ <= 0 || reaped_) return -1;
  kill(pid_, signal);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      reaped_ = true;
      return status;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid_, SIGKILL);
  waitpid(pid_, &status, 0);
  reaped_ = true;
  return -1;
}

std::string ServerProcess::Logs() const {
  std::ifstream in(log_path_);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace clawplan::test_support
