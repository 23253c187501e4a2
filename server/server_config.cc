#include "server/server_config.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

#include "clawplan/number_text.h"

namespace clawplan::service {
namespace {

constexpr std::size_t kMaxPointsCeiling = 715'827'882;  // 3 * n fits a protobuf int size

struct FlagSpec {
  const char* name;        // without the leading "--"
  const char* value_name;  // empty for --help
  const char* help;
};

// The order of --help.
constexpr FlagSpec kFlags[] = {
    {"listen", "HOST:PORT", "address to listen on; port 0 picks a free one"},
    {"workers", "N", "analyses that run at once"},
    {"queue", "N", "requests that may wait for a worker; beyond: RESOURCE_EXHAUSTED"},
    {"threads-per-request", "N", "discriminator threads per analysis, 0 = all cores"},
    {"max-points", "N", "points per request, as received and after resampling"},
    {"tile-points", "N",
     "clouds of more points are discriminated in exact tiles of about N points, spread "
     "over the request's threads; 0 = never"},
    {"max-message-bytes", "N", "receive limit of one message, bytes"},
    {"token", "T", "bearer token every GraspPlanner call must carry"},
    {"token-file", "FILE", "read the token from FILE (trailing whitespace dropped)"},
    {"tls-cert", "FILE", "server certificate chain (PEM): serve TLS"},
    {"tls-key", "FILE", "server private key (PEM)"},
    {"tls-client-ca", "FILE", "CA (PEM) client certificates must chain to: mutual TLS"},
    {"log-level", "LEVEL", "trace, debug, info, warn, error, critical, off"},
    {"shutdown-grace-s", "S", "on SIGINT/SIGTERM, seconds in-flight calls get to finish"},
    {"stream-pending", "N", "StreamAnalyze: completed patches waiting per stream"},
    {"help", "", "print this text and exit"},
};

std::string EnvName(const std::string& flag) {
  std::string env = "CLAWPLAN_";
  for (char c : flag) env.push_back(c == '-' ? '_' : static_cast<char>(std::toupper(c)));
  return env;
}

const FlagSpec* FindFlag(const std::string& name) {
  for (const FlagSpec& f : kFlags) {
    if (name == f.name) return &f;
  }
  return nullptr;
}

// A raw setting and where it came from ("--workers" or "CLAWPLAN_WORKERS").
struct Raw {
  std::string value;
  std::string origin;
  bool from_flag = false;
};

Status ParseInt(const Raw& raw, long long lo, long long hi, long long& out) {
  const char* begin = raw.value.data();
  const char* end = begin + raw.value.size();
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (raw.value.empty() || ec != std::errc() || ptr != end) {
    return InvalidArgument(raw.origin + ": '" + raw.value + "' is not an integer");
  }
  if (v < lo || v > hi) {
    return InvalidArgument(raw.origin + ": " + raw.value + " is out of range [" +
                           std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  out = v;
  return Status::Ok();
}

Status ParseDouble(const Raw& raw, double lo, double hi, double& out) {
  const char* begin = raw.value.data();
  const char* end = begin + raw.value.size();
  double v = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (raw.value.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) {
    return InvalidArgument(raw.origin + ": '" + raw.value + "' is not a finite number");
  }
  if (v < lo || v > hi) {
    return InvalidArgument(raw.origin + ": " + raw.value + " is out of range [" + NumberText(lo) +
                           ", " + NumberText(hi) + "]");
  }
  out = v;
  return Status::Ok();
}

Status CheckListen(const Raw& raw) {
  const std::string& a = raw.value;
  const std::size_t colon = a.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == a.size()) {
    return InvalidArgument(raw.origin + ": '" + a + "' is not HOST:PORT");
  }
  const std::string host = a.substr(0, colon);
  if (host.front() == '[' && host.back() != ']') {
    return InvalidArgument(raw.origin + ": '" + a + "': unbalanced [ in the IPv6 host");
  }
  long long port = 0;
  return ParseInt(Raw{a.substr(colon + 1), raw.origin + " port", raw.from_flag}, 0, 65535, port);
}

int CoresOrOne(int cores) { return std::max(1, cores); }

}  // namespace

EnvLookup ProcessEnvironment() {
  return [](const char* name) -> const char* { return std::getenv(name); };
}

int DefaultMaxMessageBytes(std::size_t max_points) {
  const long double wanted = static_cast<long double>(max_points) * 24 + (1 << 20);
  const long double floor = 128 << 20;
  return static_cast<int>(std::min<long double>(std::max(wanted, floor), INT_MAX));
}

Result<ServerConfig> ParseServerConfig(const std::vector<std::string>& args, const EnvLookup& env,
                                       int cores) {
  cores = CoresOrOne(cores);
  std::map<std::string, Raw> raw;
  for (const FlagSpec& f : kFlags) {
    if (std::string(f.name) == "help") continue;
    const std::string var = EnvName(f.name);
    if (const char* v = env ? env(var.c_str()) : nullptr) raw[f.name] = Raw{v, var, false};
  }
  bool token_flag_seen = false;
  ServerConfig config;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      return InvalidArgument("unexpected argument '" + arg + "' (see --help)");
    }
    std::string name = arg.substr(2);
    std::optional<std::string> value;
    if (const std::size_t eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name.resize(eq);
    }
    const FlagSpec* spec = FindFlag(name);
    if (spec == nullptr) return InvalidArgument("unknown flag --" + name + " (see --help)");
    if (name == "help") {
      if (value) return InvalidArgument("--help takes no value");
      config.help = true;
      continue;
    }
    if (!value) {
      if (i + 1 >= args.size()) return InvalidArgument("--" + name + " needs a value");
      value = args[++i];
    }
    if (name == "token" || name == "token-file") {
      if (!token_flag_seen) {  // a flag of the pair overrides both variables
        raw.erase("token");
        raw.erase("token-file");
        token_flag_seen = true;
      }
    }
    raw[name] = Raw{*value, "--" + name, true};
  }
  if (config.help) return config;

