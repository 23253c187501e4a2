#include "cli/synth_command.h"

#include <cstdio>

#include "clawplan/io/scan_reader.h"
#include "clawplan/synth/synthetic_wall.h"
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
  f.AddSwitch("help", "show this help");
}

int Fail(const Status& s) { return CommandFailure("synth", s); }

}  // namespace

int RunSynthCommand(const std::vector<std::string>& args) {
  flags::FlagParser f;
  DeclareFlags(f);
  auto help = [&f] { return "usage: grasp_client synth OUT.xyz [flags]\nflags:\n" + f.Help(); };
  if (auto done = ParseCommandFlags("synth", f, args, help)) return *done;
  if (f.positional().size() != 1) return Fail(InvalidArgument("expected one OUT.xyz"));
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
