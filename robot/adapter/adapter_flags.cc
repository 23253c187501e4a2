#include "robot/adapter/adapter_flags.h"

#include <cmath>
#include <cstddef>

#include "flags/client_connection.h"
#include "flags/flag_parser.h"
#include "flags/flag_values.h"

namespace clawplan::adapter {
namespace {

constexpr const char* kSynopsis =
    "usage: claw_adapter --server HOST:PORT --modbus HOST:PORT --scans FILE|DIR|-\n"
    "                    [--token-file F] [--tls] [--tls-ca F] [--tls-cert F --tls-key F]\n"
    "                    [--rate HZ] [--claw FILE.json] [--units m|mm|um]\n"
    "                    [--tick-ms MS] [--top K] [--position-step M] [--min-separation M]\n"
    "                    [--modbus-unit ID] [--modbus-timeout-ms MS]\n"
    "Events on stdout, commands on stdin, one JSON object per line (PROTOCOL.md).\n";

constexpr const char* kExitCodes =
    "Exit codes: 0 after stdin closed, 1 internal error, 2 usage (a bad flag or value),\n"
    "3 a missing or unusable --claw file or --scans path.\n";

flags::FlagParser MakeParser() {
  flags::FlagParser p;
  p.AddValue("server", "HOST:PORT", "grasp_server address; required");
  p.AddValue("modbus", "HOST:PORT", "the claw's valve controller, Modbus TCP; required");
  p.AddValue("scans", "FILE|DIR|-", "a scan file, a directory of scans, or - (paths on stdin)");
  p.AddValue("rate", "HZ", "at most this many scans per second, (0, 1000] (default 1)");
  p.AddValue("claw", "FILE.json", "claw model sent with every patch (default: the paper's)");
  p.AddValue("units", "m|mm|um", "unit of the scan files' coordinates (default m)");
  p.AddValue("tick-ms", "MS", "controller period, 1..1000 ms (default 20)");
  p.AddValue("top", "K", "poses the planner ranks, 1..100 (default 1)");
  p.AddValue("position-step", "M", "pose search grid step, metres (default: the server's)");
  p.AddValue("min-separation", "M", "pose separation, metres (default: the server's)");
  p.AddValue("modbus-unit", "ID", "Modbus unit id, 1..247 (default 1)");
  p.AddValue("modbus-timeout-ms", "MS", "Modbus reply timeout, 1..60000 ms (default 200)");
  p.AddSwitch("help", "this text");
  flags::AddClientConnectionFlags(p);
  return p;
}

// A whole-number flag in [min, max], checked as text before the conversion.
Status WholeFlag(const flags::FlagParser& p, const std::string& flag, std::size_t min,
                 std::size_t max, int* out) {
  std::optional<std::string> text = p.Get(flag);
  if (!text) return Status::Ok();
  Result<std::size_t> v = flags::ParseCountFlag(flag, *text, min, max);
  if (!v.ok()) return v.status();
  *out = static_cast<int>(*v);
  return Status::Ok();
}

Status ModbusAddress(const std::string& text, ClawAdapter::Options* o) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    return InvalidArgument("--modbus: expected HOST:PORT (got '" + text + "')");
  }
  Result<std::size_t> port = flags::ParseCountFlag("modbus", text.substr(colon + 1), 1, 65535);
  if (!port.ok()) {
    return InvalidArgument(
        "--modbus: expected HOST:PORT with PORT a whole number in 1..65535 (got '" + text + "')");
  }
  o->modbus_host = text.substr(0, colon);
  o->modbus_port = static_cast<int>(*port);
  return Status::Ok();
}

}  // namespace

bool AdapterHelpRequested(const std::vector<std::string>& args) {
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") return true;
  }
  return false;
}

std::string AdapterUsage() { return std::string(kSynopsis) + MakeParser().Help() + kExitCodes; }

Result<ClawAdapter::Options> ParseAdapterFlags(const std::vector<std::string>& args) {
  flags::FlagParser p = MakeParser();
  CLAWPLAN_RETURN_IF_ERROR(p.Parse(args));
  if (!p.positional().empty()) {
    return InvalidArgument("unexpected argument '" + p.positional().front() + "'");
  }
  ClawAdapter::Options o;
  auto required = [&p](const std::string& flag) -> Result<std::string> {
    std::optional<std::string> v = p.Get(flag);
    if (!v || v->empty()) return InvalidArgument("--" + flag + " is required");
    return *v;
  };
  Result<std::string> server = required("server");
  if (!server.ok()) return server.status();
  o.server = *server;
  Result<flags::ClientConnection> c = flags::ReadClientConnection(p);
  if (!c.ok()) return InvalidArgument(c.status().message());
  o.token = c->token;
  o.tls = c->tls;
  o.tls_ca_file = c->tls_root_ca_file;
  o.tls_client_cert_file = c->tls_client_cert_file;
  o.tls_client_key_file = c->tls_client_key_file;
  o.tls_server_name = c->tls_server_name;
  Result<std::string> modbus = required("modbus");
  if (!modbus.ok()) return modbus.status();
  CLAWPLAN_RETURN_IF_ERROR(ModbusAddress(*modbus, &o));
  Result<std::string> scans = required("scans");
  if (!scans.ok()) return scans.status();
  o.scans = *scans;
  o.claw_file = p.Get("claw").value_or("");

  if (std::optional<std::string> text = p.Get("units")) {
    Result<LengthUnit> units = ParseLengthUnit(*text);
    if (!units.ok()) return InvalidArgument("--units: " + units.status().message());
    o.units = *units;
  }
  if (std::optional<std::string> text = p.Get("rate")) {
    Result<double> rate = flags::ParseNumberFlag("rate", *text);
    if (!rate.ok()) return rate.status();
    if (!(*rate > 0.0 && *rate <= 1000.0)) {
      return InvalidArgument("--rate: expected a number in (0, 1000] (got '" + *text + "')");
    }
    o.rate_hz = *rate;
  }
  int tick_ms = static_cast<int>(o.tick_period.count());
  CLAWPLAN_RETURN_IF_ERROR(WholeFlag(p, "tick-ms", 1, 1000, &tick_ms));
  o.tick_period = std::chrono::milliseconds(tick_ms);
  CLAWPLAN_RETURN_IF_ERROR(WholeFlag(p, "top", 1, 100, &o.top));
  CLAWPLAN_RETURN_IF_ERROR(WholeFlag(p, "modbus-unit", 1, 247, &o.modbus_unit));
  int timeout_ms = static_cast<int>(o.modbus_timeout.count());
  CLAWPLAN_RETURN_IF_ERROR(WholeFlag(p, "modbus-timeout-ms", 1, 60000, &timeout_ms));
  o.modbus_timeout = std::chrono::milliseconds(timeout_ms);

  if (std::optional<std::string> text = p.Get("position-step")) {
    Result<double> step = flags::ParseLengthFlag("position-step", *text);
    if (!step.ok()) return step.status();
    if (!(std::isfinite(*step) && *step > 0.0)) {
      return InvalidArgument("--position-step: expected a length > 0 (got '" + *text + "')");
    }
    o.position_step_m = *step;
  }
  if (std::optional<std::string> text = p.Get("min-separation")) {
    Result<double> sep = flags::ParseLengthFlag("min-separation", *text);
    if (!sep.ok()) return sep.status();
    if (!(std::isfinite(*sep) && *sep >= 0.0)) {
      return InvalidArgument("--min-separation: expected a length >= 0 (got '" + *text + "')");
    }
    o.min_separation_m = *sep;
  }
  return o;
}

}  // namespace clawplan::adapter