  auto get = [&](const char* name) -> const Raw* {
    const auto it = raw.find(name);
    return it == raw.end() ? nullptr : &it->second;
  };
  long long n = 0;
  if (const Raw* r = get("listen")) {
    CLAWPLAN_RETURN_IF_ERROR(CheckListen(*r));
    config.listen = r->value;
  }
  config.workers = cores;
  if (const Raw* r = get("workers")) {
    CLAWPLAN_RETURN_IF_ERROR(ParseInt(*r, 1, 1024, n));
    config.workers = static_cast<int>(n);
  }
  config.queue = 2 * config.workers;
  if (const Raw* r = get("queue")) {
    CLAWPLAN_RETURN_IF_ERROR(ParseInt(*r, 0, 1'000'000, n));
    config.queue = static_cast<int>(n);
  }
  if (const Raw* r = get("threads-per-request")) {
    CLAWPLAN_RETURN_IF_ERROR(ParseInt(*r, 0, 1024, n));
    config.threads_per_request = static_cast<int>(n);
  }
  if (const Raw* r = get("max-points")) {
    CLAWPLAN_RETURN_IF_ERROR(ParseInt(*r, 3, static_cast<long long>(kMaxPointsCeiling), n));
    config.max_points = static_cast<std::size_t>(n);
  }
  if (const Raw* r = get("tile-points")) {
    CLAWPLAN_RETURN_IF_ERROR(ParseInt(*r, 0, static_cast<long long>(kMaxPointsCeiling), n));
    if (n > 0 && n < 16) {
      return InvalidArgument(r->origin + ": " + r->value +
                             " is too small a tile (0 = never tile, else at least 16)");
    }
    config.tile_points = static_cast<std::size_t>(n);
  }
  config.max_message_bytes = DefaultMaxMessageBytes(config.max_points);
  if (const Raw* r = get("max-message-bytes")) {
    CLAWPLAN_RETURN_IF_ERROR(ParseInt(*r, 1024, INT_MAX, n));
    config.max_message_bytes = static_cast<int>(n);
  }
  const Raw* token = get("token");
  const Raw* token_file = get("token-file");
  if (token && token_file) {
    return InvalidArgument(token->origin + " and " + token_file->origin +
                           ": give the token or a file holding it, not both");
  }
  if (token) {
    if (token->value.empty()) return InvalidArgument(token->origin + ": the token is empty");
    config.token = token->value;
  }
  if (token_file) {
    if (token_file->value.empty()) return InvalidArgument(token_file->origin + ": empty path");
    config.token_file = token_file->value;
  }
  if (const Raw* r = get("tls-cert")) config.tls_cert = r->value;
  if (const Raw* r = get("tls-key")) config.tls_key = r->value;
  if (const Raw* r = get("tls-client-ca")) config.tls_client_ca = r->value;
  if (config.tls_cert.empty() != config.tls_key.empty()) {
    return InvalidArgument("--tls-cert and --tls-key go together (one of them is missing)");
  }
  if (!config.tls_client_ca.empty() && config.tls_cert.empty()) {
    return InvalidArgument("--tls-client-ca needs --tls-cert and --tls-key (mutual TLS)");
  }
  if (const Raw* r = get("log-level")) {
    static const std::set<std::string> kLevels = {"trace", "debug",    "info", "warn",
                                                  "error", "critical", "off"};
    if (kLevels.count(r->value) == 0) {
      return InvalidArgument(r->origin + ": unknown level '" + r->value +
                             "' (trace, debug, info, warn, error, critical, off)");
    }
    config.log_level = r->value;
  }
  if (const Raw* r = get("shutdown-grace-s")) {
    CLAWPLAN_RETURN_IF_ERROR(ParseDouble(*r, 0, 3600, config.shutdown_grace_s));
  }
  if (const Raw* r = get("stream-pending")) {
    CLAWPLAN_RETURN_IF_ERROR(ParseInt(*r, 1, 64, n));
    config.stream_pending = static_cast<int>(n);
  }
  return config;
}

