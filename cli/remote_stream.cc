#include "cli/remote_stream.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>

#include "api/request_codec.h"
#include "clawplan/client/analyze_stream.h"
#include "clawplan/client/planner_client.h"
#include "clawplan/io/scan_reader.h"
#include "cli/analysis_flags.h"
#include "cli/exit_codes.h"
#include "cli/remote_analyze.h"
#include "cli/remote_common.h"
#include "cli/response_json.h"
#include "cli/text_output.h"
#include "flags/flag_values.h"

namespace clawplan::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kDefaultDeadlineS = 0;  // a stream may run as long as the robot scans
constexpr int kDefaultAttempts = 1;      // streams are not retried

void DeclareFlags(FlagParser& f) {
  AddConnectionFlags(f, kDefaultDeadlineS, kDefaultAttempts);
  AddAnalysisFlags(f);
  f.AddValue("chunk-points", "N", "points per chunk message (default 262144)");
  f.AddValue("json-dir", "OUT", "write each answer's JSON report to OUT/<file>.json");
  f.AddSwitch("float", "send coordinates as float32");
  f.AddSwitch("quiet", "print nothing but errors");
  f.AddSwitch("help", "show this help");
}

std::string Help() {
  FlagParser f;
  DeclareFlags(f);
  return "usage: grasp_client stream DIR --server HOST:PORT [flags]\n"
         "Streams every scan file of DIR (sorted by name) as patches 1..N over one\n"
         "StreamAnalyze call and prints one line per answer. --deadline-s bounds the\n"
         "whole stream (default: none); --attempts has no effect (streams are not retried).\n"
         "\nflags:\n" +
         f.Help();
}

bool IsScanFile(const fs::path& p) {
  return fs::is_regular_file(p) && ScanFormatFromPath(p.filename().string()).ok();
}

struct Pending {
  std::string name;
  Clock::time_point sent;
};

}  // namespace

