#include "server/metrics_endpoint.h"

#include <CivetServer.h>
#include <netdb.h>
#include <prometheus/exposer.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "server/log_line.h"

namespace clawplan::service {
namespace {

// civetweb's messages while one thread starts an endpoint (the reason a
// port cannot be bound), null elsewhere.
thread_local std::vector<std::string>* start_messages = nullptr;

// civetweb's log hook: during Start the messages are kept for the error;
// later ones (a scraper's broken request) go to the server's log, quoted,
// since a client chose part of them. Non-zero: civetweb prints nothing.
int OnCivetMessage(const mg_connection* /*conn*/, const char* message) {
  if (start_messages != nullptr) {
    start_messages->push_back(message);
  } else {
    LogWarn(LogLine().Plain("metrics", "error").Quoted("message", message));
  }
  return 1;
}

const CivetCallbacks& Callbacks() {
  static const CivetCallbacks callbacks = [] {
    CivetCallbacks c;
    c.log_message = OnCivetMessage;
    return c;
  }();
  return callbacks;
}

// Bit 8 of mg_check_feature: civetweb was built with IPv6 (Debian 12's is not).
constexpr unsigned kCivetIpv6 = 8;

// Opens and at once closes a TCP connection to `host`:`port` (0.0.0.0:
// loopback); errors are ignored.
void Knock(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string name = host == "0.0.0.0" ? "127.0.0.1" : host;
  if (getaddrinfo(name.c_str(), std::to_string(port).c_str(), &hints, &found) != 0) return;
  const int fd = socket(found->ai_family, found->ai_socktype, found->ai_protocol);
  if (fd >= 0) {
    connect(fd, found->ai_addr, found->ai_addrlen);
    close(fd);
  }
  freeaddrinfo(found);
}

}  // namespace

Result<std::unique_ptr<MetricsEndpoint>> MetricsEndpoint::Start(const std::string& listen,
                                                                const ServiceMetrics& metrics) {
  const std::string where = "--metrics-listen: cannot serve metrics on " + listen + ": ";
  if (!listen.empty() && listen.front() == '[' && mg_check_feature(kCivetIpv6) == 0) {
    return Status(StatusCode::kUnavailable,
                  where +
                      "IPv6 addresses are not supported (the civetweb library is built "
                      "without IPv6); give an IPv4 address, e.g. 0.0.0.0 for every interface");
  }
  std::unique_ptr<MetricsEndpoint> endpoint(new MetricsEndpoint());
  std::vector<std::string> messages;
  start_messages = &messages;
  try {
    endpoint->exposer_ = std::make_unique<prometheus::Exposer>(
        std::vector<std::string>{"listening_ports", listen, "num_threads", "2",
                                 "request_timeout_ms", "10000"},
        &Callbacks());
  } catch (const std::exception& e) {
    start_messages = nullptr;
    // civetweb's first message says why ("cannot bind to ...: 98 (Address
    // already in use)"); the exception only that it failed.
    return Status(StatusCode::kUnavailable, where + (messages.empty() ? e.what() : messages[0]));
  }
  start_messages = nullptr;
  const std::vector<int> ports = endpoint->exposer_->GetListeningPorts();
  if (ports.empty() || ports[0] <= 0) {
    return Status(StatusCode::kUnavailable, where + "no port was bound");
  }
  endpoint->port_ = ports[0];
  endpoint->address_ = listen.substr(0, listen.rfind(':')) + ":" + std::to_string(ports[0]);
  endpoint->exposer_->RegisterCollectable(metrics.collectable());
  return endpoint;
}

MetricsEndpoint::~MetricsEndpoint() {
  // civetweb's listener waits for connections in 2 s polls and looks at its
  // stop flag between them, so stopping would take up to 2 s (and delay the
  // server's exit). Connections it accepts wake it: knock until it is gone.
  // Each knock closes at once, so no worker waits on it.
  std::atomic<bool> stopped{false};
  const std::string host = address_.substr(0, address_.rfind(':'));
  std::thread knocker([&] {
    while (!stopped.load()) {
      Knock(host, port_);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  exposer_.reset();
  stopped.store(true);
  knocker.join();
}

}  // namespace clawplan::service
