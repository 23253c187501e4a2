#include "clawplan/synth/synthetic_wall.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "clawplan/number_text.h"
#include "clawplan/roughness/least_squares_plane.h"

// This file is compiled with -ffp-contract=off (see CMakeLists.txt): no
// fused multiply-add may change the rounding between compilers/targets.

namespace clawplan {
namespace {

// ---------------------------------------------------------------------------
// Portable elementary functions: only +, -, *, /, floor, frexp and ldexp
// (all exact or correctly rounded under IEEE-754), so the results do not
// depend on the platform's libm. Accuracy ~1e-16 relative on the ranges used.

constexpr double kLn2 = 0.693147180559945309417;
constexpr double kLn2Hi = 6.93147180369123816490e-01;  // Cody-Waite split
constexpr double kLn2Lo = 1.90821492927058770002e-10;
constexpr double kSqrtHalf = 0.707106781186547524401;
constexpr double kTwoPi = 6.28318530717958647693;

// ln(u) for finite u > 0.
double PortableLog(double u) {
  int e = 0;
  double m = std::frexp(u, &e);  // u = m * 2^e, m in [0.5, 1)
  if (m < kSqrtHalf) {
    m *= 2.0;
    --e;
  }  // m in [sqrt(1/2), sqrt(2)): |s| <= 0.1716
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  // ln m = 2 atanh(s) = 2 s sum_k s^(2k) / (2k + 1), k = 0..11.
  double p = 1.0 / 23.0;
  for (int k = 10; k >= 0; --k) p = p * s2 + 1.0 / static_cast<double>(2 * k + 1);
  return static_cast<double>(e) * kLn2 + 2.0 * s * p;
}

// exp(x) for x <= 0 (0 below -745).
double PortableExpNonPositive(double x) {
  if (x < -745.0) return 0.0;
  const double k = std::floor(x / kLn2 + 0.5);
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;  // |r| <= ~0.347
  // Taylor series to r^17 / 17!.
  double p = 1.0;
  for (int i = 17; i >= 1; --i) p = 1.0 + p * r / static_cast<double>(i);
  return std::ldexp(p, static_cast<int>(k));
}

// sin(2 pi t) and cos(2 pi t) for finite t.
void PortableSinCos2Pi(double t, double* sin_out, double* cos_out) {
  double r = t - std::floor(t);                // [0, 1]
  const double q = std::floor(4.0 * r + 0.5);  // quadrant 0..4
  const double f = r - 0.25 * q;               // [-1/8, 1/8]
  const double phi = kTwoPi * f;               // [-pi/4, pi/4]
  const double p2 = phi * phi;
  // Taylor series: sin to phi^17, cos to phi^18.
  double s = 1.0, c = 1.0;
  for (int i = 17; i >= 3; i -= 2) {
    s = 1.0 - s * p2 / static_cast<double>(i * (i - 1));
  }
  s *= phi;
  for (int i = 18; i >= 2; i -= 2) {
    c = 1.0 - c * p2 / static_cast<double>(i * (i - 1));
  }
  switch (static_cast<int>(q) & 3) {
    case 0:
      *sin_out = s;
      *cos_out = c;
      break;
    case 1:
      *sin_out = c;
      *cos_out = -s;
      break;
    case 2:
      *sin_out = -s;
      *cos_out = -c;
      break;
    default:
      *sin_out = -c;
      *cos_out = s;
      break;
  }
}

// Uniform in [0, 1) with 53 random bits.
double Uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Standard normal pairs by Box-Muller on the portable functions.
class NormalSource {
 public:
  explicit NormalSource(std::mt19937_64& rng) : rng_(rng) {}
  double Next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = static_cast<double>((rng_() >> 11) + 1) * 0x1.0p-53;  // (0, 1]
    const double u2 = Uniform01(rng_);
    const double radius = std::sqrt(-2.0 * PortableLog(u1));
    double s = 0, c = 0;
    PortableSinCos2Pi(u2, &s, &c);
    spare_ = radius * s;
    has_spare_ = true;
    return radius * c;
  }

