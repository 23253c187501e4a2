#include "cli/profile_command.h"

#include <cstdio>
#include <tuple>

#include <nlohmann/json.hpp>

#include "clawplan/frame/wall_frame.h"
#include "clawplan/io/scan_reader.h"
#include "clawplan/profile/curve_typing.h"
#include "clawplan/profile/discriminator_2d.h"
#include "clawplan/profile/profile_extraction.h"
#include "clawplan/units.h"
#include "cli/command_line.h"
#include "cli/text_output.h"
#include "flags/exit_codes.h"
#include "flags/flag_parser.h"
#include "flags/flag_values.h"

namespace clawplan::cli {
namespace {

void DeclareFlags(flags::FlagParser& f) {
  f.AddSwitch("local", "run in this process (the only mode in this version)");
  f.AddValue("units", "m|mm|um", "unit of the coordinates in the input file (default m)");
  f.AddSwitch("wall-frame", "fit the wall plane first and take the profile in the wall frame");
  f.AddValue("through", "X,Y", "a point of the line (lengths; default 0,0 = the local origin)");
  f.AddValue("line-direction", "DX,DY",
             "direction of the line in the wall plane (default 0,1: up)");
  f.AddValue("band", "LEN", "half-width of the band of points taken (default 10um)");
  f.AddValue("bin", "LEN", "average points into bins of this length along the line (default off)");
  f.AddValue("datum", "LEN", "datum length l of the interpolation (default off)");
  f.AddValue("hook-radius", "LEN", "hook-tip radius r (default 10um)");
  f.AddValue("theta-min", "DEG", "minimum graspable angle (default 40)");
  f.AddSwitch("drag-up", "drag the hook up the wall, d = (0, +1), instead of down");
  f.AddSwitch("include-boundary", "keep segments whose circles reach past the profile's ends");
  f.AddValue("json", "OUT", "write a JSON report ('-' for standard output)");
  f.AddSwitch("help", "show this help");
}

int Fail(const Status& s, bool input_error = false) {
  return CommandFailure("profile", s, input_error);
}

// The length given with --FLAG, or `fallback` if the flag is absent.
Result<double> Length(const flags::FlagParser& f, const std::string& flag, double fallback) {
  const auto v = f.Get(flag);
  if (!v) return fallback;
  return flags::ParseLengthFlag(flag, *v);
}

}  // namespace

int RunProfileCommand(const std::vector<std::string>& args) {
  flags::FlagParser f;
  DeclareFlags(f);
  auto help = [&f] {
    return "usage: grasp_client profile FILE --local [flags]\nflags:\n" + f.Help();
  };
  if (auto done = ParseCommandFlags("profile", f, args, help)) return *done;
  if (f.positional().size() != 1) return Fail(InvalidArgument("expected exactly one input FILE"));
  if (!f.Has("local"))
    return Fail(InvalidArgument("give --local: this version runs in-process only"));

  ScanReadOptions read;
  if (auto u = f.Get("units")) {
    Result<LengthUnit> unit = ParseLengthUnit(*u);
    if (!unit.ok()) return Fail(InvalidArgument("--units: " + unit.status().message()));
    read.units = *unit;
  }
  ProfileExtractionOptions extraction;
  Discriminator2DOptions disc;
  if (auto v = f.Get("through")) {
    Result<Eigen::Vector2d> p = flags::ParsePairFlag("through", *v, flags::FlagValueKind::kLength);
    if (!p.ok()) return Fail(p.status());
    extraction.line_point = *p;
  }
  if (auto v = f.Get("line-direction")) {
    Result<Eigen::Vector2d> d =
        flags::ParsePairFlag("line-direction", *v, flags::FlagValueKind::kNumber);
    if (!d.ok()) return Fail(d.status());
    extraction.line_direction = *d;
  }
  for (auto [flag, target, fallback] : {std::tuple{"band", &extraction.half_width, 10e-6},
                                        std::tuple{"bin", &extraction.bin_length, 0.0},
                                        std::tuple{"datum", &disc.datum_length, 0.0},
                                        std::tuple{"hook-radius", &disc.hook_radius, 10e-6}}) {
    Result<double> x = Length(f, flag, fallback);
    if (!x.ok()) return Fail(x.status());
    *target = *x;
  }
  if (auto v = f.Get("theta-min")) {
    Result<double> t = ParseNumber(*v, "--theta-min");
    if (!t.ok()) return Fail(t.status());
    disc.theta_min = DegToRad(*t);
  }
  if (f.Has("drag-up")) disc.drag_direction = Eigen::Vector2d(0, 1);
  disc.include_boundary = f.Has("include-boundary");
  if (Status s = extraction.Validate(); !s.ok()) return Fail(s);
  if (Status s = disc.Validate(); !s.ok()) return Fail(s);

  const std::string& file = f.positional()[0];
  Result<PointPatch> patch = ReadScan(file, read);
  if (!patch.ok()) return Fail(patch.status(), true);
  if (f.Has("wall-frame")) {
    Result<WallFrame> frame = EstimateWallFrame(*patch);
    if (!frame.ok()) return Fail(frame.status(), true);
    if (Status s = ApplyWallFrame(*frame, *patch); !s.ok()) return Fail(s, true);
  }
  ProfileExtractionStats stats;
  Result<Profile> profile = ExtractProfile(*patch, extraction, &stats);
  if (!profile.ok()) return Fail(profile.status(), true);
  Result<Discriminator2DResult> result = Discriminate2D(*profile, disc);
  if (!result.ok()) return Fail(result.status(), true);
  CurveTypingOptions typing_options;
  typing_options.theta_min = disc.theta_min;
  Result<CurveTyping> typing = TypeCurves(result->profile, typing_options);
  if (!typing.ok()) return Fail(typing.status(), true);

  const auto& sum = result->summary;
  std::size_t counts[3] = {0, 0, 0};
  for (const CurveStretch& s : typing->stretches) ++counts[static_cast<int>(s.type)];
  if (f.Get("json").value_or("") != "-") {
    std::printf("clawplan profile: %s\n", file.c_str());
    std::printf("  band: %zu points within %.4g um of the line, %zu profile samples\n",
                stats.num_in_band, extraction.half_width * 1e6, stats.num_samples);
    std::printf("  interpolated to %zu points, %zu segments (%zu contactable, %zu boundary)\n",
                sum.num_points, sum.num_segments, sum.num_contactable_segments,
                sum.num_boundary_contacts);
    std::printf("  graspable: %zu segments, %zu points (drag %s, r %.4g um, theta_min %.4g deg)\n",
                sum.num_graspable_segments, sum.num_graspable_points,
                f.Has("drag-up") ? "up" : "down", disc.hook_radius * 1e6, RadToDeg(disc.theta_min));
    std::printf(
        "  curve types: %zu A (no groove), %zu B (groove), %zu C (graspable from below only)\n",
        counts[0], counts[1], counts[2]);
  }
  if (auto out = f.Get("json")) {
    nlohmann::json doc;
    doc["input"] = {{"file", file}, {"points_in_band", stats.num_in_band}};
    doc["profile"] = nlohmann::json::array();
    for (const ProfilePoint& p : result->profile.points) doc["profile"].push_back({p.u, p.v});
    doc["graspable_point_indices"] = result->graspable_points;
    doc["summary"] = {{"points", sum.num_points},
                      {"segments", sum.num_segments},
                      {"contactable_segments", sum.num_contactable_segments},
                      {"graspable_segments", sum.num_graspable_segments},
                      {"graspable_points", sum.num_graspable_points},
                      {"boundary_segments", sum.num_boundary_contacts}};
    doc["curve_types"] = nlohmann::json::array();
    for (const CurveStretch& s : typing->stretches) {
      doc["curve_types"].push_back({{"first", s.first_index},
                                    {"last", s.last_index},
                                    {"type", CurveTypeName(s.type)},
                                    {"v_min_m", s.v_min},
                                    {"v_max_m", s.v_max}});
    }
    if (Status s = WriteTextOutput(*out, doc.dump(1) + "\n"); !s.ok()) return Fail(s);
  }
  return flags::kExitOk;
}

}  // namespace clawplan::cli
