#include "cli/synth_command.h"

#include <cstdio>

#include "clawplan/io/scan_reader.h"
#include "clawplan/synth/synthetic_wall.h"
#include "clawplan/synth/two_scale_wall.h"
#include "cli/command_line.h"
#include "flags/exit_codes.h"
#include "flags/flag_parser.h"
#include "flags/flag_values.h"

namespace clawplan::cli {
namespace {

void DeclareFlags(flags::FlagParser& f) {
  f.AddValue("nx", "N", "grid columns (default 100)");
  f.AddValue("ny", "N", "grid rows (default 100)");
  f.AddValue("spacing", "LEN", "grid spacing (default 4um, the paper's resampling)");
  f.AddValue("rms", "LEN", "RMS height after plane removal (default 30um)");
  f.AddValue("correlation", "LEN", "correlation length of the Gaussian ACF (default 30um)");
  f.AddValue("jitter", "LEN", "uniform x,y jitter amplitude (default 0: exact grid)");
  f.AddValue("seed", "N", "random seed (default 1)");
  f.AddValue("fine-patch-of", "MACRO",
             "instead: a fine patch of the claw-scale grid MACRO (a synth file): its bicubic "
             "surface plus a um texture (--rms default 7um, --correlation 30um, --spacing 4um)");
  f.AddValue("centre", "X,Y", "with --fine-patch-of: centre of the square patch (lengths)");
  f.AddValue("size", "LEN", "with --fine-patch-of: side of the square patch (default 2mm)");
  f.AddSwitch("help", "show this help");
}

Result<Eigen::Vector2d> ParsePair(const std::string& flag, const std::string& v) {
  const std::size_t comma = v.find(',');
  if (comma == std::string::npos) {
    return InvalidArgument("--" + flag + ": expected X,Y (got '" + v + "')");
  }
  Result<double> x = flags::ParseLengthFlag(flag, v.substr(0, comma));
  if (!x.ok()) return x.status();
  Result<double> y = flags::ParseLengthFlag(flag, v.substr(comma + 1));
  if (!y.ok()) return y.status();
  return Eigen::Vector2d(*x, *y);
}

// synth OUT --fine-patch-of MACRO: MakeFinePatch on the file's grid.
int WriteFinePatch(const flags::FlagParser& f, const std::string& out);

int Fail(const Status& s) { return CommandFailure("synth", s); }

int WriteFinePatch(const flags::FlagParser& f, const std::string& out) {
  const std::string macro_file = *f.Get("fine-patch-of");
  Result<PointPatch> macro = ReadScan(macro_file);
  if (!macro.ok()) return CommandFailure("synth", macro.status(), true);
  if (!f.Has("centre")) return Fail(InvalidArgument("--fine-patch-of needs --centre X,Y"));
  Result<Eigen::Vector2d> centre = ParsePair("centre", *f.Get("centre"));
  if (!centre.ok()) return Fail(centre.status());
  double size = 2e-3;
  FinePatchOptions o;
  o.texture.seed = 1;
  std::size_t seed = 1;
  auto length = [&](const char* name, double& value) -> Status {
    if (auto v = f.Get(name)) {
      Result<double> l = flags::ParseLengthFlag(name, *v);
      if (!l.ok()) return l.status();
      value = *l;
    }
    return Status::Ok();
  };
  for (Status s : {length("size", size), length("spacing", o.spacing_m),
                   length("rms", o.texture.rms_height_m),
                   length("correlation", o.texture.correlation_length_m)}) {
    if (!s.ok()) return Fail(s);
  }
  // The flags' own names (MakeFinePatch would name FinePatchOptions fields).
  if (!(size > 0)) {
    return Fail(InvalidArgument("--size must be > 0 (got '" + *f.Get("size") + "')"));
  }
  if (!(o.spacing_m > 0)) {
    return Fail(InvalidArgument("--spacing must be > 0 (got '" + *f.Get("spacing") + "')"));
  }
  if (auto v = f.Get("seed")) {
    Result<std::size_t> n = flags::ParseCountFlag("seed", *v, 1, 100'000);
    if (!n.ok()) return Fail(n.status());
    seed = *n;
  }
  o.texture.seed = seed;
  // The centre is absolute (as in the files); the patch options are in
  // the macro's stored coordinates.
  const Eigen::Vector2d c = *centre - macro->origin.head<2>();
  o.x_min_m = c.x() - size / 2;
  o.x_max_m = c.x() + size / 2;
  o.y_min_m = c.y() - size / 2;
  o.y_max_m = c.y() + size / 2;
  Result<PointPatch> patch = MakeFinePatch(*macro, o);
  if (!patch.ok()) {
    // A corner off the macro grid: the --centre / --size square does not fit.
    if (patch.status().message().find("lies outside the macro grid") != std::string::npos) {
      return Fail(InvalidArgument("--centre " + *f.Get("centre") + " with --size " +
                                  f.Get("size").value_or("2mm") + ": the square is not inside " +
                                  macro_file + " (" + patch.status().message() + ")"));
    }
    if (patch.status().message().find("(at least 2 nodes along") != std::string::npos) {
      return Fail(InvalidArgument("--size " + f.Get("size").value_or("2mm") +
                                  ": the square needs at least 2 x 2 nodes at --spacing " +
                                  f.Get("spacing").value_or("4um")));
    }
    return Fail(patch.status());
  }
  if (Status s = WriteXyz(out, *patch); !s.ok()) return Fail(s);
  std::printf("wrote %s: fine patch of %s, %zu x %zu points at %.4g um around (%.6g, %.6g) m, "
              "texture RMS %.4g um, correlation %.4g um, seed %zu\n",
              out.c_str(), macro_file.c_str(), patch->width, patch->height, o.spacing_m * 1e6,
              centre->x(), centre->y(), o.texture.rms_height_m * 1e6,
              o.texture.correlation_length_m * 1e6, seed);
  return flags::kExitOk;
}

}  // namespace

int RunSynthCommand(const std::vector<std::string>& args) {
  flags::FlagParser f;
  DeclareFlags(f);
  auto help = [&f] { return "usage: grasp_client synth OUT.xyz [flags]\nflags:\n" + f.Help(); };
  if (auto done = ParseCommandFlags("synth", f, args, help)) return *done;
  if (f.positional().size() != 1) return Fail(InvalidArgument("expected one OUT.xyz"));
  if (f.Has("fine-patch-of")) {
    for (const char* grid : {"nx", "ny", "jitter"}) {
      if (f.Has(grid)) {
        return Fail(InvalidArgument(std::string("--") + grid + " does not go with --fine-patch-of"));
      }
    }
    return WriteFinePatch(f, f.positional()[0]);
  }
  if (f.Has("centre") || f.Has("size")) {
    return Fail(InvalidArgument("--centre and --size go with --fine-patch-of"));
  }
  RoughWallOptions o;
  auto count = [&](const char* name, std::size_t& out) -> Status {
    if (auto v = f.Get(name)) {
      Result<std::size_t> n = flags::ParseCountFlag(name, *v, 1, 100'000);
      if (!n.ok()) return n.status();
      out = *n;
    }
    return Status::Ok();
  };
  auto length = [&](const char* name, double& out) -> Status {
    if (auto v = f.Get(name)) {
      Result<double> l = flags::ParseLengthFlag(name, *v);
      if (!l.ok()) return l.status();
      out = *l;
    }
    return Status::Ok();
  };
  std::size_t seed = 1;
  for (Status s :
       {count("nx", o.nx), count("ny", o.ny), count("seed", seed), length("spacing", o.spacing_m),
        length("rms", o.rms_height_m), length("correlation", o.correlation_length_m),
        length("jitter", o.xy_jitter_m)}) {
    if (!s.ok()) return Fail(s);
  }
  o.seed = seed;
  if (Status s = ValidateRoughWallOptions(o); !s.ok()) return Fail(s);
  const PointPatch wall = MakeGaussianRoughWall(o);
  if (Status s = WriteXyz(f.positional()[0], wall); !s.ok()) return Fail(s);
  std::printf("wrote %s: %zu x %zu points at %.4g um, RMS %.4g um, correlation %.4g um, seed %zu\n",
              f.positional()[0].c_str(), o.nx, o.ny, o.spacing_m * 1e6, o.rms_height_m * 1e6,
              o.correlation_length_m * 1e6, seed);
  return flags::kExitOk;
}

}  // namespace clawplan::cli
