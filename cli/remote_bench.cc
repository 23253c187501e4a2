#include "cli/remote_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <barrier>
#include <random>
#include <thread>

#include "api/request_codec.h"
#include "clawplan/client/planner_client.h"
#include "clawplan/synth/synthetic_wall.h"
#include "cli/analysis_flags.h"
#include "cli/command_line.h"
#include "cli/remote_analyze.h"
#include "cli/remote_common.h"
#include "flags/exit_codes.h"
#include "flags/flag_values.h"

namespace clawplan::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kDefaultDeadlineS = 300;
constexpr int kDefaultAttempts = 1;

void DeclareFlags(flags::FlagParser& f) {
  AddConnectionFlags(f, kDefaultDeadlineS, kDefaultAttempts);
  f.AddValue("clients", "N", "concurrent client threads, each with its own connection (default 4)");
  f.AddValue("requests", "M", "requests per client (default 10)");
  f.AddValue("duration-s", "S",
             "instead of --requests: every client sends requests until S seconds have passed "
             "(a soak run)");
  f.AddValue("points", "P", "about P points per request: a square rough wall (default 10000)");
  f.AddValue("seed", "S", "seed of the generated wall (default 1)");
  f.AddSwitch("float", "send coordinates as float32");
  f.AddSwitch("honour-retry-info",
              "after a refusal that advises a wait (RetryInfo), wait that long before this "
              "client's next request, as a well-behaved client does (each request stays one "
              "attempt, so refusals are still counted and timed)");
  AddAnalysisFlags(f);
  f.AddSwitch("help", "show this help");
}

std::string Help() {
  flags::FlagParser f;
  DeclareFlags(f);
  return "usage: grasp_client bench --server HOST:PORT [--clients N] [--requests M | --duration-s "
         "S]\n"
         "                          [--points P]\n"
         "Load test: N client threads x M Analyze requests of a generated rough wall of about\n"
         "P points (4 µm grid). Prints throughput, latency percentiles and answers per status.\n"
         "The analysis flags choose the request's parameters (--threads has no effect).\n"
         "\nflags:\n" +
         f.Help();
}

// Nearest-rank percentile of sorted values.
double Percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0;
  const double rank = std::ceil(p / 100.0 * static_cast<double>(sorted.size()));
  const std::size_t i = static_cast<std::size_t>(std::clamp(rank, 1.0, double(sorted.size()))) - 1;
  return sorted[i];
}

struct Outcome {
  StatusCode code = StatusCode::kOk;
  double seconds = 0;
};

// An exit code to return now, or none to go on.
using EarlyExit = std::optional<int>;

// What the flags ask for.
struct BenchArgs {
  client::ClientOptions connection;
  std::size_t clients = 4, requests = 10, points = 10'000, seed = 1;
  double duration_s = 0;  // > 0: a soak run instead of `requests`
  bool honour_retry_info = false;
  AnalysisConfig config;
};

// The bench's arguments from the parsed flags (an error is printed and its
// exit code returned).
EarlyExit ParseBenchArgs(const flags::FlagParser& flags, BenchArgs& args) {
  if (!flags.positional().empty()) {
    return PrintError("bench", "unexpected argument '" + flags.positional()[0] + "'",
                      flags::kExitUsage);
  }
  Result<client::ClientOptions> connection =
      ParseConnectionFlags(flags, kDefaultDeadlineS, kDefaultAttempts);
  if (!connection.ok()) {
    return PrintError("bench", connection.status().message(),
                      flags::ExitCodeFor(connection.status()));
  }
  args.connection = *connection;
  struct CountFlag {
    const char* name;
    std::size_t* value;
    std::size_t min, max;
  };
  for (const CountFlag& c : {CountFlag{"clients", &args.clients, 1, 1024},
                             CountFlag{"requests", &args.requests, 1, 10'000'000},
                             CountFlag{"points", &args.points, 4, 100'000'000},
                             CountFlag{"seed", &args.seed, 0, std::size_t{1} << 62}}) {
    if (auto v = flags.Get(c.name)) {
      Result<std::size_t> n = flags::ParseCountFlag(c.name, *v, c.min, c.max);
      if (!n.ok()) return PrintError("bench", n.status().message(), flags::kExitUsage);
      *c.value = *n;
    }
  }
  if (auto v = flags.Get("duration-s")) {
    if (flags.Has("requests")) {
      return PrintError("bench", "give --requests or --duration-s, not both", flags::kExitUsage);
    }
    Result<std::size_t> n = flags::ParseCountFlag("duration-s", *v, 1, 7 * 24 * 3600);
    if (!n.ok()) return PrintError("bench", n.status().message(), flags::kExitUsage);
    args.duration_s = static_cast<double>(*n);
  }
  args.honour_retry_info = flags.Has("honour-retry-info");
  Result<AnalysisConfig> config = ParseAnalysisFlags(flags);
  if (!config.ok()) return PrintError("bench", config.status().message(), flags::kExitUsage);
  args.config = *config;
  return std::nullopt;
}

