#include "clawplan/roughness/gaussian_filter.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "clawplan/number_text.h"
#include "clawplan/units.h"

namespace clawplan {
namespace {

Status CheckCutoff(double cutoff_m) {
  if (!std::isfinite(cutoff_m) || !(cutoff_m > 0)) {
    return InvalidArgument("Gaussian filter: cut-off must be finite and > 0 (got " +
                           NumberText(cutoff_m) + " m)");
  }
  return Status::Ok();
}

Status CheckSampling(double spacing_m, double cutoff_m, const char* what) {
  if (spacing_m * kMinSamplesPerCutoff > cutoff_m) {
    return InvalidArgument(std::string("Gaussian filter: ") + what + " " +
                           MicrometreText(spacing_m) + " is too coarse for cut-off " +
                           MicrometreText(cutoff_m) +
                           " (need at least 4 samples per cut-off, spacing <= " +
                           MicrometreText(cutoff_m / kMinSamplesPerCutoff) + ")");
  }
  return Status::Ok();
}

// Discrete kernel for uniform spacing: weights k[m + h] = s(m * spacing),
// m in [-h, h], normalised to unit sum, plus its prefix sums (prefix[i] =
// k[0] + ... + k[i-1]) for renormalisation at the ends. h is capped at
// samples - 1: a row of that many samples never reads a weight further out,
// and every output is renormalised by the weights it read, so the cap changes
// no result; it bounds the kernel when the cut-off is huge against the spacing
// (a cut-off of 1e80 spacings would otherwise size the kernel past size_t).
struct UniformKernel {
  std::vector<double> weights;
  std::vector<double> prefix;
  std::size_t half = 0;
  // Sum of weights[a..b] inclusive.
  double Sum(std::size_t a, std::size_t b) const { return prefix[b + 1] - prefix[a]; }
};

UniformKernel MakeUniformKernel(double spacing_m, double cutoff_m, std::size_t samples) {
  UniformKernel k;
  const double half = std::floor(kGaussianSupportCutoffs * cutoff_m / spacing_m);
  const std::size_t max_half = samples - 1;
  k.half = half < static_cast<double>(max_half) ? static_cast<std::size_t>(half) : max_half;
  k.weights.resize(2 * k.half + 1);
  double total = 0;
  for (std::size_t i = 0; i < k.weights.size(); ++i) {
    const double x = (static_cast<double>(i) - static_cast<double>(k.half)) * spacing_m;
    k.weights[i] = GaussianFilterWeight(x, cutoff_m);
    total += k.weights[i];
  }
  for (double& w : k.weights) w /= total;
  k.prefix.assign(k.weights.size() + 1, 0.0);
  for (std::size_t i = 0; i < k.weights.size(); ++i) {
    k.prefix[i + 1] = k.prefix[i] + k.weights[i];
  }
  return k;
}

// out[j] = sum_i k(i - j) in[i] / sum_i k(i - j), i over [0, n) within the
// kernel support. Contiguous input and output.
void ConvolveRow(const double* in, std::size_t n, const UniformKernel& k, double* out) {
  const std::size_t h = k.half;
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t lo = j >= h ? j - h : 0;
    const std::size_t hi = std::min(n - 1, j + h);
    double acc = 0;
    // Kernel index of sample i is i - j + h.
    const double* w = k.weights.data() + (lo + h - j);
    for (std::size_t i = lo; i <= hi; ++i) acc += w[i - lo] * in[i];
    out[j] = acc / k.Sum(lo + h - j, hi + h - j);
  }
}

}  // namespace

double GaussianFilterWeight(double x_m, double cutoff_m) {
  const double a = kGaussianFilterAlpha * cutoff_m;
  const double t = x_m / a;
  return std::exp(-kPi * t * t) / a;
}

double GaussianMeanLineTransmission(double wavelength_m, double cutoff_m) {
  const double t = kGaussianFilterAlpha * cutoff_m / wavelength_m;
  return std::exp(-kPi * t * t);
}

