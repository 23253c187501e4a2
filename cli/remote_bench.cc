#include "cli/remote_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>

#include "api/request_codec.h"
#include "clawplan/client/planner_client.h"
#include "clawplan/synth/synthetic_wall.h"
#include "cli/analysis_flags.h"
#include "cli/exit_codes.h"
#include "cli/remote_analyze.h"
#include "cli/remote_common.h"
#include "flags/flag_values.h"

namespace clawplan::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kDefaultDeadlineS = 300;
constexpr int kDefaultAttempts = 1;

void DeclareFlags(FlagParser& f) {
  AddConnectionFlags(f, kDefaultDeadlineS, kDefaultAttempts);
  f.AddValue("clients", "N", "concurrent client threads, each with its own connection (default 4)");
  f.AddValue("requests", "M", "requests per client (default 10)");
  f.AddValue("duration-s", "S",
             "instead of --requests: every client sends requests until S seconds have passed "
             "(a soak run)");
  f.AddValue("points", "P", "about P points per request: a square rough wall (default 10000)");
  f.AddValue("seed", "S", "seed of the generated wall (default 1)");
  f.AddSwitch("float", "send coordinates as float32");
  AddAnalysisFlags(f);
  f.AddSwitch("help", "show this help");
}

std::string Help() {
  FlagParser f;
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

}  // namespace

int RunBenchCommand(const std::vector<std::string>& args) {
  FlagParser flags;
  DeclareFlags(flags);
  if (Status s = flags.Parse(args); !s.ok())
    return PrintError("bench", s.message(), ExitCodeFor(s));
  if (flags.Has("help")) {
    std::fputs(Help().c_str(), stdout);
    return kExitOk;
  }
  if (!flags.positional().empty()) {
    return PrintError("bench", "unexpected argument '" + flags.positional()[0] + "'", kExitUsage);
  }
  Result<client::ClientOptions> connection =
      ParseConnectionFlags(flags, kDefaultDeadlineS, kDefaultAttempts);
  if (!connection.ok()) {
    return PrintError("bench", connection.status().message(), ExitCodeFor(connection.status()));
  }
  std::size_t clients = 4, requests = 10, points = 10'000, seed = 1;
  struct CountFlag {
    const char* name;
    std::size_t* value;
    std::size_t min, max;
  };
  for (const CountFlag& c :
       {CountFlag{"clients", &clients, 1, 1024}, CountFlag{"requests", &requests, 1, 10'000'000},
        CountFlag{"points", &points, 4, 100'000'000},
        CountFlag{"seed", &seed, 0, std::size_t{1} << 62}}) {
    if (auto v = flags.Get(c.name)) {
      Result<std::size_t> n = ParseCountFlag(c.name, *v, c.min, c.max);
      if (!n.ok()) return PrintError("bench", n.status().message(), kExitUsage);
      *c.value = *n;
    }
  }
  double duration_s = 0;
  if (auto v = flags.Get("duration-s")) {
    if (flags.Has("requests")) {
      return PrintError("bench", "give --requests or --duration-s, not both", kExitUsage);
    }
    Result<std::size_t> n = ParseCountFlag("duration-s", *v, 1, 7 * 24 * 3600);
    if (!n.ok()) return PrintError("bench", n.status().message(), kExitUsage);
    duration_s = static_cast<double>(*n);
  }
  Result<AnalysisConfig> config = ParseAnalysisFlags(flags);
  if (!config.ok()) return PrintError("bench", config.status().message(), kExitUsage);

  RoughWallOptions wall_options;
  wall_options.nx = wall_options.ny =
      std::max<std::size_t>(2, static_cast<std::size_t>(std::llround(std::sqrt(double(points)))));
  wall_options.seed = seed;
  const PointPatch wall = MakeGaussianRoughWall(wall_options);
  if (wall.empty()) return PrintError("bench", "--points: " + wall.source, kExitUsage);
  const grasp::v1::AnalyzeRequest request = api::EncodeAnalyzeRequest(
      wall, config->analysis, grasp::v1::ResultDetail(), flags.Has("float"));

  // One connection to fail early (and name the server's configuration).
  Result<std::unique_ptr<client::PlannerClient>> probe =
      client::PlannerClient::Connect(*connection);
  if (!probe.ok())
    return PrintError("bench", probe.status().message(), ExitCodeFor(probe.status()));
  Result<grasp::v1::ServerInfo> info = (*probe)->GetServerInfo();
  if (!info.ok()) {
    return PrintError("bench", ServerError(*connection, info.status()), ExitCodeFor(info.status()));
  }
  const std::string how_many =
      duration_s > 0 ? "requests for " + std::to_string(std::llround(duration_s)) + " s"
                     : std::to_string(requests) + " requests";
  std::printf(
      "bench: %zu clients x %s, %zu points each (%zu x %zu rough wall), "
      "server %s (%u workers, queue %u)\n",
      clients, how_many.c_str(), wall.size(), wall_options.nx, wall_options.ny,
      connection->address.c_str(), info->worker_threads(), info->queue_capacity());
  std::fflush(stdout);

  std::vector<std::vector<Outcome>> outcomes(clients);
  std::vector<client::ClientStats> stats(clients);
  std::vector<Status> first_errors(clients);
  std::vector<std::thread> threads;
  const Clock::time_point start = Clock::now();
  const Clock::time_point until = start + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(duration_s));
  for (std::size_t c = 0; c < clients; ++c) {
    threads.emplace_back([&, c] {
      Result<std::unique_ptr<client::PlannerClient>> client =
          client::PlannerClient::Connect(*connection);
      if (!client.ok()) {
        first_errors[c] = client.status();
        return;
      }
      const grasp::v1::AnalyzeRequest own = request;  // no sharing between threads
      if (duration_s == 0) outcomes[c].reserve(requests);
      for (std::size_t r = 0; duration_s > 0 ? Clock::now() < until : r < requests; ++r) {
        const Clock::time_point t0 = Clock::now();
        Result<grasp::v1::AnalyzeResponse> response = (*client)->Analyze(own);
        Outcome o;
        o.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        o.code = response.ok() ? StatusCode::kOk : response.status().code();
        if (!response.ok() && first_errors[c].ok()) first_errors[c] = response.status();
        outcomes[c].push_back(o);
      }
      stats[c] = (*client)->stats();
    });
  }
  for (std::thread& t : threads) t.join();
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();

  std::vector<double> ok_latencies;
  std::map<StatusCode, std::size_t> counts;
  std::map<StatusCode, std::vector<double>> failed_latencies;
  std::size_t total = 0;
  for (const auto& per_client : outcomes) {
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
  std::printf("  %zu requests in %.3f s: throughput %.2f requests/s (%.4g points/s analysed)\n",
              total, wall_s, wall_s > 0 ? ok / wall_s : 0.0,
              wall_s > 0 ? double(ok) * double(wall.size()) / wall_s : 0.0);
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
  if (ok == 0) {
    for (const Status& s : first_errors) {
      if (!s.ok()) {
        return PrintError("bench",
                          "no request succeeded; first error: " + ServerError(*connection, s),
                          ExitCodeFor(s));
      }
    }
    return PrintError("bench", "no request succeeded", kExitInternal);
  }
  return kExitOk;
}

}  // namespace clawplan::cli
