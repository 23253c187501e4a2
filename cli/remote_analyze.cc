#include "cli/remote_analyze.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "api/request_codec.h"
#include "api/response_codec.h"
#include "clawplan/client/fan_out_analysis.h"
#include "clawplan/client/planner_client.h"
#include "clawplan/io/scan_reader.h"
#include "clawplan/units.h"
#include "cli/analysis_flags.h"
#include "cli/analyze_outputs.h"
#include "cli/command_line.h"
#include "cli/remote_common.h"
#include "flags/exit_codes.h"
#include "flags/flag_values.h"

namespace clawplan::cli {
namespace {

constexpr double kDefaultDeadlineS = 300;
constexpr int kDefaultAttempts = 4;

void DeclareFlags(flags::FlagParser& f) {
  f.AddSwitch("local", "run the analysis in this process (not with --server)");
  AddConnectionFlags(f, kDefaultDeadlineS, kDefaultAttempts);
  AddAnalysisFlags(f);
  AddAnalyzeOutputFlags(f);
  f.AddSwitch("float", "send coordinates as float32 (half the bytes, rounded to ~1e-7 relative)");
  f.AddSwitch("fan-out",
              "split the scan into exact tiles and spread them over every server --server "
              "resolves to (round_robin); same answer as one server");
  f.AddValue("tile-points", "N", "--fan-out: points per tile, about (default 100000)");
  f.AddValue("in-flight", "N", "--fan-out: tile calls at once (default 6)");
  f.AddSwitch("help", "show this help");
}

int Fail(const Status& status, bool input_error) {
  return CommandFailure("analyze", status, input_error);
}

// --fan-out: the pipeline here, the contact search in tiles over the servers.
int RunFanOut(const flags::FlagParser& flags, const std::string& file, const AnalysisConfig& config,
              client::ClientOptions connection, PointPatch patch,
              const grasp::v1::ResultDetail& detail) {
  client::FanOutOptions fan_out;
  if (auto v = flags.Get("tile-points")) {
    Result<std::size_t> n = flags::ParseCountFlag("tile-points", *v, 1000, 715'827'882);
    if (!n.ok()) return Fail(n.status(), false);
    fan_out.tile_points = *n;
  }
  if (auto v = flags.Get("in-flight")) {
    Result<std::size_t> n = flags::ParseCountFlag("in-flight", *v, 1, 1024);
    if (!n.ok()) return Fail(n.status(), false);
    fan_out.max_in_flight = static_cast<int>(*n);
  }
  if (flags.Has("float")) {
    return Fail(InvalidArgument("--float does not go with --fan-out (tiles travel as doubles)"),
                false);
  }
  connection.load_balancing = "round_robin";
  Result<std::unique_ptr<client::PlannerClient>> client =
      client::PlannerClient::Connect(connection);
  if (!client.ok()) return Fail(client.status(), false);
  client::FanOutSummary summary;
  Result<AnalysisReport> report =
      client::FanOutAnalysis(**client, std::move(patch), config.analysis, fan_out, &summary);
  if (!report.ok()) {
    const Status& s = report.status();
    const bool input_error =
        s.code() == StatusCode::kInvalidArgument && s.message().find("points") != std::string::npos;
    return PrintError("analyze", ServerError(connection, s), flags::ExitCodeFor(s, input_error));
  }
  if (!flags.Has("quiet")) {
    std::string servers;
    for (const auto& [peer, tiles] : summary.tiles_by_server) {
      servers += (servers.empty() ? "" : ", ") + peer + " " + std::to_string(tiles);
    }
    std::fprintf(stderr, "fan-out: %d tiles (%zu points with halos) in %.3f s, %llu retries; %s\n",
                 summary.tiles, summary.tile_points, summary.contacts_s,
                 static_cast<unsigned long long>(summary.retries), servers.c_str());
  }
  grasp::v1::AnalyzeResponse response;
  api::EncodeAnalyzeResponse(*report, config.analysis, detail, &response);
  if (Status s = EmitAnalyzeOutputs(flags, file, config, response); !s.ok()) {
    return Fail(s, false);
  }
  return flags::kExitOk;
}

}  // namespace

std::string RemoteAnalyzeHelp() {
  flags::FlagParser f;
  DeclareFlags(f);
  return "usage: grasp_client analyze FILE --server HOST:PORT [flags]\n"
         "Reads the scan FILE (.pcd, .ply, .xyz/.txt/.csv/.asc) here and has a grasp_server\n"
         "find where the claw's hook tips can hold; same summary and JSON as --local.\n"
         "--threads has no effect remotely (the server chooses); --max-points is checked\n"
         "here on the points read, the server applies its own limit too.\n"
         "--fan-out: wall frame, crop, resample and roughness run here; the contact search\n"
         "is split into tiles spread over the servers, e.g. --server\n"
         "ipv4:10.0.0.5:50051,10.0.0.6:50051 or --server dns:///planner.lab:50051.\n\nflags:\n" +
         f.Help();
}

int RunRemoteAnalyze(const std::vector<std::string>& args) {
  flags::FlagParser flags;
  DeclareFlags(flags);
  if (auto done = ParseCommandFlags("analyze", flags, args, RemoteAnalyzeHelp)) return *done;
  if (flags.positional().size() != 1) {
    return Fail(InvalidArgument("expected exactly one input FILE (see --help)"), false);
  }
  if (flags.Has("local")) {
    return Fail(InvalidArgument("give --local or --server, not both"), false);
  }
  Result<client::ClientOptions> connection =
      ParseConnectionFlags(flags, kDefaultDeadlineS, kDefaultAttempts);
  if (!connection.ok()) return Fail(connection.status(), false);
  Result<AnalysisConfig> config = ParseAnalysisFlags(flags);
  if (!config.ok()) return Fail(config.status(), false);
  const std::string& file = flags.positional()[0];

  Result<PointPatch> patch = ReadInput(file, *config);
  if (!patch.ok()) return Fail(patch.status(), true);
  const AnalysisOptions& options = config->analysis;
  if (!options.resample && options.max_points > 0 && patch->size() > options.max_points) {
    return Fail(
        ResourceExhausted(file + ": " + std::to_string(patch->size()) +
                          " points, more than --max-points " + std::to_string(options.max_points)),
        false);
  }

  const grasp::v1::ResultDetail detail = DetailForOutputs(flags);
  if (flags.Has("fan-out")) {
    return RunFanOut(flags, file, *config, *connection, std::move(patch).value(), detail);
  }
  if (flags.Has("tile-points") || flags.Has("in-flight")) {
    return Fail(InvalidArgument("--tile-points and --in-flight go with --fan-out"), false);
  }
  const grasp::v1::AnalyzeRequest request =
      api::EncodeAnalyzeRequest(*patch, options, detail, flags.Has("float"));

  Result<std::unique_ptr<client::PlannerClient>> client =
      client::PlannerClient::Connect(*connection);
  if (!client.ok()) return Fail(client.status(), false);
  // Progress for a person at a terminal: a unary call has no progress
  // messages, so show the time waited until the answer arrives.
  std::atomic<bool> done{false};
  std::thread ticker;
  if (!flags.Has("quiet") && isatty(STDERR_FILENO)) {
    ticker = std::thread([&done] {
      const auto start = std::chrono::steady_clock::now();
      while (!done.load()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
        if (done.load()) break;
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "\r  waiting for the server: %.1f s", s);
      }
      std::fputs("\r                                      \r", stderr);
    });
  }
  Result<grasp::v1::AnalyzeResponse> response = (*client)->Analyze(request);
  done.store(true);
  if (ticker.joinable()) ticker.join();
  if (!response.ok()) {
    const Status& s = response.status();
    // As --local: a cloud too small after cropping is a fact about the input.
    const bool input_error =
        s.code() == StatusCode::kInvalidArgument && s.message().find("points") != std::string::npos;
    return PrintError("analyze", ServerError(*connection, s), flags::ExitCodeFor(s, input_error));
  }

  if (Status s = EmitAnalyzeOutputs(flags, file, *config, *response); !s.ok()) {
    return Fail(s, false);
  }
  return flags::kExitOk;
}

}  // namespace clawplan::cli
