#include "cli/remote_stream.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>

#include "api/request_codec.h"
#include "clawplan/client/analyze_stream.h"
#include "clawplan/client/planner_client.h"
#include "clawplan/io/scan_reader.h"
#include "cli/analysis_flags.h"
#include "cli/command_line.h"
#include "cli/remote_analyze.h"
#include "cli/remote_common.h"
#include "cli/response_json.h"
#include "cli/text_output.h"
#include "flags/exit_codes.h"
#include "flags/flag_values.h"

namespace clawplan::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kDefaultDeadlineS = 0;  // a stream may run as long as the robot scans
constexpr int kDefaultAttempts = 1;      // streams are not retried

void DeclareFlags(flags::FlagParser& f) {
  AddConnectionFlags(f, kDefaultDeadlineS, kDefaultAttempts);
  AddAnalysisFlags(f);
  f.AddValue("chunk-points", "N", "points per chunk message (default 262144)");
  f.AddValue("json-dir", "OUT", "write each answer's JSON report to OUT/<file>.json");
  f.AddSwitch("float", "send coordinates as float32");
  f.AddSwitch("quiet", "print nothing but errors");
  f.AddSwitch("help", "show this help");
}

std::string Help() {
  flags::FlagParser f;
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
  std::size_t dropped_non_finite = 0;  // by the reader (--drop-non-finite)
};

// An exit code to return now, or none to go on.
using EarlyExit = std::optional<int>;

// What the flags ask for.
struct StreamArgs {
  client::ClientOptions connection;
  AnalysisConfig config;
  client::StreamOptions stream_options;
  std::optional<std::string> json_dir;
  bool quiet = false, use_float = false;
  fs::path dir;
};

// The stream's arguments from the parsed flags (an error is printed and
// its exit code returned).
EarlyExit ParseStreamArgs(const flags::FlagParser& flags, StreamArgs& args) {
  if (flags.positional().size() != 1) {
    return PrintError("stream", "expected exactly one input DIR (see --help)", flags::kExitUsage);
  }
  Result<client::ClientOptions> connection =
      ParseConnectionFlags(flags, kDefaultDeadlineS, kDefaultAttempts);
  if (!connection.ok()) {
    return PrintError("stream", connection.status().message(),
                      flags::ExitCodeFor(connection.status()));
  }
  args.connection = *connection;
  Result<AnalysisConfig> config = ParseAnalysisFlags(flags);
  if (!config.ok()) return PrintError("stream", config.status().message(), flags::kExitUsage);
  args.config = *config;
  if (auto v = flags.Get("chunk-points")) {
    Result<std::size_t> n = flags::ParseCountFlag("chunk-points", *v, 1, 100'000'000);
    if (!n.ok()) return PrintError("stream", n.status().message(), flags::kExitUsage);
    args.stream_options.chunk_points = *n;
  }
  args.stream_options.deadline = args.connection.deadline;
  args.json_dir = flags.Get("json-dir");
  args.quiet = flags.Has("quiet");
  args.use_float = flags.Has("float");
  args.dir = flags.positional()[0];
  return std::nullopt;
}

// The scan files of `dir`, sorted by name (none is an input error), and
// the --json-dir directory created.
EarlyExit ListScanFiles(const StreamArgs& args, std::vector<fs::path>& files) {
  const fs::path& dir = args.dir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    return PrintError("stream", dir.string() + ": not a directory", flags::kExitBadInput);
  }
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (IsScanFile(e.path())) files.push_back(e.path());
  }
  if (ec) return PrintError("stream", dir.string() + ": " + ec.message(), flags::kExitUnavailable);
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
  if (files.empty()) {
    return PrintError("stream", dir.string() + ": no scan files (.pcd .ply .xyz .txt .csv .asc)",
                      flags::kExitBadInput);
  }
  if (args.json_dir) {
    fs::create_directories(*args.json_dir, ec);
    if (ec) {
      return PrintError("stream", "cannot create " + *args.json_dir + ": " + ec.message(),
                        flags::kExitUnavailable);
    }
  }
  return std::nullopt;
}