// One connection to fail early and name the server's configuration; prints
// the bench's first line.
EarlyExit ProbeServer(const BenchArgs& args, const RoughWallOptions& wall_options,
                      const PointPatch& wall) {
  Result<std::unique_ptr<client::PlannerClient>> probe =
      client::PlannerClient::Connect(args.connection);
  if (!probe.ok())
    return PrintError("bench", probe.status().message(), flags::ExitCodeFor(probe.status()));
  Result<grasp::v1::ServerInfo> info = (*probe)->GetServerInfo();
  if (!info.ok()) {
    return PrintError("bench", ServerError(args.connection, info.status()),
                      flags::ExitCodeFor(info.status()));
  }
  const std::string how_many =
      args.duration_s > 0 ? "requests for " + std::to_string(std::llround(args.duration_s)) + " s"
                          : std::to_string(args.requests) + " requests";
  std::printf(
      "bench: %zu clients x %s, %zu points each (%zu x %zu rough wall), "
      "server %s (%u workers, queue %u)%s\n",
      args.clients, how_many.c_str(), wall.size(), wall_options.nx, wall_options.ny,
      args.connection.address.c_str(), info->worker_threads(), info->queue_capacity(),
      args.honour_retry_info ? ", clients honour RetryInfo" : "");
  std::fflush(stdout);
  return std::nullopt;
}

// What the client threads saw.
struct BenchRun {
  std::vector<std::vector<Outcome>> outcomes;  // per client, in order
  std::vector<client::ClientStats> stats;      // per client
  std::vector<Status> first_errors;            // per client; OK: none
  double wall_s = 0;                           // the whole run
};

// args.clients threads, each with its own connection, sending `request`
// args.requests times (or until args.duration_s has passed).
BenchRun RunClients(const BenchArgs& args, const grasp::v1::AnalyzeRequest& request) {
  BenchRun run;
  run.outcomes.resize(args.clients);
  run.stats.resize(args.clients);
  run.first_errors.resize(args.clients);
  std::vector<std::thread> threads;
  // Every client starts sending when all are connected; the run's clock
  // starts then too (the completion function runs before any is released).
  Clock::time_point start, until;
  std::barrier ready(static_cast<std::ptrdiff_t>(args.clients), [&]() noexcept {
    start = Clock::now();
    until = start + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>(args.duration_s));
  });
  for (std::size_t c = 0; c < args.clients; ++c) {
    threads.emplace_back([&, c] {
      Result<std::unique_ptr<client::PlannerClient>> client =
          client::PlannerClient::Connect(args.connection);
      if (!client.ok()) {
        run.first_errors[c] = client.status();
        ready.arrive_and_drop();
        return;
      }
      const grasp::v1::AnalyzeRequest own = request;  // no sharing between threads
      if (args.duration_s == 0) run.outcomes[c].reserve(args.requests);
      // The connection is set up before the clock starts: its handshake is
      // not a request's latency. (GetServerInfo admits no analysis.)
      (void)(*client)->GetServerInfo();
      const client::ClientStats warm_up = (*client)->stats();
      ready.arrive_and_wait();
      for (std::size_t r = 0; args.duration_s > 0 ? Clock::now() < until : r < args.requests; ++r) {
        const Clock::time_point t0 = Clock::now();
        Result<grasp::v1::AnalyzeResponse> response = (*client)->Analyze(own);
        Outcome o;
        o.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        o.code = response.ok() ? StatusCode::kOk : response.status().code();
        if (!response.ok() && run.first_errors[c].ok()) run.first_errors[c] = response.status();
        run.outcomes[c].push_back(o);
        if (args.honour_retry_info && !response.ok() && response.status().retry_after()) {
          static thread_local std::mt19937 rng(std::random_device{}());
          const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
          std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(
              response.status().retry_after()->count() * (1.0 + 0.5 * u)));
        }
      }
      run.stats[c] = (*client)->stats();
      run.stats[c].calls -= warm_up.calls;
      run.stats[c].attempts -= warm_up.attempts;
      run.stats[c].retries_unavailable -= warm_up.retries_unavailable;
      run.stats[c].retries_resource_exhausted -= warm_up.retries_resource_exhausted;
    });
  }
  for (std::thread& t : threads) t.join();
  run.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