 private:
  std::mt19937_64& rng_;
  double spare_ = 0;
  bool has_spare_ = false;
};

PointPatch InvalidPatch(const Status& status) {
  PointPatch patch;
  patch.source = "invalid synthetic wall options: " + status.ToString();
  return patch;
}

Status CheckGrid(std::size_t nx, std::size_t ny, double spacing_m, std::size_t min_side) {
  if (nx < min_side || ny < min_side) {
    return InvalidArgument("nx and ny must be >= " + std::to_string(min_side) + " (got " +
                           std::to_string(nx) + " x " + std::to_string(ny) + ")");
  }
  if (nx > kMaxSyntheticGridValues / ny) {
    return InvalidArgument("nx * ny = " + std::to_string(nx) + " * " + std::to_string(ny) +
                           " exceeds the limit of " + std::to_string(kMaxSyntheticGridValues) +
                           " points");
  }
  if (!std::isfinite(spacing_m) || !(spacing_m > 0)) {
    return InvalidArgument("spacing_m must be finite and > 0 (got " + NumberText(spacing_m) + ")");
  }
  return Status::Ok();
}

double GridCoordinate(std::size_t index, std::size_t count, double spacing_m) {
  return (static_cast<double>(index) - 0.5 * static_cast<double>(count - 1)) * spacing_m;
}

// Half-width (cells) of the correlation kernel; valid options assumed.
std::size_t KernelHalfWidth(const RoughWallOptions& o) {
  if (o.correlation_length_m == 0) return 0;
  return static_cast<std::size_t>(std::ceil(3.5 * o.correlation_length_m / o.spacing_m));
}

// For every row r: out[r][i] = sum_m k[m] in[r][i + m], i < out_width,
// accumulated in ascending m (a fixed order for every element).
void CorrelateRows(const std::vector<double>& in, std::size_t in_width, std::size_t rows,
                   const std::vector<double>& kernel, std::size_t out_width,
                   std::vector<double>& out) {
  out.assign(rows * out_width, 0.0);
  for (std::size_t r = 0; r < rows; ++r) {
    const double* src = in.data() + r * in_width;
    double* dst = out.data() + r * out_width;
    for (std::size_t m = 0; m < kernel.size(); ++m) {
      const double w = kernel[m];
      const double* s = src + m;
      for (std::size_t i = 0; i < out_width; ++i) dst[i] += w * s[i];
    }
  }
}

}  // namespace

Status ValidateRoughWallOptions(const RoughWallOptions& o) {
  Status st = CheckGrid(o.nx, o.ny, o.spacing_m, 2);
  if (!st.ok()) return InvalidArgument("RoughWallOptions: " + st.message());
  auto non_negative = [](double v, const char* name) {
    if (!std::isfinite(v) || v < 0) {
      return InvalidArgument(std::string("RoughWallOptions: ") + name +
                             " must be finite and >= 0 (got " + NumberText(v) + ")");
    }
    return Status::Ok();
  };
  CLAWPLAN_RETURN_IF_ERROR(non_negative(o.rms_height_m, "rms_height_m"));
  CLAWPLAN_RETURN_IF_ERROR(non_negative(o.correlation_length_m, "correlation_length_m"));
  CLAWPLAN_RETURN_IF_ERROR(non_negative(o.xy_jitter_m, "xy_jitter_m"));
  const double cells = 3.5 * o.correlation_length_m / o.spacing_m;
  const double padded = (static_cast<double>(o.nx) + 2 * std::ceil(cells)) *
                        (static_cast<double>(o.ny) + 2 * std::ceil(cells));
  if (!(padded <= static_cast<double>(kMaxSyntheticGridValues))) {
    return InvalidArgument("RoughWallOptions: correlation_length_m " +
                           MicrometreText(o.correlation_length_m) + " is too long for spacing_m " +
                           MicrometreText(o.spacing_m) + " and a " + std::to_string(o.nx) + " x " +
                           std::to_string(o.ny) + " grid (padded noise grid over " +
                           std::to_string(kMaxSyntheticGridValues) + " values)");
  }
  return Status::Ok();
}

