#include "server/server_config.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <map>
#include <optional>
#include <set>

#include "clawplan/number_text.h"
#include "flags/flag_parser.h"
#include "flags/flag_values.h"

namespace clawplan::service {
namespace {

using flags::FlagParser;
using flags::ValueSource;

constexpr std::size_t kMaxPointsCeiling = 715'827'882;  // 3 * n fits a protobuf int size
constexpr std::size_t kMinTilePoints = 16;

struct FlagSpec {
  const char* name;        // without the leading "--"
  const char* value_name;  // empty for --help, the one switch
  const char* help;
};

// The order of --help. Every value flag is bound to its variable (EnvName).
constexpr FlagSpec kFlags[] = {
    {"listen", "HOST:PORT", "address to listen on; port 0 picks a free one"},
    {"compute-threads", "N",
     "compute threads all analyses share: one per running analysis, the rest lent to "
     "their parallel loops"},
    {"compute-nice", "N",
     "niceness of the compute threads (0..19), so that the network threads preempt them"},
    {"workers", "N", "analyses that run at once"},
    {"queue", "N", "requests that may wait for a worker; beyond: RESOURCE_EXHAUSTED"},
    {"threads-per-request", "N",
     "most threads one analysis may use, 0 = all compute threads (as many as are free)"},
    {"max-points", "N", "points per request, as received and after resampling"},
    {"tile-points", "N",
     "clouds of more points are discriminated in exact tiles of about N points, one after "
     "another on the compute threads; 0 = never"},
    {"max-message-bytes", "N", "receive limit of one message, bytes"},
    {"token", "T", "bearer token every GraspPlanner call must carry (trailing whitespace dropped)"},
    {"token-file", "FILE",
     "read the token from FILE (the token alone, whitespace around it dropped)"},
    {"tls-cert", "FILE", "server certificate chain (PEM): serve TLS"},
    {"tls-key", "FILE", "server private key (PEM)"},
    {"tls-client-ca", "FILE", "CA (PEM) client certificates must chain to: mutual TLS"},
    {"log-level", "LEVEL", "trace, debug, info, warn, error, critical, off"},
    {"log-format", "FORMAT", "text (key=value) or json (one object a line); UTC times"},
    {"shutdown-grace-s", "S", "on SIGINT/SIGTERM, seconds in-flight calls get to finish"},
    {"stream-pending", "N", "StreamAnalyze: completed patches waiting per stream"},
    {"keepalive-s", "S", "ping a client after S seconds without traffic; 0 = never"},
    {"keepalive-timeout-s", "S", "drop a client whose ping answer takes longer"},
    {"keepalive-min-ping-s", "S", "clients may ping as often as every S seconds"},
    {"max-connection-age-s", "S",
     "ask connections older than S to reconnect (rebalancing); 0 = never"},
    {"max-connection-age-grace-s", "S", "calls of such a connection get S seconds to finish"},
    {"metrics-listen", "HOST:PORT",
     "serve Prometheus metrics at http://HOST:PORT/metrics (no TLS, no auth: keep it off "
     "public interfaces); port 0 picks a free one; empty = off"},
    {"help", "", "print this text and exit"},
};

// "--some-name" -> "CLAWPLAN_SOME_NAME".
std::string EnvName(const std::string& flag) {
  std::string env = "CLAWPLAN_";
  for (char c : flag) env.push_back(c == '-' ? '_' : static_cast<char>(std::toupper(c)));
  return env;
}

int CoresOrOne(int cores) { return std::max(1, cores); }

// The default of every value flag as --help shows it, for `cores`.
std::map<std::string, std::string> DefaultTexts(int cores) {
  const ServerConfig d;
  return {
      {"listen", d.listen},
      {"compute-threads", std::to_string(cores) + " (the usable cores: affinity, cgroup quota)"},
      {"compute-nice", std::to_string(d.compute_nice)},
      {"workers", std::to_string(cores) + " (compute-threads)"},
      {"queue", std::to_string(2 * cores) + " (2 * workers)"},
      {"threads-per-request", std::to_string(d.threads_per_request)},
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
      {"log-format", "text"},
      {"shutdown-grace-s", NumberText(d.shutdown_grace_s)},
      {"stream-pending", std::to_string(d.stream_pending)},
      {"keepalive-s", NumberText(d.keepalive_s)},
      {"keepalive-timeout-s", NumberText(d.keepalive_timeout_s)},
      {"keepalive-min-ping-s", NumberText(d.keepalive_min_ping_s)},
      {"max-connection-age-s", "0: never"},
      {"max-connection-age-grace-s", NumberText(d.max_connection_age_grace_s)},
      {"metrics-listen", "none: no metrics"},
  };
}

// grasp_server's flags (kFlags), each value flag bound to its variable and
// with its default for `cores` in the help.
FlagParser ServerFlags(int cores) {
  const std::map<std::string, std::string> defaults = DefaultTexts(cores);
  FlagParser parser;
  for (const FlagSpec& f : kFlags) {
    if (*f.value_name == '\0') {
      parser.AddSwitch(f.name, f.help);
      continue;
    }
    parser.AddValue(f.name, f.value_name, f.help);
    parser.BindEnv(f.name, EnvName(f.name));
    parser.DescribeDefault(f.name, defaults.at(f.name));
  }
  return parser;
}

// Value parsers for FlagParser::Read, bound to their limits.
auto IntIn(int min, int max) {
  return [=](const std::string& flag, const std::string& text) {
    return flags::ParseIntFlag(flag, text, min, max);
  };
}
auto SizeIn(std::size_t min, std::size_t max) {
  return [=](const std::string& flag, const std::string& text) {
    return flags::ParseSizeFlag(flag, text, min, max);
  };
}
auto SecondsIn(double min_s, double max_s) {
  return [=](const std::string& flag, const std::string& text) {
    return flags::ParseSecondsFlag(flag, text, min_s, max_s);
  };
}

// HOST:PORT with PORT in [0, 65535] and a bracketed IPv6 host balanced;
// the text unchanged, or INVALID_ARGUMENT "--FLAG: ...".
Result<std::string> ParseListen(const std::string& flag, const std::string& text) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    return InvalidArgument("--" + flag + ": '" + text + "' is not HOST:PORT");
  }
  const std::string host = text.substr(0, colon);
  if (host.front() == '[' && host.back() != ']') {
    return InvalidArgument("--" + flag + ": '" + text + "': unbalanced [ in the IPv6 host");
  }
  if (!flags::ParseIntFlag(flag, text.substr(colon + 1), 0, 65535).ok()) {
    return InvalidArgument("--" + flag + ": expected HOST:PORT with PORT a whole number in [0, " +
                           "65535] (got '" + text + "')");
  }
  return text;
}

