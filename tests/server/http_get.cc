#include "http_get.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace clawplan::test_support {

HttpResponse HttpGet(const std::string& address, const std::string& path,
                     std::chrono::milliseconds timeout) {
  HttpResponse r;
  const std::size_t colon = address.rfind(':');
  sockaddr_in to{};
  to.sin_family = AF_INET;
  if (colon == std::string::npos ||
      inet_pton(AF_INET, address.substr(0, colon).c_str(), &to.sin_addr) != 1) {
    r.error = "not IPV4:PORT: " + address;
    return r;
  }
  to.sin_port = htons(static_cast<std::uint16_t>(std::stoi(address.substr(colon + 1))));
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0 || connect(fd, reinterpret_cast<const sockaddr*>(&to), sizeof to) != 0) {
    r.error = "connect " + address + ": " + std::strerror(errno);
    if (fd >= 0) close(fd);
    return r;
  }
  const std::string request = "GET " + path + " HTTP/1.0\r\nHost: " + address + "\r\n\r\n";
  if (send(fd, request.data(), request.size(), MSG_NOSIGNAL) !=
      static_cast<ssize_t>(request.size())) {
    r.error = std::string("send: ") + std::strerror(errno);
    close(fd);
    return r;
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::string raw;
  char buffer[65536];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd p{fd, POLLIN, 0};
    if (left.count() <= 0 || poll(&p, 1, static_cast<int>(left.count())) <= 0) {
      r.error = "no complete answer within the timeout";
      close(fd);
      return r;
    }
    const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // closed: HTTP/1.0 ends the body so
    raw.append(buffer, static_cast<std::size_t>(n));
  }
  close(fd);
  const std::size_t end = raw.find("\r\n\r\n");
  if (raw.compare(0, 9, "HTTP/1.1 ") != 0 && raw.compare(0, 9, "HTTP/1.0 ") != 0) {
    r.error = "not an HTTP answer: '" + raw.substr(0, 80) + "'";
    return r;
  }
  r.headers = raw.substr(0, end);
  r.body = end == std::string::npos ? "" : raw.substr(end + 4);
  r.status = std::atoi(raw.c_str() + 9);
  return r;
}

}  // namespace clawplan::test_support
