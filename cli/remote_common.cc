#include "cli/remote_common.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "clawplan/number_text.h"
#include "clawplan/units.h"
#include "flags/client_connection.h"
#include "flags/environment.h"
#include "flags/flag_values.h"

namespace clawplan::cli {
namespace {

// Seconds as printf's "%g" writes them.
std::string Seconds(double s) { return NumberTextDigits(s, 6); }

}  // namespace

bool WantsServer(const std::vector<std::string>& args) {
  bool local = false;
  for (const std::string& a : args) {
    if (a == "--server" || a.rfind("--server=", 0) == 0) return true;
    if (a == "--local") local = true;
  }
  const char* env = flags::ProcessEnvironment()("CLAWPLAN_SERVER");
  return !local && env != nullptr && *env != '\0';
}

void AddConnectionFlags(flags::FlagParser& f, double default_deadline_s, int default_attempts) {
  f.AddValue("server", "HOST:PORT", "address of the grasp_server");
  f.AddValue("token", "T", "bearer token (sent as 'authorization: Bearer T'; prefer --token-file)");
  flags::AddClientConnectionFlags(f);
  f.AddValue("deadline-s", "S",
             "total time of a call, retries included, seconds; 0 = none (default " +
                 Seconds(default_deadline_s) + ")");
  f.AddValue("attempts", "N",
             "attempts per call, retrying UNAVAILABLE and a busy server's RESOURCE_EXHAUSTED "
             "(after the delay it advises, else exponential backoff; default " +
                 std::to_string(default_attempts) + ")");
}

Result<client::ClientOptions> ParseConnectionFlags(const flags::FlagParser& f,
                                                   double default_deadline_s,
                                                   int default_attempts) {
  client::ClientOptions o;
  const std::optional<std::string> server = f.Get("server");
  if (!server || server->empty()) {
    return InvalidArgument("--server HOST:PORT (or CLAWPLAN_SERVER) is required");
  }
  o.address = *server;
  if (auto t = f.Get("token")) {
    if (t->empty()) return InvalidArgument("--token: empty value");
    o.token = *t;
  }
  Result<flags::ClientConnection> c = flags::ReadClientConnection(f, f.Has("token"));
  if (!c.ok()) return c.status();
  if (!c->token.empty()) o.token = c->token;
  o.tls = c->tls;
  o.tls_root_ca_file = c->tls_root_ca_file;
  o.tls_client_cert_file = c->tls_client_cert_file;
  o.tls_client_key_file = c->tls_client_key_file;
  o.tls_server_name = c->tls_server_name;
  double deadline_s = default_deadline_s;
  if (auto v = f.Get("deadline-s")) {
    Result<double> d = ParseNumber(*v, "--deadline-s");
    if (!d.ok()) return d.status();
    if (*d < 0 || *d > 1e7) {
      return InvalidArgument("--deadline-s must be in [0, 1e7] seconds (got '" + *v + "')");
    }
    deadline_s = *d;
  }
  o.deadline = std::chrono::milliseconds(static_cast<std::int64_t>(std::llround(deadline_s * 1e3)));
  if (deadline_s > 0 && o.deadline.count() == 0) o.deadline = std::chrono::milliseconds(1);
  o.max_attempts = default_attempts;
  if (auto v = f.Get("attempts")) {
    Result<std::size_t> n = flags::ParseCountFlag("attempts", *v, 1, 1000);
    if (!n.ok()) return n.status();
    o.max_attempts = static_cast<int>(*n);
  }
  return o;
}

std::string ServerError(const client::ClientOptions& options, const Status& status) {
  switch (status.code()) {
    case StatusCode::kUnavailable:
      return OneLine("cannot reach server " + options.address + ": " + status.message());
    case StatusCode::kDeadlineExceeded:
      return OneLine("server " + options.address + ": no answer within the deadline of " +
                     Seconds(options.deadline.count() / 1e3) +
                     " s (--deadline-s): " + status.message());
    default:
      return OneLine("server " + options.address + ": " + status.message());
  }
}

}  // namespace clawplan::cli