// 0 (never tile) or [kMinTilePoints, kMaxPointsCeiling].
Result<std::size_t> ParseTilePoints(const std::string& flag, const std::string& text) {
  Result<std::size_t> n = flags::ParseSizeFlag(flag, text, 0, kMaxPointsCeiling);
  if (n.ok() && *n > 0 && *n < kMinTilePoints) {
    return InvalidArgument("--" + flag + ": " + text + " is too small a tile (0 = never tile, " +
                           "else at least " + std::to_string(kMinTilePoints) + ")");
  }
  return n;
}

// One of spdlog's level names.
Result<std::string> ParseLogLevel(const std::string& flag, const std::string& text) {
  static const std::set<std::string> kLevels = {"trace", "debug",    "info", "warn",
                                                "error", "critical", "off"};
  if (kLevels.count(text) == 0) {
    return InvalidArgument("--" + flag + ": unknown level '" + text +
                           "' (trace, debug, info, warn, error, critical, off)");
  }
  return text;
}

Result<LogFormat> ParseLogFormat(const std::string& flag, const std::string& text) {
  if (text == "text") return LogFormat::kText;
  if (text == "json") return LogFormat::kJson;
  return InvalidArgument("--" + flag + ": unknown format '" + text + "' (text or json)");
}

// listen, compute threads, workers and queue (whose defaults follow `cores`), the analyzer's
// settings and the message limit (whose default follows max_points).
Status ReadCapacity(const FlagParser& f, int cores, ServerConfig* config) {
  CLAWPLAN_RETURN_IF_ERROR(f.Read("listen", ParseListen, &config->listen));
  config->compute_threads = cores;
  CLAWPLAN_RETURN_IF_ERROR(f.Read("compute-threads", IntIn(1, 1024), &config->compute_threads));
  CLAWPLAN_RETURN_IF_ERROR(f.Read("compute-nice", IntIn(0, 19), &config->compute_nice));
  config->workers = config->compute_threads;
  CLAWPLAN_RETURN_IF_ERROR(f.Read("workers", IntIn(1, 1024), &config->workers));
  config->queue = 2 * config->workers;
  CLAWPLAN_RETURN_IF_ERROR(f.Read("queue", IntIn(0, 1'000'000), &config->queue));
  CLAWPLAN_RETURN_IF_ERROR(
      f.Read("threads-per-request", IntIn(0, 1024), &config->threads_per_request));
  CLAWPLAN_RETURN_IF_ERROR(f.Read("max-points", SizeIn(3, kMaxPointsCeiling), &config->max_points));
  CLAWPLAN_RETURN_IF_ERROR(f.Read("tile-points", ParseTilePoints, &config->tile_points));
  config->max_message_bytes = DefaultMaxMessageBytes(config->max_points);
  return f.Read("max-message-bytes", IntIn(1024, INT_MAX), &config->max_message_bytes);
}