// The stream's bookkeeping, shared by the sending thread and the result
// callback: patches in flight, answers, failures (the first one's exit
// code). Every member takes the lock, which also guards stdout.
class StreamProgress {
 public:
  explicit StreamProgress(const StreamArgs& args) : args_(args) {}

  // Patch `id` (file `name`, `dropped` points dropped by the reader) is
  // about to be sent.
  void Sending(std::uint64_t id, const std::string& name, std::size_t dropped) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_[id] = Pending{name, Clock::now(), dropped};
  }

  // The file could not be read: "[ID] NAME: not sent: MESSAGE".
  void NotRead(std::uint64_t id, const std::string& name, const Status& status) {
    std::lock_guard<std::mutex> lock(mutex_);
    RecordFailure(flags::ExitCodeFor(status, true));
    std::printf("[%llu] %s: not sent: %s\n", static_cast<unsigned long long>(id), name.c_str(),
                OneLine(status.message()).c_str());
    std::fflush(stdout);
  }

  // Sending patch `id` failed with `status`. True when the stream is gone
  // (UNAVAILABLE: Finish says why), else reported like NotRead.
  bool SendFailed(std::uint64_t id, const std::string& name, const Status& status) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.erase(id);
    if (status.code() == StatusCode::kUnavailable) return true;
    RecordFailure(flags::ExitCodeFor(status));
    std::printf("[%llu] %s: not sent: %s\n", static_cast<unsigned long long>(id), name.c_str(),
                OneLine(status.message()).c_str());
    return false;
  }

  // The stream's callback: one answer, printed (and written to --json-dir).
  void OnResult(const grasp::v1::PatchResult& result) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++answered_;
    std::string name = "?";
    double seconds = 0;
    std::size_t dropped = 0;
    if (auto it = pending_.find(result.sequence_id()); it != pending_.end()) {
      name = it->second.name;
      dropped = it->second.dropped_non_finite;
      seconds = std::chrono::duration<double>(Clock::now() - it->second.sent).count();
      pending_.erase(it);
    }
    const Status status = client::PatchStatus(result);
    if (!status.ok()) {
      const bool input_error = status.code() == StatusCode::kInvalidArgument;
      RecordFailure(flags::ExitCodeFor(status, input_error));
      std::printf("[%llu] %s: %s: %s\n", static_cast<unsigned long long>(result.sequence_id()),
                  name.c_str(), StatusCodeName(status.code()), OneLine(status.message()).c_str());
      std::fflush(stdout);
      return;
    }
    if (!args_.quiet) PrintAnswer(result.sequence_id(), name, result.response(), seconds);
    if (args_.json_dir) WriteJson(name, dropped, result.response());
  }

  // After the stream's Finish: its error, or patches left unanswered, then
  // the summary line. Returns the exit code of the first failure (0: none).
  int Finish(const Status& final_status, std::size_t files, std::size_t sent, double seconds) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!final_status.ok()) {
      PrintError("stream", ServerError(args_.connection, final_status),
                 flags::ExitCodeFor(final_status));
      if (first_failure_exit_ == flags::kExitOk) {
        first_failure_exit_ = flags::ExitCodeFor(final_status);
      }
    } else if (answered_ < sent) {
      PrintError("stream",
                 "server ended the stream with " + std::to_string(sent - answered_) +
                     " patches unanswered",
                 flags::kExitInternal);
      if (first_failure_exit_ == flags::kExitOk) first_failure_exit_ = flags::kExitInternal;
    }
    if (!args_.quiet) {
      std::printf("stream: %zu files, %zu sent, %zu answered, %zu failed, %.3f s\n", files, sent,
                  answered_, failed_, seconds);
    }
    return first_failure_exit_;
  }

 private:
  void RecordFailure(int code) {
    ++failed_;
    if (first_failure_exit_ == flags::kExitOk) first_failure_exit_ = code;
  }

  // "[ID] NAME: N points, graspable (dx,dy,dz) COUNT, ...; SECONDS s".
  static void PrintAnswer(std::uint64_t id, const std::string& name,
                          const grasp::v1::AnalyzeResponse& r, double seconds) {
    std::string line;
    for (const grasp::v1::DirectionResult& d : r.directions()) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s(%+.3g,%+.3g,%+.3g) %llu", line.empty() ? "" : ", ",
                    d.direction().x(), d.direction().y(), d.direction().z(),
                    static_cast<unsigned long long>(d.graspable_point_count()));
      line += buf;
    }
    std::printf("[%llu] %s: %llu points, graspable %s; %.3f s\n",
                static_cast<unsigned long long>(id), name.c_str(),
                static_cast<unsigned long long>(r.points_analysed()), line.c_str(), seconds);
    std::fflush(stdout);
  }

  // --json-dir/NAME.json: the answer's JSON report.
  void WriteJson(const std::string& name, std::size_t dropped,
                 const grasp::v1::AnalyzeResponse& r) {
    JsonContext context = MakeJsonContext(name, args_.config.units_name, args_.config.analysis,
                                          /*triangle_details=*/false);
    context.reader_dropped_non_finite = dropped;
    const fs::path out = fs::path(*args_.json_dir) / (name + ".json");
    if (Status s = WriteTextOutput(out.string(), ResponseToJson(r, context).dump(1) + "\n");
        !s.ok()) {
      std::fprintf(stderr, "grasp_client stream: %s\n", s.message().c_str());
      RecordFailure(flags::kExitUnavailable);
    }
  }

  const StreamArgs& args_;
  std::mutex mutex_;
  std::map<std::uint64_t, Pending> pending_;
  std::size_t answered_ = 0, failed_ = 0;
  int first_failure_exit_ = flags::kExitOk;
};

