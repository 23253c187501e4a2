#include "cli/analyze_command.h"

#include <unistd.h>

#include <cstdio>

#include "cli/analysis_flags.h"
#include "cli/exit_codes.h"
#include "cli/json_report.h"
#include "cli/text_output.h"
#include "core/number_text.h"
#include "core/units.h"
#include "output/graspability_ply.h"
#include "output/graspability_svg.h"

namespace clawplan::cli {
namespace {

void DeclareFlags(FlagParser& f) {
  f.AddSwitch("local", "run the analysis in this process (the only mode in this version)");
  AddAnalysisFlags(f);
  f.AddValue("json", "OUT", "write the JSON report to OUT ('-' for standard output)");
  f.AddSwitch("triangle-details", "add centre, normal and theta of each graspable triangle to the JSON");
  f.AddValue("dump-points", "OUT.xyz", "write the cloud actually analysed (analysis order) as XYZ");
  f.AddValue("svg", "OUT.svg", "top view coloured by height, graspable points marked per direction");
  f.AddValue("ply", "OUT.ply", "the analysed cloud with graspable points coloured (CloudCompare, MeshLab)");
  f.AddSwitch("quiet", "print nothing but errors");
  f.AddSwitch("help", "show this help");
}

std::string Micro(double metres) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g µm", metres * 1e6);
  return buf;
}

void PrintSummary(const std::string& file, const AnalysisConfig& config,
                  const AnalysisReport& report) {
  const DiscriminatorOptions& d = config.analysis.discriminator;
  const DiscriminatorResult& r = report.discrimination;
  std::printf("clawplan analyze: %s\n", file.c_str());
  std::printf("  points read %zu (units %s), analysed %zu%s%s\n", report.input_points,
              config.units_name.c_str(), report.analysed.size(),
              report.wall_frame ? ", in the fitted wall frame" : "",
              report.resample ? ", after resampling" : "");
  if (report.resample) {
    std::printf("  resampled: %s grid %zu x %zu at %s, %zu holes\n",
                ResampleMethodName(report.resample->method), report.resample->grid_width,
                report.resample->grid_height, Micro(report.resample->spacing_m).c_str(),
                report.resample->holes);
  }
  std::printf("  hook radius %s, theta_min %.4g deg\n", Micro(d.hook_radius_m).c_str(),
              RadToDeg(d.theta_min_rad));
  std::printf("  contactable triangles %zu (contacts %zu, boundary contacts %zu excluded)\n",
              r.summary.contactable_triangles, r.summary.contacts,
              d.include_boundary ? 0 : r.summary.contact.boundary_contacts);
  for (const DirectionResult& dir : r.directions) {
    const double share = report.analysed.empty()
                             ? 0
                             : 100.0 * dir.graspable_points.size() / report.analysed.size();
    std::printf("  drag (%+.3g, %+.3g, %+.3g): %zu graspable points (%.2f%%), %zu triangles\n",
                dir.direction.x(), dir.direction.y(), dir.direction.z(),
                dir.graspable_points.size(), share, dir.graspable_triangles.size());
  }
  if (report.roughness) {
    std::printf("  roughness: %s\n", report.roughness->BriefReport().c_str());
    std::printf("  pre-screen: %s\n", report.prescreen->text.c_str());
  } else {
    std::printf("  roughness: %s\n", report.roughness_note.c_str());
  }
  std::printf("  time %.3f s (discriminator %.3f s on %d threads)\n", report.timings.total_s,
              report.timings.discriminate_s, r.summary.contact.threads);
}

int Fail(const Status& status, bool input_error) {
  std::fprintf(stderr, "grasp_client analyze: %s\n", status.message().c_str());
  return ExitCodeFor(status, input_error);
}

}  // namespace

std::string AnalyzeHelp() {
  FlagParser f;
  DeclareFlags(f);
  return "usage: grasp_client analyze FILE --local [flags]\n"
         "Finds where the claw's hook tips can hold on the scanned wall in FILE\n"
         "(.pcd, .ply, .xyz/.txt/.csv/.asc).\n\nflags:\n" +
         f.Help();
}

int RunAnalyzeCommand(const std::vector<std::string>& args) {
  FlagParser flags;
  DeclareFlags(flags);
  if (Status s = flags.Parse(args); !s.ok()) return Fail(s, false);
  if (flags.Has("help")) {
    std::fputs(AnalyzeHelp().c_str(), stdout);
    return kExitOk;
  }
  if (flags.positional().size() != 1) {
    return Fail(InvalidArgument("expected exactly one input FILE (see --help)"), false);
  }
  if (!flags.Has("local")) {
    return Fail(InvalidArgument("give --local: this version analyses in-process only"), false);
  }
  Result<AnalysisConfig> config = ParseAnalysisFlags(flags);
  if (!config.ok()) return Fail(config.status(), false);
  const std::string& file = flags.positional()[0];
  const bool quiet = flags.Has("quiet");

  Result<PointPatch> patch = ReadScan(file, config->read);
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

  if (auto out = flags.Get("dump-points")) {
    if (Status s = WriteXyz(*out, report->analysed); !s.ok()) return Fail(s, false);
  }
  if (flags.Has("svg") || flags.Has("ply")) {
    std::vector<DirectionPoints> sets;
    for (const DirectionResult& d : report->discrimination.directions) {
      sets.push_back({d.direction, d.graspable_points});
    }
    if (auto out = flags.Get("svg")) {
      SvgOptions svg;
      svg.title = "r = " + MicrometreText(options.discriminator.hook_radius_m) +
                  ", theta_min " + NumberText(RadToDeg(options.discriminator.theta_min_rad)) +
                  " deg";
      if (Status s = WriteGraspabilitySvg(*out, report->analysed, sets, svg); !s.ok()) {
        return Fail(s, false);
      }
    }
    if (auto out = flags.Get("ply")) {
      if (Status s = WriteGraspabilityPly(*out, report->analysed, sets); !s.ok()) {
        return Fail(s, false);
      }
    }
  }
  if (auto out = flags.Get("json")) {
    JsonReportOptions json_options;
    json_options.triangle_details = flags.Has("triangle-details");
    json_options.input_file = file;
    json_options.input_units = config->units_name;
    const std::string text = AnalysisToJson(*report, options, json_options).dump(1) + "\n";
    if (Status s = WriteTextOutput(*out, text); !s.ok()) return Fail(s, false);
  }
  if (!quiet && flags.Get("json").value_or("") != "-") PrintSummary(file, *config, *report);
  return kExitOk;
}

}  // namespace clawplan::cli
