#include "cli/analyze_command.h"

#include <unistd.h>

#include <cstdio>

#include "api/response_codec.h"
#include "clawplan/io/scan_reader.h"
#include "cli/analysis_flags.h"
#include "cli/analyze_outputs.h"
#include "cli/command_line.h"
#include "cli/remote_analyze.h"
#include "cli/remote_common.h"
#include "flags/exit_codes.h"

namespace clawplan::cli {
namespace {

void DeclareFlags(flags::FlagParser& f) {
  f.AddSwitch("local", "run the analysis in this process");
  AddAnalysisFlags(f);
  AddAnalyzeOutputFlags(f);
  f.AddSwitch("help", "show this help");
}

int Fail(const Status& status, bool input_error) {
  return CommandFailure("analyze", status, input_error);
}

}  // namespace

std::string AnalyzeHelp() {
  flags::FlagParser f;
  DeclareFlags(f);
  return "usage: grasp_client analyze FILE --local [flags]\n"
         "       grasp_client analyze FILE --server HOST:PORT [flags]  (see --server --help)\n"
         "Finds where the claw's hook tips can hold on the scanned wall in FILE\n"
         "(.pcd, .ply, .xyz/.txt/.csv/.asc).\n\nflags:\n" +
         f.Help();
}

int RunAnalyzeCommand(const std::vector<std::string>& args) {
  if (WantsServer(args)) return RunRemoteAnalyze(args);
  flags::FlagParser flags;
  DeclareFlags(flags);
  if (auto done = ParseCommandFlags("analyze", flags, args, AnalyzeHelp)) return *done;
  if (flags.positional().size() != 1) {
    return Fail(InvalidArgument("expected exactly one input FILE (see --help)"), false);
  }
  if (!flags.Has("local")) {
    return Fail(InvalidArgument("give --local (in-process) or --server HOST:PORT (or set "
                                "CLAWPLAN_SERVER)"),
                false);
  }
  Result<AnalysisConfig> config = ParseAnalysisFlags(flags);
  if (!config.ok()) return Fail(config.status(), false);
  const std::string& file = flags.positional()[0];
  const bool quiet = flags.Has("quiet");

  Result<PointPatch> patch = ReadInput(file, *config);
  if (!patch.ok()) return Fail(patch.status(), true);

  AnalysisOptions options = config->analysis;
  const bool show_progress = !quiet && isatty(STDERR_FILENO);
  if (show_progress) {
    options.discriminator.on_progress = [](double f) {
      std::fprintf(stderr, "\r  discriminating %3.0f%%", 100 * f);
      if (f >= 1) std::fputs("\r                      \r", stderr);
    };
  }
  Result<AnalysisReport> report = RunAnalysis(std::move(patch).value(), options);
  if (!report.ok()) {
    // A cloud too small after cropping is a fact about the input.
    return Fail(report.status(), report.status().code() == StatusCode::kInvalidArgument &&
                                     report.status().message().find("points") != std::string::npos);
  }

  grasp::v1::AnalyzeResponse response;
  api::EncodeAnalyzeResponse(*report, options, DetailForOutputs(flags), &response);
  if (Status s = EmitAnalyzeOutputs(flags, file, *config, response); !s.ok()) {
    return Fail(s, false);
  }
  return flags::kExitOk;
}

}  // namespace clawplan::cli
