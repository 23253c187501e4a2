#include "server/shutdown_signal.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

namespace clawplan::service {
namespace {

// The write end the handler uses; -1 when no instance is installed.
std::atomic<int> g_signal_fd{-1};

extern "C" void OnShutdownSignal(int signo) {
  const int saved_errno = errno;
  const int fd = g_signal_fd.load(std::memory_order_relaxed);
  if (fd >= 0) {
    const unsigned char byte = static_cast<unsigned char>(signo);
    [[maybe_unused]] const ssize_t n = write(fd, &byte, 1);  // non-blocking; a full pipe drops it
  }
  errno = saved_errno;
}

Status Errno(const std::string& what) { return Internal(what + ": " + std::strerror(errno)); }

}  // namespace

Status ShutdownSignal::Install() {
  if (installed_ || g_signal_fd.load() >= 0) {
    return Internal("ShutdownSignal: a handler is already installed");
  }
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return Errno("pipe2");
  read_fd_ = fds[0];
  write_fd_ = fds[1];
  if (fcntl(write_fd_, F_SETFL, O_NONBLOCK) != 0) return Errno("fcntl(O_NONBLOCK)");
  g_signal_fd.store(write_fd_);
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = OnShutdownSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  if (sigaction(SIGINT, &action, nullptr) != 0) return Errno("sigaction(SIGINT)");
  if (sigaction(SIGTERM, &action, nullptr) != 0) return Errno("sigaction(SIGTERM)");
  installed_ = true;
  return Status::Ok();
}

int ShutdownSignal::Wait() {
  while (true) {
    unsigned char byte = 0;
    const ssize_t n = read(read_fd_, &byte, 1);
    if (n == 1) return byte;
    if (n < 0 && errno == EINTR) continue;
    return 0;  // closed or broken: treat as a wake-up
  }
}

void ShutdownSignal::Wake() {
  const unsigned char byte = 0;
  [[maybe_unused]] const ssize_t n = write(write_fd_, &byte, 1);
}

ShutdownSignal::~ShutdownSignal() {
  if (installed_) {
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    g_signal_fd.store(-1);
  } else if (write_fd_ >= 0 && g_signal_fd.load() == write_fd_) {
    g_signal_fd.store(-1);
  }
  if (read_fd_ >= 0) close(read_fd_);
  if (write_fd_ >= 0) close(write_fd_);
}

}  // namespace clawplan::service