PointPatch MakeGaussianRoughWall(const RoughWallOptions& o) {
  if (Status st = ValidateRoughWallOptions(o); !st.ok()) return InvalidPatch(st);
  const std::size_t h = KernelHalfWidth(o);
  const std::size_t pw = o.nx + 2 * h, ph = o.ny + 2 * h;

  // Kernel k(x) = exp(-2 x^2 / lambda^2) sampled at the grid spacing.
  std::vector<double> kernel(2 * h + 1, 1.0);
  if (h > 0) {
    const double ratio = o.spacing_m / o.correlation_length_m;
    for (std::size_t m = 0; m < kernel.size(); ++m) {
      const double t = (static_cast<double>(m) - static_cast<double>(h)) * ratio;
      kernel[m] = PortableExpNonPositive(-2.0 * t * t);
    }
  }

  std::mt19937_64 rng(o.seed);
  NormalSource normal(rng);
  std::vector<double> noise(pw * ph);
  for (double& v : noise) v = normal.Next();

  // Rows: (ph x pw) -> (ph x nx); columns via the same routine on rows of
  // the intermediate: field[j][i] = sum_m k[m] tmp[j + m][i].
  std::vector<double> tmp;
  CorrelateRows(noise, pw, ph, kernel, o.nx, tmp);
  noise.clear();
  noise.shrink_to_fit();
  std::vector<double> field(o.nx * o.ny, 0.0);
  for (std::size_t j = 0; j < o.ny; ++j) {
    double* dst = field.data() + j * o.nx;
    for (std::size_t m = 0; m < kernel.size(); ++m) {
      const double w = kernel[m];
      const double* src = tmp.data() + (j + m) * o.nx;
      for (std::size_t i = 0; i < o.nx; ++i) dst[i] += w * src[i];
    }
  }
  tmp.clear();
  tmp.shrink_to_fit();

  PointPatch patch;
  patch.width = o.nx;
  patch.height = o.ny;
  patch.points.resize(o.nx * o.ny);
  for (std::size_t j = 0; j < o.ny; ++j) {
    const double y = GridCoordinate(j, o.ny, o.spacing_m);
    for (std::size_t i = 0; i < o.nx; ++i) {
      patch.points[j * o.nx + i] =
          Eigen::Vector3d(GridCoordinate(i, o.nx, o.spacing_m), y, field[j * o.nx + i]);
    }
  }
  if (o.xy_jitter_m > 0) {
    for (Eigen::Vector3d& p : patch.points) {
      p.x() += o.xy_jitter_m * (2.0 * Uniform01(rng) - 1.0);
      p.y() += o.xy_jitter_m * (2.0 * Uniform01(rng) - 1.0);
    }
  }

  // Remove the least-squares height plane and rescale to the exact RMS.
  Result<HeightPlane> plane = FitHeightPlane(PointsView(patch.points));
  if (!plane.ok()) {
    // Unreachable for nx, ny >= 2 unless jitter collapses the grid.
    return InvalidPatch(plane.status());
  }
  double sum_sq = 0;
  for (Eigen::Vector3d& p : patch.points) {
    p.z() -= plane->HeightAt(p.x(), p.y());
    sum_sq += p.z() * p.z();
  }
  const double rms = std::sqrt(sum_sq / static_cast<double>(patch.points.size()));
  const double scale = rms > 0 ? o.rms_height_m / rms : 0.0;
  for (Eigen::Vector3d& p : patch.points) p.z() *= scale;

  patch.source = "synthetic: Gaussian rough wall " + std::to_string(o.nx) + "x" +
                 std::to_string(o.ny) + ", spacing " + MicrometreText(o.spacing_m) + ", Sq " +
                 MicrometreText(o.rms_height_m) + ", correlation length " +
                 MicrometreText(o.correlation_length_m) + ", xy jitter " +
                 MicrometreText(o.xy_jitter_m) + ", seed " + std::to_string(o.seed);
  return patch;
}