// Reads and sends every file as patch 1..N (a file that cannot be read is
// reported and skipped); stops early when the stream is gone. Returns how
// many patches were sent.
std::size_t SendFiles(const std::vector<fs::path>& files, const StreamArgs& args,
                      client::AnalyzeStream& stream, StreamProgress& progress) {
  grasp::v1::ResultDetail detail;
  detail.set_triangles(args.json_dir.has_value());
  std::size_t sent = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::uint64_t sequence_id = i + 1;
    const std::string name = files[i].filename().string();
    std::size_t dropped = 0;
    ScanReadOptions read = args.config.read;
    read.dropped_non_finite_count = &dropped;
    Result<PointPatch> patch = ReadScan(files[i].string(), read);
    if (!patch.ok()) {
      progress.NotRead(sequence_id, name, patch.status());
      continue;
    }
    grasp::v1::AnalyzeRequest request =
        api::EncodeAnalyzeRequest(*patch, args.config.analysis, detail, args.use_float);
    patch = PointPatch();  // free the file's points before sending
    progress.Sending(sequence_id, name, dropped);
    Status s = stream.Send(sequence_id, std::move(request));
    if (!s.ok()) {
      if (progress.SendFailed(sequence_id, name, s)) break;
      continue;
    }
    ++sent;
  }
  return sent;
}

}  // namespace

int RunStreamCommand(const std::vector<std::string>& args) {
  flags::FlagParser flags;
  DeclareFlags(flags);
  if (auto done = ParseCommandFlags("stream", flags, args, Help)) return *done;
  StreamArgs stream_args;
  if (EarlyExit e = ParseStreamArgs(flags, stream_args)) return *e;
  std::vector<fs::path> files;
  if (EarlyExit e = ListScanFiles(stream_args, files)) return *e;

  Result<std::unique_ptr<client::PlannerClient>> client =
      client::PlannerClient::Connect(stream_args.connection);
  if (!client.ok())
    return PrintError("stream", client.status().message(), flags::ExitCodeFor(client.status()));
  StreamProgress progress(stream_args);
  Result<std::unique_ptr<client::AnalyzeStream>> stream = (*client)->OpenStream(
      stream_args.stream_options,
      [&progress](grasp::v1::PatchResult result) { progress.OnResult(result); });
  if (!stream.ok())
    return PrintError("stream", stream.status().message(), flags::ExitCodeFor(stream.status()));

  const Clock::time_point start = Clock::now();
  const std::size_t sent = SendFiles(files, stream_args, **stream, progress);
  const Status final_status = (*stream)->Finish();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return progress.Finish(final_status, files.size(), sent, seconds);
}

}  // namespace clawplan::cli
