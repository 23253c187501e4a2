#include "cli/plan_command.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "api/plan_codec.h"
#include "api/request_codec.h"
#include "clawplan/claw/claw_model_json.h"
#include "clawplan/claw/holding_force.h"
#include "clawplan/claw/pose_planner.h"
#include "clawplan/client/planner_client.h"
#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/io/scan_reader.h"
#include "clawplan/pipeline/analysis.h"
#include "clawplan/pipeline/fine_patches.h"
#include "clawplan/units.h"
#include "cli/analysis_flags.h"
#include "cli/analyze_outputs.h"
#include "cli/command_line.h"
#include "cli/output/graspability_svg.h"
#include "cli/pose_json.h"
#include "cli/remote_common.h"
#include "cli/text_output.h"
#include "flags/exit_codes.h"
#include "flags/flag_values.h"

namespace clawplan::cli {
namespace {

using Json = nlohmann::json;

constexpr double kDefaultDeadlineS = 600;
constexpr int kDefaultAttempts = 1;

void DeclareFlags(flags::FlagParser& f) {
  f.AddSwitch("local", "run the analysis and the planner in this process");
  AddConnectionFlags(f, kDefaultDeadlineS, kDefaultAttempts);
  f.AddSwitch("float", "with --server: send coordinates as float (half the bytes, rounded)");
  AddAnalysisFlags(f);
  f.AddValue("fine-patch", "FILE",
             "a fine (um-spaced) scan of part of the wall, same frame as FILE: hooks are swept "
             "exactly inside it and estimated elsewhere (repeatable)",
             true);
  f.AddValue("claw", "FILE.json", "claw model (default: the paper's claw; see --print-claw)");
  f.AddValue("yaw-range", "DEG", "search yaws in [-DEG, DEG] (default 0: upper claw up the wall)");
  f.AddValue("yaw-step", "DEG", "yaw step of the search (default 5)");
  f.AddValue("step", "LEN", "grid step of the claw centres (default stroke / 8)");
  f.AddValue("top", "K", "poses reported (default 5)");
  f.AddValue("min-separation", "LEN",
             "minimum distance between reported centres, 0 for none (default stroke)");
  f.AddSwitch("return-infeasible",
              "also report the best infeasible poses, after the feasible ones");
  f.AddValue("safety-factor", "S", "holding force must exceed weight x S (default 2)");
  f.AddValue("footprint", "occupancy|bbox",
             "contacts near an empty cell of the coverage grid are dropped (occupancy, the "
             "default: no catch over a hole) or only the bounding-box rule applies (bbox)");
  f.AddValue("coverage-cell", "LEN",
             "cell of the coverage grid and of the occupancy footprint (default 2 x spacing)");
  f.AddValue("json", "OUT", "write poses, per-claw details and summary as JSON ('-' = stdout)");
  f.AddValue("svg", "OUT.svg", "graspability map with the best poses drawn");
  f.AddSwitch("print-claw", "print the claw model as JSON and exit");
  f.AddSwitch("quiet", "no progress and no ranking on stdout");
  f.AddSwitch("help", "show this help");
}

int Fail(const Status& status, bool input_error) {
  return CommandFailure("plan", status, input_error);
}

// "12.0 µm" below a millimetre, "1.250 mm" from there.
std::string Length(double m) {
  char buf[64];
  if (std::abs(m) < 1e-3) {
    std::snprintf(buf, sizeof(buf), "%.1f \u00b5m", m * 1e6);
  } else {
    std::snprintf(buf, sizeof(buf), "%.3f mm", m * 1e3);
  }
  return buf;
}

std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

Result<double> DegreesFlag(const flags::FlagParser& f, const char* flag, double min, double max,
                           bool min_included) {
  const std::string v = *f.Get(flag);
  Result<double> d = ParseNumber(v, std::string("--") + flag);
  if (!d.ok()) return d.status();
  if (!((min_included ? *d >= min : *d > min) && *d <= max)) {
    return InvalidArgument(std::string("--") + flag + " must be in " + (min_included ? "[" : "(") +
                           Format("%g", min) + ", " + Format("%g", max) + "] degrees (got '" + v +
                           "')");
  }
  return *d;
}

std::string Ranking(const PosePlan& plan, const ClawModel& claw) {
  std::string out;
  for (std::size_t k = 0; k < plan.poses.size(); ++k) {
    const ClawPose& p = plan.poses[k];
    out +=
        "#" + std::to_string(k + 1) + " centre (" + Format("%.4f", p.x_m * 1e3) + ", " +
        Format("%.4f", p.y_m * 1e3) + ") mm, yaw " + Format("%.1f", RadToDeg(p.yaw_rad)) + " deg" +
        (p.feasible ? "" : " [infeasible: " + p.infeasible_reason + "]") +
        (p.partial_coverage ? " [partial coverage]" : "") +
        (p.estimated_hooks > 0 ? ", P(feasible) " + Format("%.3f", p.feasible_probability) + " (" +
                                     std::to_string(p.estimated_hooks) + " hooks estimated)"
                               : "") +
        "\n";
    out += "   holding " + Format("%.2f", p.holding.holding_force_n) + " N (weight " +
           Format("%.2f", p.holding.weight_n) + " N), tolerated wall acceleration " +
           Format("%.1f", p.holding.max_wall_acceleration_mps2) +
           " m/s^2 (paper, with driving force: " +
           Format("%.1f", kPaperVibrationAccelerationDrivenMps2) + " m/s^2)\n";
    for (const SecondaryClawResult& c : p.claws) {
      const ClawFigures f = ClawFiguresOf(c);
      char line[256];
      std::snprintf(line, sizeof(line), "   %-6s %d/%zu hooks caught (%d locking)",
                    SecondaryClawName(c.id), c.caught_hooks, c.hooks.size(), c.locking_hooks);
      out += line;
      if (p.estimated_hooks > 0) {
        std::snprintf(line, sizeof(line), ", expected %.2f with the model, P(enough) %.3f",
                      c.expected_caught_hooks, c.enough_hooks_probability);
        out += line;
      }
      if (c.caught_hooks > 0) {
        out += ", travel used " + Length(f.max_travel_m) + " of " + Length(claw.stroke_m) +
               ", angle margin " + Format("%.1f", RadToDeg(f.min_margin_rad)) + " deg, " +
               Format("%.2f", c.holding_force_n) + " N";
      }
      out += "\n";
    }
  }
  return out;
}

Json Vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

// What the outputs need of the analysis, whether it ran here or on a
// server.
struct PlanInputs {
  std::size_t input_points = 0, analysed_points = 0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();          // the analysed cloud's
  PointPatch analysed;                                       // --svg only (remote: asked for)
  std::vector<DirectionPoints> graspable;                    // --svg only, per drag direction
  std::vector<NamedFinePatch> fine_patches;                  // placed in the analysed frame
  std::vector<std::vector<DirectionPoints>> fine_graspable;  // --svg
};

Json FinePatchesJson(const PlanInputs& in) {
  Json patches = Json::array();
  for (const NamedFinePatch& fp : in.fine_patches) {
    patches.push_back({{"name", fp.name}, {"points", fp.patch.size()}});
  }
  return patches;
}

Json PlanJson(const std::string& file, const PlanInputs& in, const ClawModel& claw,
              const PosePlannerOptions& o, const PosePlan& plan) {
  const PosePlannerSummary& s = plan.summary;
  Json poses = Json::array();
  for (std::size_t k = 0; k < plan.poses.size(); ++k) {
    poses.push_back(PlannedPoseJson(plan.poses[k], static_cast<int>(k + 1)));
  }
  return {{"file", file},
          {"input_points", in.input_points},
          {"points", in.analysed_points},
          {"origin_m", Vec(in.origin)},
          {"fine_patches", FinePatchesJson(in)},
          {"coordinates",
           "x_m, y_m, rest_m and contact_centre_m are relative to origin_m, "
           "in the analysed cloud's frame"},
          {"claw", Json::parse(ClawModelToJson(claw))},
          {"options",
           {{"yaw_min_deg", RadToDeg(o.yaw_min_rad)},
            {"yaw_max_deg", RadToDeg(o.yaw_max_rad)},
            {"yaw_step_deg", RadToDeg(o.yaw_step_rad)},
            {"top_k", o.top_k},
            {"safety_factor", o.safety_factor},
            {"min_longitudinal_hooks", o.min_longitudinal_hooks},
            {"min_feasible_probability", o.min_feasible_probability}}},
          {"summary",
           {{"contacts", s.contacts},
            {"poses_searched", s.poses_searched},
            {"poses_covered", s.poses_covered},
            {"poses_evaluated", s.poses_evaluated},
            {"feasible_poses", s.feasible_poses},
            {"yaws", s.yaws},
            {"position_step_m", s.position_step_m},
            {"lateral_tolerance_m", s.lateral_tolerance_m},
            {"nms_min_distance_m", s.nms_min_distance_m},
            {"footprint", PlannerFootprintName(s.footprint)},
            {"occupancy_cell_m", s.occupancy_cell_m},
            {"footprint_dropped_contacts", s.footprint_dropped_contacts},
            {"fine_patch_points", s.fine_patch_points},
            {"fine_patch_contacts", s.fine_patch_contacts},
            {"fine_patch_cell_m", s.fine_patch_cell_m},
            {"catch_model_min_effective_sample_size", s.catch_model.min_effective_sample_size},
            {"fine_patches_s", s.fine_patches_s},
            {"catch_model_s", s.catch_model_s},
            {"grasp_s", s.grasp_s},
            {"sweep_s", s.sweep_s},
            {"total_s", s.total_s}}},
          {"paper_wall_acceleration_driven_mps2", kPaperVibrationAccelerationDrivenMps2},
          {"paper_wall_acceleration_undriven_mps2", kPaperVibrationAccelerationUndrivenMps2},
          {"reason", s.reason},
          {"poses", std::move(poses)}};
}

// How the SVG draws hook `h` of claw `c`: an exact answer (scan or fine
// patch) is a catch at the contact centre or a miss; the catch model's is
// estimated with its P(catch), 1 when a fine patch further along catches
// for sure.
DrawnHook DrawnHookOf(const HookResult& h, const SecondaryClawResult& c, const ClawModel& claw) {
  DrawnHook d;
  const Eigen::Vector2d end = h.rest_xy + claw.stroke_m * c.drag_wall;
  d.rest = {h.rest_xy.x(), h.rest_xy.y(), 0};
  d.end = {end.x(), end.y(), 0};
  if (h.source == CatchSource::kModel) {
    d.kind = DrawnHook::Kind::kEstimated;
    d.probability = h.contact.caught ? 1.0 : std::clamp(h.catch_probability, 0.0, 1.0);
  } else if (h.contact.caught) {
    d.kind = DrawnHook::Kind::kExactCatch;
    d.catch_point = h.contact.contact_centre;
  } else {
    d.kind = DrawnHook::Kind::kExactMiss;
  }
  return d;
}

Status WriteSvg(const std::string& out, const PlanInputs& in, const ClawModel& claw,
                const PosePlan& plan) {
  SvgOptions svg;
  svg.title = "Claw poses: r = " + Length(claw.hook_tip_radius_m) +
              ", theta_min = " + Format("%g", RadToDeg(claw.theta_min_rad)) + " deg, stroke " +
              Length(claw.stroke_m);
  for (std::size_t k = 0; k < plan.poses.size(); ++k) {
    const ClawPose& p = plan.poses[k];
    DrawnPose d;
    d.centre = {p.x_m, p.y_m, 0};
    d.yaw_rad = p.yaw_rad;
    d.rank = static_cast<int>(k + 1);
    d.feasible = p.feasible;
    d.feasible_probability = p.feasible_probability;
    for (const SecondaryClawResult& c : p.claws) {
      for (const HookResult& h : c.hooks) d.hooks.push_back(DrawnHookOf(h, c, claw));
    }
    svg.poses.push_back(std::move(d));
  }
  for (std::size_t k = 0; k < in.fine_patches.size(); ++k) {
    DrawnFinePatch f;
    f.name = in.fine_patches[k].name;
    f.patch = &in.fine_patches[k].patch;
    if (k < in.fine_graspable.size()) f.graspable = in.fine_graspable[k];
    svg.fine_patches.push_back(std::move(f));
  }
  return WriteGraspabilitySvg(out, in.analysed, in.graspable, svg);
}

// The claw of --claw (a bad file is an input error), else the paper's.
Result<ClawModel> ReadClawFlag(const flags::FlagParser& flags) {
  ClawModel claw;
  if (auto path = flags.Get("claw")) {
    Result<ClawModel> c = ReadClawModelFile(*path);
    if (!c.ok()) return c.status();
    claw = *c;
  }
  return claw;
}

// OK when the arguments ask for a plan: no flag that plan refuses, one
// input FILE, --local.
Status CheckPlanArguments(const flags::FlagParser& flags) {
  if (flags.Has("occupancy-cell")) {
    return InvalidArgument(
        "--occupancy-cell is not a plan flag: plan's footprint is --footprint with the coverage "
        "grid's cell (--coverage-cell)");
  }
  for (const char* refused : {"direction", "claw-directions", "include-boundary"}) {
    if (flags.Has(refused)) {
      return InvalidArgument(std::string("--") + refused +
                             " is not a plan flag: the claw model gives the drag "
                             "directions and boundary contacts are always excluded");
    }
  }
  if (flags.positional().size() != 1) {
    return InvalidArgument("expected exactly one input FILE (see --help)");
  }
  const bool server_flag = flags.Source("server") == flags::ValueSource::kCommandLine;
  if (flags.Has("local") ? server_flag : !flags.Has("server")) {
    return InvalidArgument(
        "give --local (in-process) or --server HOST:PORT (or set CLAWPLAN_SERVER), one of them");
  }
  if (flags.Has("float") && flags.Has("local")) {
    return InvalidArgument("--float goes with --server");
  }
  return Status::Ok();
}

// The planner's options from the plan flags (--yaw-range, --yaw-step,
// --step, --top, --min-separation, --return-infeasible, --safety-factor) and the analysis's
// threads and tolerance; validated.
Result<PosePlannerOptions> ParsePlannerFlags(const flags::FlagParser& flags,
                                             const AnalysisOptions& analysis) {
  PosePlannerOptions options;
  if (flags.Has("yaw-range")) {
    Result<double> r = DegreesFlag(flags, "yaw-range", 0, 180, true);
    if (!r.ok()) return r.status();
    options.yaw_min_rad = -DegToRad(*r);
    options.yaw_max_rad = DegToRad(*r);
  }
  if (flags.Has("yaw-step")) {
    Result<double> r = DegreesFlag(flags, "yaw-step", 0, 360, false);
    if (!r.ok()) return r.status();
    options.yaw_step_rad = DegToRad(*r);
  }
  if (auto v = flags.Get("step")) {
    Result<double> s = flags::ParseLengthFlag("step", *v);
    if (!s.ok()) return s.status();
    if (!(*s > 0)) return InvalidArgument("--step must be > 0 (got '" + *v + "')");
    options.position_step_m = *s;
  }
  if (auto v = flags.Get("top")) {
    Result<std::size_t> k = flags::ParseCountFlag("top", *v, 1, 100000);
    if (!k.ok()) return k.status();
    options.top_k = static_cast<int>(*k);
  }
  if (auto v = flags.Get("min-separation")) {
    Result<double> s = flags::ParseLengthFlag("min-separation", *v);
    if (!s.ok()) return s.status();
    if (!(*s >= 0)) return InvalidArgument("--min-separation must be >= 0 (got '" + *v + "')");
    options.nms_min_distance_m = *s > 0 ? *s : kNoMinimumSeparation;
  }
  if (auto v = flags.Get("safety-factor")) {
    Result<double> s = ParseNumber(*v, "--safety-factor");
    if (!s.ok()) return s.status();
    if (!(*s >= 1)) return InvalidArgument("--safety-factor must be >= 1 (got '" + *v + "')");
    options.safety_factor = *s;
  }
  if (auto v = flags.Get("footprint")) {
    if (*v == "occupancy") {
      options.footprint = PlannerFootprint::kOccupancy;
    } else if (*v == "bbox") {
      options.footprint = PlannerFootprint::kBoundingBox;
    } else {
      return InvalidArgument("--footprint: expected occupancy or bbox (got '" + *v + "')");
    }
  }
  if (auto v = flags.Get("coverage-cell")) {
    Result<double> c = flags::ParseLengthFlag("coverage-cell", *v);
    if (!c.ok()) return c.status();
    if (!(*c > 0)) return InvalidArgument("--coverage-cell must be > 0 (got '" + *v + "')");
    options.coverage_cell_m = *c;
  }
  options.return_infeasible = flags.Has("return-infeasible");
  options.num_threads = analysis.discriminator.num_threads;
  options.discriminator_tolerance = analysis.discriminator.tolerance;
  CLAWPLAN_RETURN_IF_ERROR(ValidatePosePlannerOptions(options));
  return options;
}

// The analysis of `analyze`, with the claw's tip, theta_min and yaw-0
// drag directions: its contacts are what the planner needs. Progress on a
// terminal's stderr unless `quiet`.
void UseClawForAnalysis(const ClawModel& claw, bool quiet, AnalysisOptions& analysis) {
  DiscriminatorOptions& d = analysis.discriminator;
  d.hook_radius_m = claw.hook_tip_radius_m;
  d.theta_min_rad = claw.theta_min_rad;
  d.include_boundary = false;
  d.footprint.reset();
  d.occupancy_cell_m = 0;  // the planner applies its own footprint (--footprint)
  d.drag_directions.clear();
  for (const SecondaryClawModel& c : claw.claws) {
    const Eigen::Vector2d u = UnitDragDirection(c);
    d.drag_directions.emplace_back(u.x(), u.y(), 0);
  }
  if (!quiet && isatty(STDERR_FILENO)) {
    d.on_progress = [](double f) {
      std::fprintf(stderr, "\r  discriminating %3.0f%%", 100 * f);
      if (f >= 1) std::fputs("\r                      \r", stderr);
    };
  }
}

// The text on stdout: counts, the claw, then the ranking or why no pose.
std::string PlanText(const std::string& file, const PlanInputs& in, const ClawModel& claw,
                     const PosePlannerOptions& options, const PosePlan& plan) {
  const PosePlannerSummary& s = plan.summary;
  std::string text = file + ": " + std::to_string(in.analysed_points) + " points analysed, " +
                     std::to_string(s.contacts) + " contacts; " + std::to_string(s.poses_searched) +
                     " poses searched (" + std::to_string(s.yaws) +
                     (s.yaws == 1 ? " yaw" : " yaws") + "), " + std::to_string(s.feasible_poses) +
                     " feasible\n";
  text += "claw: stroke " + Length(claw.stroke_m) + ", tip radius " +
          Length(claw.hook_tip_radius_m) + ", driving force " + Format("%g", claw.driving_force_n) +
          " N per secondary claw, weight " + Format("%.2f", claw.mass_kg * kStandardGravityMps2) +
          " N (needs > " +
          Format("%.2f", claw.mass_kg * kStandardGravityMps2 * options.safety_factor) + " N)\n";
  if (s.fine_patches > 0) {
    text += std::to_string(s.fine_patches) + " fine patch" + (s.fine_patches == 1 ? "" : "es") +
            " (" + std::to_string(s.fine_patch_points) + " points, " +
            std::to_string(s.fine_patch_contacts) +
            " contacts): hooks inside them are exact, the others estimated by the catch model "
            "(smallest effective sample size " +
            Format("%.1f", s.catch_model.min_effective_sample_size) + ")\n";
  }
  if (plan.poses.empty()) {
    text += "no feasible pose: " + s.reason + "\n";
  } else {
    text += Ranking(plan, claw);
  }
  return text;
}

// --json and --svg, when given.
Status WriteOutputs(const flags::FlagParser& flags, const std::string& file, const PlanInputs& in,
                    const ClawModel& claw, const PosePlannerOptions& options,
                    const PosePlan& plan) {
  if (auto out = flags.Get("json")) {
    const Json doc = PlanJson(file, in, claw, options, plan);
    CLAWPLAN_RETURN_IF_ERROR(WriteTextOutput(*out, doc.dump(2) + "\n"));
  }
  if (auto out = flags.Get("svg")) CLAWPLAN_RETURN_IF_ERROR(WriteSvg(*out, in, claw, plan));
  return Status::Ok();
}

}  // namespace

std::string PlanHelp() {
  flags::FlagParser f;
  DeclareFlags(f);
  return "usage: grasp_client plan FILE --local|--server HOST:PORT [--fine-patch F]... [flags]\n"
         "       grasp_client plan --print-claw [--claw FILE.json]\n"
         "Recommends claw poses (centre, yaw) on the scanned wall in FILE: every secondary\n"
         "claw's hooks are dragged over the graspable ground; a pose is feasible when the\n"
         "upper and lower claws catch and the holding force exceeds weight x safety factor.\n"
         "The scan is prepared as by 'analyze' (--wall-frame, --crop, --resample);\n"
         "--hook-radius and --theta-min override the claw file.\n"
         "--fine-patch FILE (repeatable) adds a fine scan of part of the wall (same frame):\n"
         "hooks inside it are swept exactly, the others get P(catch) from a catch model\n"
         "learned from the fine patches along the claw-scale scan's slope (docs/multiscale.md).\n"
         "--server HOST:PORT plans on a grasp_server (PlanGrasp) with the same "
         "outputs.\n\nflags:\n" +
         f.Help();
}

namespace {

// The graspable points of a placed fine patch for the claw's yaw-0 drag
// directions, for the SVG inset (the planner computes its own, per yaw).
Result<std::vector<DirectionPoints>> FineGraspable(const PointPatch& patch, const ClawModel& claw,
                                                   const AnalysisOptions& analysis) {
  DiscriminatorOptions d = analysis.discriminator;
  d.on_progress = nullptr;
  Result<DiscriminatorResult> r = Discriminate(patch.points, d);
  if (!r.ok()) return r.status();
  std::vector<DirectionPoints> sets;
  for (const DirectionResult& dr : r->directions)
    sets.push_back({dr.direction, dr.graspable_points});
  return sets;
}

// The plan in this process.
Result<PosePlan> PlanHere(const flags::FlagParser& flags, PointPatch patch, const ClawModel& claw,
                          const AnalysisOptions& analysis, const PosePlannerOptions& options,
                          PlanInputs& in, bool& input_error) {
  Result<AnalysisReport> report = RunAnalysis(std::move(patch), analysis);
  if (!report.ok()) {
    input_error = report.status().code() == StatusCode::kInvalidArgument &&
                  report.status().message().find("points") != std::string::npos;
    return report.status();
  }
  // A fine patch that does not fit the scan (outside it, overlapping
  // another, too coarse) is bad input, as the server's INVALID_ARGUMENT is
  // for --server.
  auto bad_patch = [](const Status& s) {
    return s.code() == StatusCode::kInvalidArgument && s.message().rfind("fine_patches[", 0) == 0;
  };
  if (Status s = PlaceFinePatches(*report, in.fine_patches); !s.ok()) {
    input_error = bad_patch(s);
    return s;
  }
  Result<PosePlan> plan =
      PlanClawPoses(MakePlanningScene(*report, in.fine_patches, true), claw, options);
  if (!plan.ok()) {
    input_error = bad_patch(plan.status());
    return plan.status();
  }
  in.input_points = report->input_points;
  in.analysed_points = report->analysed.size();
  in.origin = report->analysed.origin;
  if (flags.Has("svg")) {
    for (const DirectionResult& d : report->discrimination.directions) {
      in.graspable.push_back({d.direction, d.graspable_points});
    }
    for (const NamedFinePatch& fp : in.fine_patches) {
      Result<std::vector<DirectionPoints>> g = FineGraspable(fp.patch, claw, analysis);
      if (!g.ok()) return g.status();
      in.fine_graspable.push_back(std::move(*g));
    }
    in.analysed = std::move(report->analysed);
  }
  return plan;
}

// The plan on a grasp_server (PlanGrasp); errors say "server ADDR: ...".
Result<PosePlan> PlanOnServer(const flags::FlagParser& flags, const PointPatch& patch,
                              const ClawModel& claw, const AnalysisOptions& analysis,
                              const PosePlannerOptions& options, PlanInputs& in,
                              std::string& error) {
  Result<client::ClientOptions> connection =
      ParseConnectionFlags(flags, kDefaultDeadlineS, kDefaultAttempts);
  if (!connection.ok()) return connection.status();
  grasp::v1::ResultDetail detail;
  detail.set_analysed_cloud(flags.Has("svg"));
  grasp::v1::PlanGraspRequest request;
  *request.mutable_analysis() =
      api::EncodeAnalyzeRequest(patch, analysis, detail, flags.Has("float"));
  api::AddFinePatches(in.fine_patches, flags.Has("float"), request.mutable_analysis());
  *request.mutable_claw() = api::EncodeClawModel(claw);
  *request.mutable_search() = api::EncodePoseSearch(options);
  Result<std::unique_ptr<client::PlannerClient>> client =
      client::PlannerClient::Connect(*connection);
  if (!client.ok()) return client.status();
  Result<grasp::v1::PlanGraspResponse> response = (*client)->PlanGrasp(request);
  if (!response.ok()) {
    error = ServerError(*connection, response.status());
    return response.status();
  }
  Result<PosePlan> plan =
      api::DecodePosePlan(response->poses(), response->no_pose_reason(), response->summary());
  if (!plan.ok()) return plan.status();
  const grasp::v1::AnalyzeResponse& a = response->analysis();
  in.input_points = a.points_received();
  in.analysed_points = a.points_analysed();
  const grasp::v1::Vec3& o = response->summary().origin_m();
  in.origin = {o.x(), o.y(), o.z()};
  if (flags.Has("svg")) {
    in.analysed = AnalysedCloud(a.analysed_cloud(), flags.positional()[0]);
    for (const grasp::v1::DirectionResult& d : a.directions()) {
      in.graspable.push_back(
          {{d.direction().x(), d.direction().y(), d.direction().z()},
           {d.graspable_point_indices().begin(), d.graspable_point_indices().end()}});
    }
    // The fine patches in the analysed frame, for the drawing: placed as
    // the server placed its own copies, with the wall frame it reports
    // (exact doubles on the wire, so the same points).
    AnalysisReport placed;
    placed.analysed.origin = in.analysed.origin;
    if (a.has_wall_frame()) {
      const grasp::v1::WallFrame& f = a.wall_frame();
      WallFrame frame;
      frame.rotation.row(0) << f.x_axis().x(), f.x_axis().y(), f.x_axis().z();
      frame.rotation.row(1) << f.y_axis().x(), f.y_axis().y(), f.y_axis().z();
      frame.rotation.row(2) << f.z_axis().x(), f.z_axis().y(), f.z_axis().z();
      frame.origin = {f.origin_m().x(), f.origin_m().y(), f.origin_m().z()};
      placed.wall_frame = frame;
    }
    CLAWPLAN_RETURN_IF_ERROR(PlaceFinePatches(placed, in.fine_patches));
    // The server does not send the patches' graspable points (the plan's
    // catches are in the answer): the insets' graspable ground is found
    // here, with the same discriminator and options.
    for (const NamedFinePatch& fp : in.fine_patches) {
      Result<std::vector<DirectionPoints>> g = FineGraspable(fp.patch, claw, analysis);
      if (!g.ok()) return g.status();
      in.fine_graspable.push_back(std::move(*g));
    }
  }
  return plan;
}

}  // namespace

int RunPlanCommand(const std::vector<std::string>& args) {
  flags::FlagParser flags;
  DeclareFlags(flags);
  if (auto done = ParseCommandFlags("plan", flags, args, PlanHelp)) return *done;
  Result<ClawModel> read_claw = ReadClawFlag(flags);
  if (!read_claw.ok()) return Fail(read_claw.status(), true);
  ClawModel claw = *read_claw;
  if (flags.Has("print-claw")) {
    std::fputs(ClawModelToJson(claw).c_str(), stdout);
    return flags::kExitOk;
  }
  if (Status s = CheckPlanArguments(flags); !s.ok()) return Fail(s, false);
  Result<AnalysisConfig> config = ParseAnalysisFlags(flags);
  if (!config.ok()) return Fail(config.status(), false);
  AnalysisOptions analysis = config->analysis;
  if (flags.Has("hook-radius")) claw.hook_tip_radius_m = analysis.discriminator.hook_radius_m;
  if (flags.Has("theta-min")) claw.theta_min_rad = analysis.discriminator.theta_min_rad;
  if (Status s = ValidateClawModel(claw); !s.ok()) return Fail(s, false);
  Result<PosePlannerOptions> options = ParsePlannerFlags(flags, analysis);
  if (!options.ok()) return Fail(options.status(), false);

  const std::string& file = flags.positional()[0];
  const bool quiet = flags.Has("quiet");
  Result<PointPatch> patch = ReadScan(file, config->read);
  if (!patch.ok()) return Fail(patch.status(), true);
  PlanInputs in;
  for (const std::string& fine : flags.GetAll("fine-patch")) {
    Result<PointPatch> fp = ReadScan(fine, config->read);
    if (!fp.ok()) return Fail(fp.status(), true);
    in.fine_patches.push_back({fine, std::move(fp).value()});
  }
  UseClawForAnalysis(claw, quiet, analysis);
  bool input_error = false;
  std::string server_error;
  Result<PosePlan> plan =
      !flags.Has("local")
          ? PlanOnServer(flags, *patch, claw, analysis, *options, in, server_error)
          : PlanHere(flags, std::move(patch).value(), claw, analysis, *options, in, input_error);
  if (!plan.ok()) {
    if (!server_error.empty()) {
      const Status& s = plan.status();
      return PrintError("plan", server_error,
                        flags::ExitCodeFor(s, s.code() == StatusCode::kInvalidArgument));
    }
    return Fail(plan.status(), input_error);
  }

  if (!quiet && flags.Get("json") != std::optional<std::string>("-")) {
    std::fputs(PlanText(file, in, claw, *options, *plan).c_str(), stdout);
  }
  if (Status s = WriteOutputs(flags, file, in, claw, *options, *plan); !s.ok()) {
    return Fail(s, false);
  }
  return flags::kExitOk;
}

}  // namespace clawplan::cli