// Throughput, latency percentiles of the OK answers and answers per status
// (with how fast refusals came back). Returns the number of OK answers.
std::size_t PrintLatencies(const BenchRun& run, std::size_t points_per_request) {
  std::vector<double> ok_latencies;
  std::map<StatusCode, std::size_t> counts;
  std::map<StatusCode, std::vector<double>> failed_latencies;
  std::size_t total = 0;
  for (const auto& per_client : run.outcomes) {
    for (const Outcome& o : per_client) {
      ++total;
      ++counts[o.code];
      if (o.code == StatusCode::kOk) {
        ok_latencies.push_back(o.seconds);
      } else {
        failed_latencies[o.code].push_back(o.seconds);
      }
    }
  }
  std::sort(ok_latencies.begin(), ok_latencies.end());
  const std::size_t ok = ok_latencies.size();
  const double wall_s = run.wall_s;
  std::printf("  %zu requests in %.3f s: throughput %.2f requests/s (%.4g points/s analysed)\n",
              total, wall_s, wall_s > 0 ? ok / wall_s : 0.0,
              wall_s > 0 ? double(ok) * double(points_per_request) / wall_s : 0.0);
  if (ok > 0) {
    double sum = 0;
    for (double v : ok_latencies) sum += v;
    std::printf(
        "  latency of %zu OK requests (s): p50 %.4f p95 %.4f p99 %.4f "
        "(min %.4f, mean %.4f, max %.4f)\n",
        ok, Percentile(ok_latencies, 50), Percentile(ok_latencies, 95),
        Percentile(ok_latencies, 99), ok_latencies.front(), sum / ok, ok_latencies.back());
  }
  for (const auto& [code, n] : counts) {
    if (code == StatusCode::kOk) {
      std::printf("  status %s: %zu\n", StatusCodeName(code), n);
      continue;
    }
    // How fast a refusal comes back matters as much as how many there are.
    std::vector<double>& lat = failed_latencies[code];
    std::sort(lat.begin(), lat.end());
    std::printf("  status %s: %zu (answered in p50 %.4f s, p99 %.4f s)\n", StatusCodeName(code), n,
                Percentile(lat, 50), Percentile(lat, 99));
  }
  return ok;
}

// The clients' attempts and retries, summed.
void PrintAttempts(const std::vector<client::ClientStats>& stats) {
  client::ClientStats sum;
  for (const client::ClientStats& s : stats) {
    sum.attempts += s.attempts;
    sum.retries_unavailable += s.retries_unavailable;
    sum.retries_resource_exhausted += s.retries_resource_exhausted;
  }
  std::printf("  attempts %llu (retries: %llu unavailable, %llu resource exhausted)\n",
              static_cast<unsigned long long>(sum.attempts),
              static_cast<unsigned long long>(sum.retries_unavailable),
              static_cast<unsigned long long>(sum.retries_resource_exhausted));
}

}  // namespace

int RunBenchCommand(const std::vector<std::string>& args) {
  flags::FlagParser flags;
  DeclareFlags(flags);
  if (auto done = ParseCommandFlags("bench", flags, args, Help)) return *done;
  BenchArgs bench;
  if (EarlyExit e = ParseBenchArgs(flags, bench)) return *e;

  RoughWallOptions wall_options;
  wall_options.nx = wall_options.ny = std::max<std::size_t>(
      2, static_cast<std::size_t>(std::llround(std::sqrt(double(bench.points)))));
  wall_options.seed = bench.seed;
  const PointPatch wall = MakeGaussianRoughWall(wall_options);
  if (wall.empty()) return PrintError("bench", "--points: " + wall.source, flags::kExitUsage);
  const grasp::v1::AnalyzeRequest request = api::EncodeAnalyzeRequest(
      wall, bench.config.analysis, grasp::v1::ResultDetail(), flags.Has("float"));
  if (EarlyExit e = ProbeServer(bench, wall_options, wall)) return *e;

  const BenchRun run = RunClients(bench, request);
  const std::size_t ok = PrintLatencies(run, wall.size());
  PrintAttempts(run.stats);
  if (ok == 0) {
    for (const Status& s : run.first_errors) {
      if (!s.ok()) {
        return PrintError("bench",
                          "no request succeeded; first error: " + ServerError(bench.connection, s),
                          flags::ExitCodeFor(s));
      }
    }
    return PrintError("bench", "no request succeeded", flags::kExitInternal);
  }
  return flags::kExitOk;
}

}  // namespace clawplan::cli
