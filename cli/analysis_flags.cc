#include "cli/analysis_flags.h"

#include <vector>

#include "clawplan/units.h"
#include "flags/flag_values.h"

namespace clawplan::cli {
namespace {

// The largest --threads and --max-points accepted.
constexpr std::size_t kMaxCountFlag = 4'000'000'000;

}  // namespace

void AddAnalysisFlags(flags::FlagParser& f) {
  f.AddValue("units", "m|mm|um", "unit of the coordinates in the input file (default m)");
  f.AddSwitch("drop-non-finite",
              "drop NaN/Inf points instead of rejecting the file (indices then refer to the "
              "points kept; the JSON counts the dropped ones)");
  f.AddValue("hook-radius", "LEN", "hook-tip radius r, e.g. 10um, 0.01mm, 1e-5 (default 10um)");
  f.AddValue("theta-min", "DEG", "minimum graspable angle theta_min in degrees (default 40)");
  f.AddValue("direction", "X,Y,Z", "drag direction of the hook tip (default 0,-1,0)", true);
  f.AddSwitch("claw-directions",
              "the four secondary claws' drag directions: upper 0,-1,0, lower 0,1,0, "
              "left 1,0,0, right -1,0,0");
  f.AddSwitch("include-boundary", "count contacts whose ball is not inside the footprint");
  f.AddValue("occupancy-cell", "LEN",
             "occupancy footprint: contacts near an empty cell of this size count as boundary "
             "(holes, ragged edges; default: the bounding box only)");
  f.AddValue("resample", "SPACING", "resample onto a regular grid of this spacing (paper: 4um)");
  f.AddValue("resample-method", "auto|bicubic|scattered", "resampling method (default auto)");
  f.AddValue("crop", "X0,X1,Y0,Y1", "crop to this rectangle (lengths, after the wall frame)");
  f.AddSwitch("wall-frame", "estimate the wall plane and analyse in the wall frame");
  f.AddValue("up", "X,Y,Z", "up-the-wall direction in input coordinates (default 0,1,0)");
  f.AddValue("threads", "N", "worker threads, 0 = all cores (default 0)");
  f.AddValue("gaussian-cutoff", "LEN", "Gaussian roughness filter cut-off (default off)");
  f.AddSwitch("no-roughness", "skip the roughness parameters");
  f.AddValue("max-points", "N", "refuse to analyse more points than this (default 25000000)");
}

Result<PointPatch> ReadInput(const std::string& file, AnalysisConfig& config) {
  ScanReadOptions read = config.read;
  read.dropped_non_finite_count = &config.dropped_non_finite;
  return ReadScan(file, read);
}

Result<AnalysisConfig> ParseAnalysisFlags(const flags::FlagParser& f) {
  AnalysisConfig c;
  DiscriminatorOptions& d = c.analysis.discriminator;
  c.analysis.max_points = 25'000'000;
  if (auto v = f.Get("units")) {
    Result<LengthUnit> u = ParseLengthUnit(*v);
    if (!u.ok()) return InvalidArgument("--units: " + u.status().message());
    c.read.units = *u;
    c.units_name = *v;
  }
  c.read.drop_non_finite = f.Has("drop-non-finite");
  if (auto v = f.Get("hook-radius")) {
    Result<double> r = flags::ParseLengthFlag("hook-radius", *v);
    if (!r.ok()) return r.status();
    if (*r <= 0) return InvalidArgument("--hook-radius must be > 0 (got '" + *v + "')");
    d.hook_radius_m = *r;
  }
  if (auto v = f.Get("theta-min")) {
    Result<double> t = ParseNumber(*v, "--theta-min");
    if (!t.ok()) return t.status();
    if (*t < 0 || *t >= 90) {
      return InvalidArgument("--theta-min must be in [0, 90) degrees (got '" + *v + "')");
    }
    d.theta_min_rad = DegToRad(*t);
  }
  std::vector<Eigen::Vector3d> directions;
  if (f.Has("claw-directions")) directions = ClawDragDirections();
  for (const std::string& v : f.GetAll("direction")) {
    Result<Eigen::Vector3d> dir = flags::ParseVectorFlag("direction", v);
    if (!dir.ok()) return dir.status();
    directions.push_back(*dir);
  }
  if (!directions.empty()) d.drag_directions = directions;
  d.include_boundary = f.Has("include-boundary");
  if (auto v = f.Get("occupancy-cell")) {
    Result<double> c = flags::ParseLengthFlag("occupancy-cell", *v);
    if (!c.ok()) return c.status();
    if (!(*c > 0)) return InvalidArgument("--occupancy-cell must be > 0 (got '" + *v + "')");
    d.occupancy_cell_m = *c;
  }
  if (auto v = f.Get("threads")) {
    Result<std::size_t> t = flags::ParseCountFlag("threads", *v, 0, 1024);
    if (!t.ok()) return t.status();
    d.num_threads = static_cast<int>(*t);
  }
  if (auto v = f.Get("resample")) {
    Result<double> s = flags::ParseLengthFlag("resample", *v);
    if (!s.ok()) return s.status();
    if (*s <= 0) return InvalidArgument("--resample spacing must be > 0 (got '" + *v + "')");
    ResampleOptions r;
    r.spacing_m = *s;
    if (auto m = f.Get("resample-method")) {
      if (*m == "auto")
        r.method = ResampleMethod::kAuto;
      else if (*m == "bicubic")
        r.method = ResampleMethod::kBicubic;
      else if (*m == "scattered")
        r.method = ResampleMethod::kScattered;
      else
        return InvalidArgument("--resample-method: expected auto, bicubic or scattered (got '" +
                               *m + "')");
    }
    c.analysis.resample = r;
  } else if (f.Has("resample-method")) {
    return InvalidArgument("--resample-method needs --resample SPACING");
  }
  if (auto v = f.Get("crop")) {
    double b[4];
    CLAWPLAN_RETURN_IF_ERROR(
        flags::ParseListFlag("crop", *v, flags::FlagValueKind::kLength, "X0,X1,Y0,Y1", b));
    if (b[0] >= b[1] || b[2] >= b[3]) {
      return InvalidArgument("--crop: need X0 < X1 and Y0 < Y1 (got '" + *v + "')");
    }
    c.analysis.crop = Rect{b[0], b[1], b[2], b[3]};
  }
  c.analysis.estimate_wall_frame = f.Has("wall-frame");
  if (auto v = f.Get("up")) {
    if (!c.analysis.estimate_wall_frame) return InvalidArgument("--up needs --wall-frame");
    Result<Eigen::Vector3d> up = flags::ParseVectorFlag("up", *v);
    if (!up.ok()) return up.status();
    c.analysis.wall_frame.up = *up;
  }
  if (auto v = f.Get("gaussian-cutoff")) {
    Result<double> g = flags::ParseLengthFlag("gaussian-cutoff", *v);
    if (!g.ok()) return g.status();
    if (*g <= 0) return InvalidArgument("--gaussian-cutoff must be > 0 (got '" + *v + "')");
    c.analysis.roughness.gaussian_cutoff_m = *g;
  }
  c.analysis.compute_roughness = !f.Has("no-roughness");
  if (auto v = f.Get("max-points")) {
    Result<std::size_t> m = flags::ParseCountFlag("max-points", *v, 0, kMaxCountFlag);
    if (!m.ok()) return m.status();
    c.analysis.max_points = *m;
    if (c.analysis.resample) c.analysis.resample->max_points = *m;
  }
  return c;
}

}  // namespace clawplan::cli
