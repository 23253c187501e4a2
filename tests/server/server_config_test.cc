#include "server/server_config.h"

#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "flags/environment.h"
#include "server/patch_analyzer.h"

namespace clawplan::service {
namespace {

Result<ServerConfig> Parse(const std::vector<std::string>& args,
                           std::map<std::string, std::string> env = {}, int cores = 4) {
  return ParseServerConfig(args, flags::FixedEnvironment(std::move(env)), cores);
}

std::string Error(const Result<ServerConfig>& r) { return r.ok() ? "(ok)" : r.status().message(); }

TEST(ServiceConfig, DefaultsFollowTheCores) {
  const Result<ServerConfig> c = Parse({}, {}, 4);
  ASSERT_TRUE(c.ok()) << Error(c);
  EXPECT_EQ(c->listen, "127.0.0.1:50051");
  EXPECT_EQ(c->compute_threads, 4);
  EXPECT_EQ(c->workers, 4);
  EXPECT_EQ(c->queue, 8);
  EXPECT_EQ(c->compute_nice, 0);
  EXPECT_EQ(c->threads_per_request, 0);
  EXPECT_EQ(c->max_points, 5'000'000u);
  EXPECT_EQ(c->tile_points, 250'000u);
  EXPECT_EQ(c->max_message_bytes, 128 << 20);
  EXPECT_EQ(c->log_level, "info");
  EXPECT_EQ(c->shutdown_grace_s, 30);
  EXPECT_FALSE(c->auth_required());
  EXPECT_FALSE(c->tls());
  EXPECT_EQ(c->stream_pending, 2);
  // The queue default follows --workers, which follows --compute-threads.
  EXPECT_EQ(Parse({"--workers", "3"})->queue, 6);
  EXPECT_EQ(Parse({}, {{"CLAWPLAN_WORKERS", "5"}})->queue, 10);
  EXPECT_EQ(Parse({"--compute-threads", "3"})->queue, 6);
  EXPECT_EQ(Parse({"--compute-nice", "10"})->compute_nice, 10);
  // Workers follow the compute threads.
  EXPECT_EQ(Parse({"--compute-threads", "3"})->workers, 3);
  EXPECT_EQ(Parse({"--compute-threads", "3", "--workers", "5"})->workers, 5);
  EXPECT_EQ(Parse({}, {{"CLAWPLAN_COMPUTE_THREADS", "2"}})->compute_threads, 2);
  // No core count still means one worker.
  EXPECT_EQ(Parse({}, {}, 0)->workers, 1);
  EXPECT_EQ(Parse({}, {}, 0)->compute_threads, 1);
}

TEST(ServiceConfig, AnalyzerDefaultsHaveOneSource) {
  const ServerConfig config;
  const AnalyzerSettings analyzer;
  EXPECT_EQ(config.max_points, analyzer.max_points);
  EXPECT_EQ(config.tile_points, analyzer.tile_points);
  EXPECT_EQ(config.threads_per_request, analyzer.threads_per_request);
}

TEST(ServiceConfig, MessageLimitDefaultCoversMaxPointsAsDoubles) {
  const Result<ServerConfig> c = Parse({"--max-points=10000000"});
  ASSERT_TRUE(c.ok()) << Error(c);
  EXPECT_EQ(c->max_message_bytes, 10'000'000 * 24 + (1 << 20));
  EXPECT_EQ(Parse({"--max-points", "1000"})->max_message_bytes, 128 << 20);
  EXPECT_EQ(Parse({"--max-points", "1000", "--max-message-bytes", "4096"})->max_message_bytes,
            4096);
}

TEST(ServiceConfig, FlagWinsOverEnvironment) {
  const Result<ServerConfig> c =
      Parse({"--queue", "7", "--log-level=debug"}, {{"CLAWPLAN_WORKERS", "3"},
                                                    {"CLAWPLAN_QUEUE", "9"},
                                                    {"CLAWPLAN_LOG_LEVEL", "warn"},
                                                    {"CLAWPLAN_MAX_POINTS", "4321"},
                                                    {"CLAWPLAN_LISTEN", "0.0.0.0:1234"}});
  ASSERT_TRUE(c.ok()) << Error(c);
  EXPECT_EQ(c->workers, 3);
  EXPECT_EQ(c->queue, 7);
  EXPECT_EQ(c->log_level, "debug");
  EXPECT_EQ(c->max_points, 4321u);
  EXPECT_EQ(c->listen, "0.0.0.0:1234");
}

TEST(ServiceConfig, TokenFlagOverridesBothTokenVariables) {
  Result<ServerConfig> c = Parse({"--token", "t"}, {{"CLAWPLAN_TOKEN_FILE", "/f"}});
  ASSERT_TRUE(c.ok()) << Error(c);
  EXPECT_EQ(c->token, "t");
  EXPECT_EQ(c->token_file, "");
  c = Parse({"--token-file", "/g"}, {{"CLAWPLAN_TOKEN", "t"}});
  ASSERT_TRUE(c.ok()) << Error(c);
  EXPECT_EQ(c->token, "");
  EXPECT_EQ(c->token_file, "/g");
  EXPECT_TRUE(c->auth_required());
  EXPECT_NE(
      Error(Parse({}, {{"CLAWPLAN_TOKEN", "t"}, {"CLAWPLAN_TOKEN_FILE", "/f"}})).find("not both"),
      std::string::npos);
  EXPECT_NE(Error(Parse({"--token", "t", "--token-file", "/f"})).find("--token"),
            std::string::npos);
  EXPECT_NE(Error(Parse({"--token="})).find("empty"), std::string::npos);
}

TEST(ServiceConfig, TokenTrailingWhitespaceDropped) {
  // As --token-file does; e.g. CLAWPLAN_TOKEN from a Kubernetes Secret made
  // from a token file that ends in a newline.
  Result<ServerConfig> c = Parse({}, {{"CLAWPLAN_TOKEN", "s3cret\n"}});
  ASSERT_TRUE(c.ok()) << Error(c);
  EXPECT_EQ(c->token, "s3cret");
  c = Parse({"--token", "tok \r\n"});
  ASSERT_TRUE(c.ok()) << Error(c);
  EXPECT_EQ(c->token, "tok");
  EXPECT_EQ(Error(Parse({}, {{"CLAWPLAN_TOKEN", "\n"}})),
            "CLAWPLAN_TOKEN (--token): the token is empty");
}

TEST(ServiceConfig, TlsFlagsGoTogether) {
  EXPECT_TRUE(Parse({"--tls-cert", "c", "--tls-key", "k"})->tls());
  EXPECT_NE(Error(Parse({"--tls-cert", "c"})).find("--tls-key"), std::string::npos);
  EXPECT_NE(Error(Parse({"--tls-key", "k"})).find("--tls-cert"), std::string::npos);
  EXPECT_NE(Error(Parse({"--tls-client-ca", "ca"})).find("--tls-cert"), std::string::npos);
}

TEST(ServiceConfig, BadValuesNameTheirOrigin) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--compute-threads", "0"}, "--compute-threads"},
      {{"--compute-threads", "1025"}, "--compute-threads"},
      {{"--compute-nice", "20"}, "--compute-nice"},
      {{"--compute-nice", "-1"}, "--compute-nice"},
      {{"--workers", "0"}, "--workers"},
      {{"--workers", "2x"}, "--workers"},
      {{"--workers", ""}, "--workers"},
      {{"--queue", "-1"}, "--queue"},
      {{"--threads-per-request", "2000"}, "--threads-per-request"},
      {{"--max-points", "2"}, "--max-points"},
      {{"--max-points", "99999999999"}, "--max-points"},
      {{"--max-message-bytes", "3000000000"}, "--max-message-bytes"},
      {{"--listen", "localhost"}, "--listen"},
      {{"--listen", ":80"}, "--listen"},
      {{"--listen", "h:port"}, "--listen"},
      {{"--listen", "[::1:80"}, "--listen"},
      {{"--log-level", "verbose"}, "--log-level"},
      {{"--shutdown-grace-s", "nan"}, "--shutdown-grace-s"},
      {{"--shutdown-grace-s", "1e9"}, "--shutdown-grace-s"},
      {{"--stream-pending", "0"}, "--stream-pending"},
      {{"--nope"}, "--nope"},
      {{"--workers"}, "--workers"},
      {{"positional"}, "positional"},
      {{"--help=yes"}, "--help"},
      {{"--workers", "nan"}, "--workers"},
      {{"--workers", "1e10"}, "--workers"},
      {{"--workers", "1.5"}, "--workers"},
      {{"--workers", "inf"}, "--workers"},
      {{"--workers", "2", "--workers", "3"}, "--workers"},
      {{"--max-points", "-1"}, "--max-points"},
      {{"--max-points", "18446744073709551616"}, "--max-points"},
      {{"--tile-points", "15"}, "--tile-points"},
      {{"--tile-points", "1.5"}, "--tile-points"},
      {{"--listen", "127.0.0.1:70000"}, "--listen"},
      {{"--shutdown-grace-s", "inf"}, "--shutdown-grace-s"},
      {{"--shutdown-grace-s", "-1"}, "--shutdown-grace-s"},
      {{"--stream-pending", "65"}, "--stream-pending"},
      {{"--token-file="}, "--token-file"},
      {{"--"}, "'--'"},
  };
  for (const auto& [args, named] : cases) {
    SCOPED_TRACE(args[0] + (args.size() > 1 ? " " + args[1] : ""));
    const Result<ServerConfig> c = Parse(args);
    ASSERT_FALSE(c.ok());
    EXPECT_EQ(c.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(c.status().message().find(named), std::string::npos) << c.status().message();
    EXPECT_EQ(c.status().message().find('\n'), std::string::npos);
  }
  const Result<ServerConfig> env = Parse({}, {{"CLAWPLAN_QUEUE", "many"}});
  ASSERT_FALSE(env.ok());
  EXPECT_NE(env.status().message().find("CLAWPLAN_QUEUE"), std::string::npos);
}

TEST(ServiceConfig, BadVariableNamesTheVariableAndTheFlag) {
  Result<ServerConfig> c = Parse({}, {{"CLAWPLAN_WORKERS", "x"}});
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(Error(c),
            "CLAWPLAN_WORKERS (--workers): expected a whole number in [1, 1024] (got 'x')");
  c = Parse({}, {{"CLAWPLAN_SHUTDOWN_GRACE_S", "nan"}});
  EXPECT_EQ(Error(c),
            "CLAWPLAN_SHUTDOWN_GRACE_S (--shutdown-grace-s): expected a number of seconds in "
            "[0, 3600] (got 'nan')");
  c = Parse({}, {{"CLAWPLAN_LOG_LEVEL", "loud"}});
  EXPECT_NE(Error(c).find("CLAWPLAN_LOG_LEVEL (--log-level): unknown level 'loud'"),
            std::string::npos)
      << Error(c);
  c = Parse({}, {{"CLAWPLAN_TOKEN", ""}});
  EXPECT_EQ(Error(c), "CLAWPLAN_TOKEN (--token): the token is empty");
  // The flag wins: a bad variable behind a good flag is never read.
  EXPECT_TRUE(Parse({"--workers", "2"}, {{"CLAWPLAN_WORKERS", "x"}}).ok());
  // A command-line value is named as the flag alone.
  EXPECT_EQ(Error(Parse({"--workers", "x"})),
            "--workers: expected a whole number in [1, 1024] (got 'x')");
}

TEST(ServiceConfig, AcceptedEdgeValues) {
  const Result<ServerConfig> c =
      Parse({"--listen", "[::1]:0", "--queue", "0", "--shutdown-grace-s", "0.5",
             "--threads-per-request", "2", "--stream-pending", "64"});
  ASSERT_TRUE(c.ok()) << Error(c);
  EXPECT_EQ(c->listen, "[::1]:0");
  EXPECT_EQ(c->queue, 0);
  EXPECT_EQ(c->shutdown_grace_s, 0.5);
  EXPECT_EQ(c->threads_per_request, 2);
  EXPECT_EQ(c->stream_pending, 64);
}

TEST(ServiceConfig, HelpNeedsNothingElse) {
  const Result<ServerConfig> c = Parse({"--help"}, {{"CLAWPLAN_WORKERS", "bad"}});
  ASSERT_TRUE(c.ok()) << Error(c);
  EXPECT_TRUE(c->help);
  const std::string usage = Usage(4);
  EXPECT_NE(usage.find("env CLAWPLAN_COMPUTE_THREADS, default 4 (the usable cores"),
            std::string::npos)
      << usage;
  EXPECT_NE(usage.find("env CLAWPLAN_WORKERS, default 4 (compute-threads)"), std::string::npos);
  EXPECT_NE(usage.find("CLAWPLAN_MAX_MESSAGE_BYTES"), std::string::npos);
  EXPECT_NE(usage.find("env CLAWPLAN_LISTEN, default 127.0.0.1:50051"), std::string::npos) << usage;
  EXPECT_NE(usage.find("env CLAWPLAN_QUEUE, default 8 (2 * workers)"), std::string::npos);
  EXPECT_NE(usage.find("env CLAWPLAN_TILE_POINTS, default 250000"), std::string::npos);
  EXPECT_NE(usage.find("  --help "), std::string::npos);
  EXPECT_EQ(usage.find("CLAWPLAN_HELP"), std::string::npos);
  // A syntax error still fails with --help.
  EXPECT_FALSE(Parse({"--help", "--bogus"}).ok());
}

TEST(ServiceConfig, MetricsAreOffUnlessAnAddressIsGiven) {
  EXPECT_EQ(Parse({})->metrics_listen, "");
  EXPECT_EQ(Parse({"--metrics-listen", "0.0.0.0:9090"})->metrics_listen, "0.0.0.0:9090");
  EXPECT_EQ(Parse({"--metrics-listen=127.0.0.1:0"})->metrics_listen, "127.0.0.1:0");
  EXPECT_EQ(Parse({}, {{"CLAWPLAN_METRICS_LISTEN", "localhost:9100"}})->metrics_listen,
            "localhost:9100");
  // Empty is off, so the command line can turn off what the variable asks.
  const Result<ServerConfig> off =
      Parse({"--metrics-listen="}, {{"CLAWPLAN_METRICS_LISTEN", "0.0.0.0:9090"}});
  ASSERT_TRUE(off.ok()) << Error(off);
  EXPECT_EQ(off->metrics_listen, "");
  EXPECT_EQ(Parse({}, {{"CLAWPLAN_METRICS_LISTEN", ""}})->metrics_listen, "");

  for (const std::string bad : {"9090", "host", ":9090", "h:port", "127.0.0.1:65536", "[::1:80",
                                "127.0.0.1:1,127.0.0.1:2", "127.0.0.1 :9090", "127.0.0.1:9090s"}) {
    SCOPED_TRACE(bad);
    Result<ServerConfig> c = Parse({"--metrics-listen", bad});
    ASSERT_FALSE(c.ok());
    EXPECT_EQ(c.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(Error(c).rfind("--metrics-listen: ", 0), 0u) << Error(c);
    c = Parse({}, {{"CLAWPLAN_METRICS_LISTEN", bad}});
    ASSERT_FALSE(c.ok());
    EXPECT_EQ(Error(c).rfind("CLAWPLAN_METRICS_LISTEN (--metrics-listen): ", 0), 0u) << Error(c);
  }
  EXPECT_NE(
      Error(Parse({"--metrics-listen", "a:1", "--metrics-listen", "b:2"})).find("--metrics-listen"),
      std::string::npos);
  const std::string usage = Usage(4);
  EXPECT_NE(usage.find("env CLAWPLAN_METRICS_LISTEN, default none: no metrics"), std::string::npos)
      << usage;
  EXPECT_NE(usage.find("Metrics are off by default"), std::string::npos);
}

}  // namespace
}  // namespace clawplan::service