Result<std::vector<double>> GaussianProfileMeanLine(std::span<const double> positions_m,
                                                    std::span<const double> heights_m,
                                                    double cutoff_m) {
  const std::size_t n = positions_m.size();
  if (heights_m.size() != n) {
    return InvalidArgument("Gaussian filter: " + std::to_string(n) + " positions but " +
                           std::to_string(heights_m.size()) + " heights");
  }
  if (n < 2) {
    return InvalidArgument("Gaussian filter needs at least 2 samples (got " + std::to_string(n) +
                           ")");
  }
  CLAWPLAN_RETURN_IF_ERROR(CheckCutoff(cutoff_m));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(positions_m[i]) || !std::isfinite(heights_m[i])) {
      return InvalidArgument("Gaussian filter: sample " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && positions_m[i] < positions_m[i - 1]) {
      return InvalidArgument(
          "Gaussian filter: profile positions must be sorted non-decreasing "
          "(sample " +
          std::to_string(i) + " is below sample " + std::to_string(i - 1) + ")");
    }
  }
  const double length = positions_m[n - 1] - positions_m[0];
  if (!(length > 0)) {
    return InvalidArgument("Gaussian filter: all profile positions are equal");
  }
  const double mean_gap = length / static_cast<double>(n - 1);
  CLAWPLAN_RETURN_IF_ERROR(CheckSampling(mean_gap, cutoff_m, "mean sample spacing"));

  std::vector<double> out(n);
  bool uniform = true;
  for (std::size_t i = 1; i < n && uniform; ++i) {
    const double gap = positions_m[i] - positions_m[i - 1];
    uniform = std::fabs(gap - mean_gap) <= 1e-6 * mean_gap;
  }
  if (uniform) {
    const UniformKernel k = MakeUniformKernel(mean_gap, cutoff_m, n);
    ConvolveRow(heights_m.data(), n, k, out.data());
    return out;
  }

  // Non-uniform sampling: weight s(u_i - u_j) times the cell width of i.
  std::vector<double> cell(n);
  cell[0] = positions_m[1] - positions_m[0];
  cell[n - 1] = positions_m[n - 1] - positions_m[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    cell[i] = 0.5 * (positions_m[i + 1] - positions_m[i - 1]);
  }
  const double reach = kGaussianSupportCutoffs * cutoff_m;
  std::size_t lo = 0, hi = 0;  // window [lo, hi)
  for (std::size_t j = 0; j < n; ++j) {
    const double uj = positions_m[j];
    while (positions_m[lo] < uj - reach) ++lo;
    if (hi < j + 1) hi = j + 1;
    while (hi < n && positions_m[hi] <= uj + reach) ++hi;
    double acc = 0, norm = 0, plain = 0;
    for (std::size_t i = lo; i < hi; ++i) {
      const double w = GaussianFilterWeight(positions_m[i] - uj, cutoff_m) * cell[i];
      acc += w * heights_m[i];
      norm += w;
      plain += heights_m[i];
    }
    // norm is 0 only if every sample in the window has a zero-width cell
    // (a run of duplicate positions far from any other sample): fall back
    // to the plain mean of the window.
    out[j] = norm > 0 ? acc / norm : plain / static_cast<double>(hi - lo);
  }
  return out;
}

Result<std::vector<double>> GaussianArealMeanSurface(std::span<const double> heights_m,
                                                     std::size_t width, std::size_t height,
                                                     double spacing_x_m, double spacing_y_m,
                                                     double cutoff_m) {
  if (width < 2 || height < 2) {
    return InvalidArgument("areal Gaussian filter needs at least 2 columns and 2 rows (got " +
                           std::to_string(width) + " x " + std::to_string(height) + ")");
  }
  if (heights_m.size() / width != height || heights_m.size() % width != 0) {
    return InvalidArgument("areal Gaussian filter: " + std::to_string(heights_m.size()) +
                           " heights do not fill a " + std::to_string(width) + " x " +
                           std::to_string(height) + " grid");
  }
  CLAWPLAN_RETURN_IF_ERROR(CheckCutoff(cutoff_m));
  for (double s : {spacing_x_m, spacing_y_m}) {
    if (!std::isfinite(s) || !(s > 0)) {
      return InvalidArgument("areal Gaussian filter: grid spacing must be finite and > 0 (got " +
                             std::to_string(s) + " m)");
    }
  }
  CLAWPLAN_RETURN_IF_ERROR(CheckSampling(spacing_x_m, cutoff_m, "column spacing"));
  CLAWPLAN_RETURN_IF_ERROR(CheckSampling(spacing_y_m, cutoff_m, "row spacing"));
  for (std::size_t i = 0; i < heights_m.size(); ++i) {
    if (!std::isfinite(heights_m[i])) {
      return InvalidArgument("areal Gaussian filter: height " + std::to_string(i) + " (row " +
                             std::to_string(i / width) + ", column " + std::to_string(i % width) +
                             ") is not finite");
    }
  }

  // Rows (along x).
  std::vector<double> rows(heights_m.size());
  const UniformKernel kx = MakeUniformKernel(spacing_x_m, cutoff_m, width);
  for (std::size_t r = 0; r < height; ++r) {
    ConvolveRow(heights_m.data() + r * width, width, kx, rows.data() + r * width);
  }

  // Columns (along y): accumulate whole rows, which is cache friendly; the
  // normalisation depends on the output row only.
  std::vector<double> out(heights_m.size(), 0.0);
  const UniformKernel ky = MakeUniformKernel(spacing_y_m, cutoff_m, height);
  const std::size_t h = ky.half;
  for (std::size_t j = 0; j < height; ++j) {
    const std::size_t lo = j >= h ? j - h : 0;
    const std::size_t hi = std::min(height - 1, j + h);
    double* dst = out.data() + j * width;
    for (std::size_t i = lo; i <= hi; ++i) {
      const double w = ky.weights[i + h - j];
      const double* src = rows.data() + i * width;
      for (std::size_t c = 0; c < width; ++c) dst[c] += w * src[c];
    }
    const double norm = ky.Sum(lo + h - j, hi + h - j);
    for (std::size_t c = 0; c < width; ++c) dst[c] /= norm;
  }
  return out;
}

}  // namespace clawplan