PointPatch MakeHeightFieldWall(std::size_t nx, std::size_t ny, double spacing_m,
                               const std::function<double(double, double)>& height) {
  if (Status st = CheckGrid(nx, ny, spacing_m, 1); !st.ok()) return InvalidPatch(st);
  if (!height) return InvalidPatch(InvalidArgument("height function is empty"));
  PointPatch patch;
  patch.width = nx;
  patch.height = ny;
  patch.points.reserve(nx * ny);
  for (std::size_t j = 0; j < ny; ++j) {
    const double y = GridCoordinate(j, ny, spacing_m);
    for (std::size_t i = 0; i < nx; ++i) {
      const double x = GridCoordinate(i, nx, spacing_m);
      patch.points.emplace_back(x, y, height(x, y));
    }
  }
  patch.source = "synthetic: height field " + std::to_string(nx) + "x" + std::to_string(ny) +
                 ", spacing " + MicrometreText(spacing_m);
  return patch;
}

PointPatch MakePlaneWall(const PlaneWallOptions& o) {
  if (!std::isfinite(o.slope_x) || !std::isfinite(o.slope_y) || !std::isfinite(o.offset_m)) {
    return InvalidPatch(InvalidArgument("PlaneWallOptions: slopes and offset must be finite"));
  }
  PointPatch patch = MakeHeightFieldWall(o.nx, o.ny, o.spacing_m, [&](double x, double y) {
    return o.offset_m + o.slope_x * x + o.slope_y * y;
  });
  if (patch.empty()) return patch;
  char buf[160];
  std::snprintf(buf, sizeof buf, "synthetic: plane %zux%zu, spacing %g \xC2\xB5m, slopes (%g, %g)",
                o.nx, o.ny, o.spacing_m * 1e6, o.slope_x, o.slope_y);
  patch.source = buf;
  return patch;
}

PointPatch MakeSineWall(const SineWallOptions& o) {
  if (!std::isfinite(o.wavelength_m) || !(o.wavelength_m > 0) || !std::isfinite(o.amplitude_m) ||
      !std::isfinite(o.phase_rad)) {
    return InvalidPatch(InvalidArgument(
        "SineWallOptions: wavelength_m must be finite and > 0, amplitude_m and phase_rad "
        "finite"));
  }
  const double phase_cycles = o.phase_rad / kTwoPi;
  PointPatch patch = MakeHeightFieldWall(o.nx, o.ny, o.spacing_m, [&](double x, double y) {
    double s = 0, c = 0;
    PortableSinCos2Pi((o.along_y ? y : x) / o.wavelength_m + phase_cycles, &s, &c);
    return o.amplitude_m * s;
  });
  if (patch.empty()) return patch;
  patch.source = "synthetic: sine " + std::to_string(o.nx) + "x" + std::to_string(o.ny) +
                 ", amplitude " + MicrometreText(o.amplitude_m) + ", wavelength " +
                 MicrometreText(o.wavelength_m) + (o.along_y ? " along y" : " along x");
  return patch;
}

