// MetricsEndpoint: a small HTTP server (prometheus-cpp's Exposer, on
// civetweb) that answers GET /metrics with a ServiceMetrics in the
// Prometheus text format, on its own address apart from the gRPC port.
// prometheus-cpp adds its own families to that page: exposer_scrapes_total,
// exposer_transferred_bytes_total and exposer_request_latencies (a summary
// in microseconds, its quantiles NaN before the first scrape).
// Every other path is 404. It has no TLS and no authentication: the
// metrics are meant for a cluster-internal port that only the monitoring
// reaches (README: keep it off public interfaces). They carry no request
// content, no peer and no token.
//
// Two threads answer scrapes; a client that sends nothing for 10 s is
// dropped, so slow clients cannot hold them.
#pragma once

#include <memory>
#include <string>

#include "clawplan/status.h"
#include "server/service_metrics.h"

namespace prometheus {
class Exposer;
}  // namespace prometheus

namespace clawplan::service {

class MetricsEndpoint {
 public:
  // Serves `metrics` on `listen`, HOST:PORT as --metrics-listen takes it
  // (PORT 0: a free port, see port()). HOST is an IPv4 address or a name
  // that resolves to one: Debian 12's civetweb is built without IPv6.
  // `metrics` must outlive the endpoint. UNAVAILABLE, naming --metrics-listen
  // and why ("Address already in use", an IPv6 or unresolvable host), when
  // the address cannot be served.
  static Result<std::unique_ptr<MetricsEndpoint>> Start(const std::string& listen,
                                                        const ServiceMetrics& metrics);

  // Stops serving (a scrape in progress is finished first).
  ~MetricsEndpoint();
  MetricsEndpoint(const MetricsEndpoint&) = delete;
  MetricsEndpoint& operator=(const MetricsEndpoint&) = delete;

  // The port bound, and `listen` with it ("127.0.0.1:PORT").
  int port() const { return port_; }
  const std::string& address() const { return address_; }

 private:
  MetricsEndpoint() = default;

  std::unique_ptr<prometheus::Exposer> exposer_;
  int port_ = 0;
  std::string address_;
};

}  // namespace clawplan::service