std::string Usage(int cores) {
  cores = CoresOrOne(cores);
  const ServerConfig d;
  const std::map<std::string, std::string> defaults = {
      {"listen", d.listen},
      {"workers", std::to_string(cores) + " (the cores)"},
      {"queue", std::to_string(2 * cores) + " (2 * workers)"},
      {"threads-per-request", "0"},
      {"max-points", std::to_string(d.max_points)},
      {"tile-points", std::to_string(d.tile_points)},
      {"max-message-bytes", std::to_string(DefaultMaxMessageBytes(d.max_points)) +
                                " (max(128 MiB, 24 * max-points + 1 MiB))"},
      {"token", "none: no authentication"},
      {"token-file", "none"},
      {"tls-cert", "none: plaintext"},
      {"tls-key", "none"},
      {"tls-client-ca", "none: client certificates not requested"},
      {"log-level", d.log_level},
      {"shutdown-grace-s", NumberText(d.shutdown_grace_s)},
      {"stream-pending", std::to_string(d.stream_pending)},
  };
  std::string out =
      "usage: grasp_server [--flag VALUE | --flag=VALUE]...\n"
      "\n"
      "Serves grasp.v1.GraspPlanner (Analyze, StreamAnalyze, GetServerInfo), the\n"
      "standard health service grpc.health.v1.Health and server reflection.\n"
      "Prints 'listening on HOST:PORT' (the bound port) as its first stdout line;\n"
      "logs go to stderr. Each flag may also come from the environment variable\n"
      "shown; the flag wins.\n\n";
  for (const FlagSpec& f : kFlags) {
    std::string head = std::string("  --") + f.name;
    if (*f.value_name) head += std::string(" ") + f.value_name;
    out += head;
    out += std::string(head.size() < 30 ? 30 - head.size() : 1, ' ');
    out += f.help;
    out += "\n";
    if (std::string(f.name) != "help") {
      out += std::string(32, ' ') + "env " + EnvName(f.name) + ", default " + defaults.at(f.name) +
             "\n";
    }
  }
  out +=
      "\nWith a token, every GraspPlanner call needs the metadata\n"
      "'authorization: Bearer TOKEN' (else UNAUTHENTICATED); the health and\n"
      "reflection services stay open. Prefer --token-file: a --token value is\n"
      "visible to other users in the process list.\n"
      "\nSIGINT/SIGTERM: stop accepting calls, report NOT_SERVING, let in-flight\n"
      "calls finish for up to --shutdown-grace-s, then cancel them and exit 0; a\n"
      "second signal cancels them at once.\n"
      "\nExit codes: 0 after a clean shutdown (and for --help), 1 the server could\n"
      "not start (address in use, TLS material rejected), 2 a bad flag, value or\n"
      "unreadable file.\n";
  return out;
}

}  // namespace clawplan::service
