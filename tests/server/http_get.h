// HttpGet: one plain HTTP/1.0 GET over a socket, enough for the tests to
// scrape grasp_server's /metrics without an HTTP library.
#pragma once

#include <chrono>
#include <string>

namespace clawplan::test_support {

struct HttpResponse {
  int status = 0;       // 200, 404, ...; 0 when no answer could be read
  std::string headers;  // the status line and the headers, as sent
  std::string body;
  std::string error;  // why status is 0 (connect failed, timeout, ...)
};

// GET `path` from `address` ("127.0.0.1:PORT", an IPv4 address), reading
// until the server closes the connection or `timeout` passes.
HttpResponse HttpGet(const std::string& address, const std::string& path,
                     std::chrono::milliseconds timeout = std::chrono::seconds(10));

}  // namespace clawplan::test_support