int RunStreamCommand(const std::vector<std::string>& args) {
  FlagParser flags;
  DeclareFlags(flags);
  if (Status s = flags.Parse(args); !s.ok())
    return PrintError("stream", s.message(), ExitCodeFor(s));
  if (flags.Has("help")) {
    std::fputs(Help().c_str(), stdout);
    return kExitOk;
  }
  if (flags.positional().size() != 1) {
    return PrintError("stream", "expected exactly one input DIR (see --help)", kExitUsage);
  }
  Result<client::ClientOptions> connection =
      ParseConnectionFlags(flags, kDefaultDeadlineS, kDefaultAttempts);
  if (!connection.ok()) {
    return PrintError("stream", connection.status().message(), ExitCodeFor(connection.status()));
  }
  Result<AnalysisConfig> config = ParseAnalysisFlags(flags);
  if (!config.ok()) return PrintError("stream", config.status().message(), kExitUsage);
  client::StreamOptions stream_options;
  if (auto v = flags.Get("chunk-points")) {
    Result<std::size_t> n = ParseCountFlag("chunk-points", *v, 1, 100'000'000);
    if (!n.ok()) return PrintError("stream", n.status().message(), kExitUsage);
    stream_options.chunk_points = *n;
  }
  stream_options.deadline = connection->deadline;
  const std::optional<std::string> json_dir = flags.Get("json-dir");
  const bool quiet = flags.Has("quiet");
  const bool use_float = flags.Has("float");

  const fs::path dir = flags.positional()[0];
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    return PrintError("stream", dir.string() + ": not a directory", kExitBadInput);
  }
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (IsScanFile(e.path())) files.push_back(e.path());
  }
  if (ec) return PrintError("stream", dir.string() + ": " + ec.message(), kExitUnavailable);
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
  if (files.empty()) {
    return PrintError("stream", dir.string() + ": no scan files (.pcd .ply .xyz .txt .csv .asc)",
                      kExitBadInput);
  }
  if (json_dir) {
    fs::create_directories(*json_dir, ec);
    if (ec)
      return PrintError("stream", "cannot create " + *json_dir + ": " + ec.message(),
                        kExitUnavailable);
  }

  Result<std::unique_ptr<client::PlannerClient>> client =
      client::PlannerClient::Connect(*connection);
  if (!client.ok())
    return PrintError("stream", client.status().message(), ExitCodeFor(client.status()));

  std::mutex mutex;  // guards everything below and stdout
  std::map<std::uint64_t, Pending> pending;
  std::size_t answered = 0, failed = 0;
  int first_failure_exit = kExitOk;
  const auto record_failure = [&](int code) {
    ++failed;
    if (first_failure_exit == kExitOk) first_failure_exit = code;
  };
  const AnalysisOptions& options = config->analysis;

  auto on_result = [&](grasp::v1::PatchResult result) {
    std::lock_guard<std::mutex> lock(mutex);
    ++answered;
    std::string name = "?";
    double seconds = 0;
    if (auto it = pending.find(result.sequence_id()); it != pending.end()) {
      name = it->second.name;
      seconds = std::chrono::duration<double>(Clock::now() - it->second.sent).count();
      pending.erase(it);
    }
    const Status status = client::PatchStatus(result);
    if (!status.ok()) {
      const bool input_error = status.code() == StatusCode::kInvalidArgument;
      record_failure(ExitCodeFor(status, input_error));
      std::printf("[%llu] %s: %s: %s\n", static_cast<unsigned long long>(result.sequence_id()),
                  name.c_str(), StatusCodeName(status.code()), OneLine(status.message()).c_str());
      std::fflush(stdout);
      return;
    }
    const grasp::v1::AnalyzeResponse& r = result.response();
    if (!quiet) {
      std::string line;
      for (const grasp::v1::DirectionResult& d : r.directions()) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "%s(%+.3g,%+.3g,%+.3g) %llu", line.empty() ? "" : ", ",
                      d.direction().x(), d.direction().y(), d.direction().z(),
                      static_cast<unsigned long long>(d.graspable_point_count()));
        line += buf;
      }
      std::printf("[%llu] %s: %llu points, graspable %s; %.3f s\n",
                  static_cast<unsigned long long>(result.sequence_id()), name.c_str(),
                  static_cast<unsigned long long>(r.points_analysed()), line.c_str(), seconds);
      std::fflush(stdout);
    }
    if (json_dir) {
      const JsonContext context =
          MakeJsonContext(name, config->units_name, options, /*triangle_details=*/false);
      const fs::path out = fs::path(*json_dir) / (name + ".json");
      if (Status s = WriteTextOutput(out.string(), ResponseToJson(r, context).dump(1) + "\n");
          !s.ok()) {
        std::fprintf(stderr, "grasp_client stream: %s\n", s.message().c_str());
        record_failure(kExitUnavailable);
      }
    }
  };

  client::StreamOptions so = stream_options;
  Result<std::unique_ptr<client::AnalyzeStream>> stream = (*client)->OpenStream(so, on_result);
  if (!stream.ok())
    return PrintError("stream", stream.status().message(), ExitCodeFor(stream.status()));

  grasp::v1::ResultDetail detail;
  detail.set_triangles(json_dir.has_value());
  const Clock::time_point start = Clock::now();
  std::size_t sent = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::uint64_t sequence_id = i + 1;
    const std::string name = files[i].filename().string();
    Result<PointPatch> patch = ReadScan(files[i].string(), config->read);
    if (!patch.ok()) {
      std::lock_guard<std::mutex> lock(mutex);
      record_failure(ExitCodeFor(patch.status(), true));
      std::printf("[%llu] %s: not sent: %s\n", static_cast<unsigned long long>(sequence_id),
                  name.c_str(), OneLine(patch.status().message()).c_str());
      std::fflush(stdout);
      continue;
    }
    grasp::v1::AnalyzeRequest request =
        api::EncodeAnalyzeRequest(*patch, options, detail, use_float);
    patch = PointPatch();  // free the file's points before sending
    {
      std::lock_guard<std::mutex> lock(mutex);
      pending[sequence_id] = Pending{name, Clock::now()};
    }
    Status s = (*stream)->Send(sequence_id, std::move(request));
    if (!s.ok()) {
      std::lock_guard<std::mutex> lock(mutex);
      pending.erase(sequence_id);
      if (s.code() == StatusCode::kUnavailable) break;  // the stream is gone: Finish says why
      record_failure(ExitCodeFor(s));
      std::printf("[%llu] %s: not sent: %s\n", static_cast<unsigned long long>(sequence_id),
                  name.c_str(), OneLine(s.message()).c_str());
      continue;
    }
    ++sent;
  }
  const Status final_status = (*stream)->Finish();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::lock_guard<std::mutex> lock(mutex);
  if (!final_status.ok()) {
    PrintError("stream", ServerError(*connection, final_status), ExitCodeFor(final_status));
    if (first_failure_exit == kExitOk) first_failure_exit = ExitCodeFor(final_status);
  } else if (answered < sent) {
    PrintError(
        "stream",
        "server ended the stream with " + std::to_string(sent - answered) + " patches unanswered",
        kExitInternal);
    if (first_failure_exit == kExitOk) first_failure_exit = kExitInternal;
  }
  if (!quiet) {
    std::printf("stream: %zu files, %zu sent, %zu answered, %zu failed, %.3f s\n", files.size(),
                sent, answered, failed, seconds);
  }
  return first_failure_exit;
}

}  // namespace clawplan::cli