PointPatch MakeLedgeWall(const LedgeWallOptions& o) {
  if (Status st = CheckGrid(o.nx, o.ny, o.spacing_m, 1); !st.ok()) {
    return InvalidPatch(InvalidArgument("LedgeWallOptions: " + st.message()));
  }
  if (!std::isfinite(o.step_height_m) || !std::isfinite(o.step_y_m) ||
      !std::isfinite(o.face_spacing_m) || o.face_spacing_m < 0) {
    return InvalidPatch(InvalidArgument(
        "LedgeWallOptions: step_height_m and step_y_m must be finite, face_spacing_m finite "
        "and >= 0"));
  }
  const double face_spacing = o.face_spacing_m > 0 ? o.face_spacing_m : o.spacing_m;
  const double face_cells = std::ceil(std::fabs(o.step_height_m) / face_spacing);
  if (!(face_cells <= static_cast<double>(kMaxSyntheticGridValues / o.nx))) {
    return InvalidPatch(InvalidArgument("LedgeWallOptions: the face needs too many rows"));
  }
  const std::size_t intervals = static_cast<std::size_t>(face_cells);

  std::vector<double> below, above;
  for (std::size_t j = 0; j < o.ny; ++j) {
    const double y = GridCoordinate(j, o.ny, o.spacing_m);
    if (y < o.step_y_m) below.push_back(y);
    if (y > o.step_y_m) above.push_back(y);
  }
  const std::size_t rows = below.size() + (intervals + 1) + above.size();
  if (rows > kMaxSyntheticGridValues / o.nx) {
    return InvalidPatch(InvalidArgument("LedgeWallOptions: too many points"));
  }
  PointPatch patch;
  patch.width = o.nx;
  patch.height = rows;
  patch.points.reserve(o.nx * rows);
  auto add_row = [&](double y, double z) {
    for (std::size_t i = 0; i < o.nx; ++i) {
      patch.points.emplace_back(GridCoordinate(i, o.nx, o.spacing_m), y, z);
    }
  };
  for (double y : below) add_row(y, o.step_height_m);
  for (std::size_t k = 0; k <= intervals; ++k) {
    const double z =
        intervals == 0
            ? 0.0
            : o.step_height_m * (1.0 - static_cast<double>(k) / static_cast<double>(intervals));
    add_row(o.step_y_m, z);
  }
  for (double y : above) add_row(y, 0.0);
  patch.source = "synthetic: ledge " + std::to_string(o.nx) + "x" + std::to_string(o.ny) +
                 ", step " + MicrometreText(o.step_height_m) +
                 " at y=" + MicrometreText(o.step_y_m) + ", " + std::to_string(intervals + 1) +
                 " face rows";
  return patch;
}

void AddHeightJitter(PointPatch& patch, double amplitude_m, std::uint64_t seed) {
  if (!(amplitude_m > 0)) return;
  std::mt19937_64 rng(seed);
  for (Eigen::Vector3d& p : patch.points) p.z() += amplitude_m * (2.0 * Uniform01(rng) - 1.0);
}

void AddXyJitter(PointPatch& patch, double amplitude_m, std::uint64_t seed) {
  if (!(amplitude_m > 0)) return;
  std::mt19937_64 rng(seed);
  for (Eigen::Vector3d& p : patch.points) {
    p.x() += amplitude_m * (2.0 * Uniform01(rng) - 1.0);
    p.y() += amplitude_m * (2.0 * Uniform01(rng) - 1.0);
  }
}

Status DuplicatePoints(PointPatch& patch, std::span<const std::size_t> indices) {
  const std::size_t n = patch.points.size();
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (indices[k] >= n) {
      return InvalidArgument("DuplicatePoints: index " + std::to_string(indices[k]) + " (entry " +
                             std::to_string(k) + ") is out of range for " + std::to_string(n) +
                             " points");
    }
  }
  patch.points.reserve(n + indices.size());
  for (std::size_t index : indices) patch.points.push_back(patch.points[index]);
  patch.width = 0;
  patch.height = 0;
  return Status::Ok();
}

void DuplicateEveryNthPoint(PointPatch& patch, std::size_t n) {
  if (n == 0) return;
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < patch.points.size(); i += n) indices.push_back(i);
  (void)DuplicatePoints(patch, indices);
}

}  // namespace clawplan
