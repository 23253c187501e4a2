#include "core/discriminator/oracle_cases.h"

#include <cmath>
#include <random>

namespace clawplan::test_support {
namespace {

constexpr double kQuantum = 1.0 / (1u << 30);
constexpr double kS = 4e-6;  // grid spacing, as the paper's resampling

// Uniform in [lo, hi) from a 64-bit engine, identical on every platform.
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}

// A smooth random height field: a few sines with random phases, plus
// per-point noise; amplitude ~ a few r.
struct Field {
  double ax[3], kx[3], px[3], ay[3], ky[3], py[3], noise;
  double operator()(double x, double y, std::mt19937_64& rng) const {
    double z = 0;
    for (int i = 0; i < 3; ++i) {
      z += ax[i] * std::sin(kx[i] * x + px[i]) + ay[i] * std::sin(ky[i] * y + py[i]);
    }
    return z + Uniform(rng, -noise, noise);
  }
};

Field RandomField(std::mt19937_64& rng, double amplitude) {
  Field f;
  for (int i = 0; i < 3; ++i) {
    f.ax[i] = Uniform(rng, 0, amplitude);
    f.ay[i] = Uniform(rng, 0, amplitude);
    f.kx[i] = Uniform(rng, 2e4, 2e5);
    f.ky[i] = Uniform(rng, 2e4, 2e5);
    f.px[i] = Uniform(rng, 0, 6.28);
    f.py[i] = Uniform(rng, 0, 6.28);
  }
  f.noise = Uniform(rng, 0, amplitude);
  return f;
}

Eigen::Vector3d Q(double x, double y, double z) { return {Quantize(x), Quantize(y), Quantize(z)}; }

}  // namespace

double Quantize(double v) { return std::round(v / kQuantum) * kQuantum; }

const char* CaseKindName(CaseKind kind) {
  switch (kind) {
    case CaseKind::kGriddedRough:
      return "gridded_rough";
    case CaseKind::kJitteredRough:
      return "jittered_rough";
    case CaseKind::kFlatPlane:
      return "flat_plane";
    case CaseKind::kTiltedPlane:
      return "tilted_plane";
    case CaseKind::kDuplicates:
      return "duplicates";
    case CaseKind::kCluster:
      return "cluster";
    case CaseKind::kLedge:
      return "ledge";
    case CaseKind::kOverhang:
      return "overhang";
    case CaseKind::kCrest:
      return "crest";
  }
  return "?";
}

OracleCase MakeOracleCase(CaseKind kind, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 7919 + static_cast<int>(kind));
  OracleCase c;
  c.name = std::string(CaseKindName(kind)) + "_" + std::to_string(seed);
  auto& P = c.points;
  const int nx = 9 + static_cast<int>(rng() % 5);
  const int ny = 9 + static_cast<int>(rng() % 5);
  switch (kind) {
    case CaseKind::kGriddedRough:
    case CaseKind::kJitteredRough: {
      const Field f = RandomField(rng, Uniform(rng, 1e-6, 8e-6));
      const double jitter = kind == CaseKind::kJitteredRough ? 1.5e-6 : 0;
      for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
          const double x = i * kS + Uniform(rng, -jitter, jitter);
          const double y = j * kS + Uniform(rng, -jitter, jitter);
          P.push_back(Q(x, y, f(x, y, rng)));
        }
      }
      break;
    }
    case CaseKind::kFlatPlane:
    case CaseKind::kTiltedPlane: {
      // Tilted: z = sx*x + sy*y with slopes that are short binary numbers,
      // so the plane is exact and every grid square is co-circular.
      const double sx = kind == CaseKind::kTiltedPlane ? (rng() % 5) * 0.125 : 0;
      const double sy = kind == CaseKind::kTiltedPlane ? (rng() % 5) * 0.125 - 0.25 : 0;
      const double s = 0x1.0p-18;  // ~3.8 µm, exact
      for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
          P.push_back(Q(i * s, j * s, sx * i * s + sy * j * s));
        }
      }
      break;
    }
    case CaseKind::kDuplicates: {
      const Field f = RandomField(rng, 4e-6);
      for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
          const Eigen::Vector3d p = Q(i * kS, j * kS, f(i * kS, j * kS, rng));
          P.push_back(p);
          if (rng() % 6 == 0) P.push_back(p);  // exact duplicate
        }
      }
      break;
    }
    case CaseKind::kCluster: {
      // Tight clusters over a coarse rough base.
      const Field f = RandomField(rng, 3e-6);
      for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) P.push_back(Q(i * kS, j * kS, f(i * kS, j * kS, rng)));
      }
      for (int k = 0; k < 3; ++k) {
        const double cx = Uniform(rng, 2, nx - 2) * kS, cy = Uniform(rng, 2, ny - 2) * kS;
        const double cz = f(cx, cy, rng) + Uniform(rng, 0, 6e-6);
        for (int m = 0; m < 12; ++m) {
          P.push_back(Q(cx + Uniform(rng, -3e-6, 3e-6), cy + Uniform(rng, -3e-6, 3e-6),
                        cz + Uniform(rng, -3e-6, 3e-6)));
        }
      }
      break;
    }
    case CaseKind::kLedge:
    case CaseKind::kOverhang: {
      // Ledge: an upward-facing step. Rows below j0 protrude (z = H), rows
      // above are recessed (z = 0), and the vertical face at y = y0 between
      // them, facing +y, is sampled every kS in z.
      // Overhang: the mirror image, a downward-facing roof: rows below j0
      // are recessed, rows above protrude, and the face leans out over the
      // recess (its points move down, -y, as z grows), so positions under
      // the roof carry two heights: a B-type groove.
      const bool overhang = kind == CaseKind::kOverhang;
      const int j0 = ny / 2;
      const double H = (2 + rng() % 3) * kS;
      const double lean = overhang ? Uniform(rng, 0.3, 0.8) : 0;
      const double noise = Uniform(rng, 0, 0.6e-6);
      for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
          const bool high = overhang ? j >= j0 : j < j0;
          P.push_back(Q(i * kS, j * kS, (high ? H : 0) + Uniform(rng, -noise, noise)));
        }
      }
      const double y0 = (j0 - 0.5) * kS;
      for (int k = 1; k * kS < H; ++k) {
        for (int i = 0; i < nx; ++i) {
          const double z = k * kS;
          P.push_back(Q(i * kS + Uniform(rng, -noise, noise), y0 - lean * z, z));
        }
      }
      break;
    }
    case CaseKind::kCrest: {
      // A knife-edge crest along row j0: the row is high, rows beside it
      // drop away steeply; heights vary along the crest.
      const int j0 = ny / 2;
      for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
          double z = -(12e-6 + 2e-6 * (seed % 5)) * std::abs(j - j0);
          if (j == j0) z = 6e-6 * std::sin(1.7 * i + static_cast<double>(seed));
          P.push_back(Q(i * kS, j * kS, z));
        }
      }
      break;
    }
  }
  return c;
}

}  // namespace clawplan::test_support