// The value of `name`, one of --token / --token-file: those are one
// setting, so either given as a flag overrides both variables.
std::optional<std::string> TokenSetting(const FlagParser& f, const std::string& name) {
  const bool flag_given = f.Source("token") == ValueSource::kCommandLine ||
                          f.Source("token-file") == ValueSource::kCommandLine;
  if (flag_given && f.Source(name) == ValueSource::kEnvironment) return std::nullopt;
  return f.Get(name);
}

// token or token-file (not both, neither empty).
Status ReadAuth(const FlagParser& f, ServerConfig* config) {
  const std::optional<std::string> token = TokenSetting(f, "token");
  const std::optional<std::string> token_file = TokenSetting(f, "token-file");
  if (token && token_file) {
    return InvalidArgument(f.Origin("token") + " and " + f.Origin("token-file") +
                           ": give the token or a file holding it, not both");
  }
  if (token) {
    // Trailing whitespace dropped, as from --token-file: a Kubernetes Secret
    // made with --from-file=token=token.txt keeps the file's final newline,
    // which no client's 'authorization' header can carry back.
    std::string value = *token;
    while (!value.empty() && std::isspace(static_cast<unsigned char>(value.back()))) {
      value.pop_back();
    }
    if (value.empty()) return InvalidArgument(f.Origin("token") + ": the token is empty");
    config->token = value;
  }
  if (token_file) {
    if (token_file->empty()) return InvalidArgument(f.Origin("token-file") + ": empty path");
    config->token_file = *token_file;
  }
  return Status::Ok();
}

// tls-cert and tls-key together; tls-client-ca only with them.
Status ReadTls(const FlagParser& f, ServerConfig* config) {
  config->tls_cert = f.Get("tls-cert").value_or("");
  config->tls_key = f.Get("tls-key").value_or("");
  config->tls_client_ca = f.Get("tls-client-ca").value_or("");
  if (config->tls_cert.empty() != config->tls_key.empty()) {
    return InvalidArgument("--tls-cert and --tls-key go together (one of them is missing)");
  }
  if (!config->tls_client_ca.empty() && config->tls_cert.empty()) {
    return InvalidArgument("--tls-client-ca needs --tls-cert and --tls-key (mutual TLS)");
  }
  return Status::Ok();
}

// log-level, log-format, shutdown-grace-s, stream-pending.
Status ReadOperation(const FlagParser& f, ServerConfig* config) {
  CLAWPLAN_RETURN_IF_ERROR(f.Read("log-level", ParseLogLevel, &config->log_level));
  CLAWPLAN_RETURN_IF_ERROR(f.Read("log-format", ParseLogFormat, &config->log_format));
  CLAWPLAN_RETURN_IF_ERROR(
      f.Read("shutdown-grace-s", SecondsIn(0, 3600), &config->shutdown_grace_s));
  CLAWPLAN_RETURN_IF_ERROR(f.Read("stream-pending", IntIn(1, 64), &config->stream_pending));
  CLAWPLAN_RETURN_IF_ERROR(f.Read("keepalive-s", SecondsIn(0, 86400), &config->keepalive_s));
  CLAWPLAN_RETURN_IF_ERROR(
      f.Read("keepalive-timeout-s", SecondsIn(0.001, 3600), &config->keepalive_timeout_s));
  CLAWPLAN_RETURN_IF_ERROR(
      f.Read("keepalive-min-ping-s", SecondsIn(0, 3600), &config->keepalive_min_ping_s));
  CLAWPLAN_RETURN_IF_ERROR(
      f.Read("max-connection-age-s", SecondsIn(0, 20 * 86400), &config->max_connection_age_s));
  return f.Read("max-connection-age-grace-s", SecondsIn(0, 86400),
                &config->max_connection_age_grace_s);
}

// One HOST:PORT as ParseListen takes it, without the commas and blanks
// civetweb would read as a list of ports.
Result<std::string> ParseMetricsListen(const std::string& flag, const std::string& text) {
  if (text.find_first_of(", \t") != std::string::npos) {
    return InvalidArgument("--" + flag + ": '" + text + "' is not one HOST:PORT");
  }
  return ParseListen(flag, text);
}

// metrics-listen: HOST:PORT, or empty for none (so that --metrics-listen=
// turns off metrics a CLAWPLAN_METRICS_LISTEN variable asked for).
Status ReadMetrics(const FlagParser& f, ServerConfig* config) {
  const std::optional<std::string> text = f.Get("metrics-listen");
  if (!text || text->empty()) return Status::Ok();
  return f.Read("metrics-listen", ParseMetricsListen, &config->metrics_listen);
}

}  // namespace

int DefaultMaxMessageBytes(std::size_t max_points) {
  const long double wanted = static_cast<long double>(max_points) * 24 + (1 << 20);
  const long double floor = 128 << 20;
  return static_cast<int>(std::min<long double>(std::max(wanted, floor), INT_MAX));
}

Result<ServerConfig> ParseServerConfig(const std::vector<std::string>& args,
                                       const flags::EnvLookup& env, int cores) {
  cores = CoresOrOne(cores);
  FlagParser f = ServerFlags(cores);
  CLAWPLAN_RETURN_IF_ERROR(f.Parse(args, env));
  if (!f.positional().empty()) {
    return InvalidArgument("unexpected argument '" + f.positional().front() + "' (see --help)");
  }
  ServerConfig config;
  if (f.Has("help")) {
    config.help = true;
    return config;
  }
  CLAWPLAN_RETURN_IF_ERROR(ReadCapacity(f, cores, &config));
  CLAWPLAN_RETURN_IF_ERROR(ReadAuth(f, &config));
  CLAWPLAN_RETURN_IF_ERROR(ReadTls(f, &config));
  CLAWPLAN_RETURN_IF_ERROR(ReadOperation(f, &config));
  CLAWPLAN_RETURN_IF_ERROR(ReadMetrics(f, &config));
  return config;
}

std::string Usage(int cores) {
  return "usage: grasp_server [--flag VALUE | --flag=VALUE]...\n"
         "\n"
         "Serves grasp.v1.GraspPlanner (Analyze, StreamAnalyze, GetServerInfo), the\n"
         "standard health service grpc.health.v1.Health and server reflection.\n"
         "Prints 'listening on HOST:PORT' (the bound port) as its first stdout line;\n"
         "logs go to stderr. Each flag may also come from the environment variable\n"
         "shown; the flag wins. A flag may be given once.\n\n" +
         ServerFlags(CoresOrOne(cores)).Help() +
         "\nWith a token, every GraspPlanner call needs the metadata\n"
         "'authorization: Bearer TOKEN' (else UNAUTHENTICATED); the health and\n"
         "reflection services stay open. Prefer --token-file: a --token value is\n"
         "visible to other users in the process list.\n"
         "\nMetrics are off by default. --metrics-listen HOST:PORT serves them in the\n"
         "Prometheus text format at http://HOST:PORT/metrics, apart from the gRPC port,\n"
         "and prints 'metrics on http://HOST:PORT/metrics' (the bound port) as the\n"
         "second stdout line. That address has neither TLS nor authentication (the\n"
         "gRPC port keeps its token): give it one only the monitoring reaches (a pod's\n"
         "port, loopback), never a public interface. IPv4 only.\n"
         "\nSIGINT/SIGTERM: stop accepting calls, report NOT_SERVING, let in-flight\n"
         "calls finish for up to --shutdown-grace-s, then cancel them and exit 0; a\n"
         "second signal cancels them at once.\n"
         "\nExit codes (flags/exit_codes.h): 0 after a clean shutdown (and for --help),\n"
         "1 the server could not start (its address or the metrics address in use, TLS\n"
         "material rejected), 2 a bad flag, value or unreadable file.\n";
}

}  // namespace clawplan::service
