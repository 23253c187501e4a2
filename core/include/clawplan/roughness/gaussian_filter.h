// Gaussian profile and areal filters (ISO 16610-21 / ISO 16610-61 style).
//
// The filter computes the *mean line* (profile) or *mean surface* (areal):
// the waviness. The roughness signal is the input minus that mean line.
//
// Weighting function, cut-off wavelength lambda_c (metres):
//   s(x) = 1/(alpha lambda_c) * exp(-pi * (x / (alpha lambda_c))^2),
//   alpha = sqrt(ln 2 / pi) ~ 0.4697,
// whose mean-line amplitude transmission at wavelength lambda is
//   exp(-pi * (alpha lambda_c / lambda)^2),
// i.e. exactly 50 % at lambda = lambda_c. The areal filter uses the
// isotropic 2D weight s(x) s(y), applied separably (rows, then columns).
//
// Discretisation choices (documented, identical in every function here):
//  - The kernel is truncated at |x| <= kGaussianSupportCutoffs * lambda_c
//    (1.5 lambda_c, where s has fallen to ~1e-14 of its peak) and the
//    discrete weights are normalised to unit sum.
//  - Ends: the kernel is cut at the ends of the data and renormalised to
//    unit sum, so a constant is reproduced exactly everywhere. Within about
//    lambda_c / 2 of an end the mean line of a curved signal is biased (a
//    one-sided average); ISO practice evaluates only away from the ends.
//  - Sampling: spacing must be <= lambda_c / kMinSamplesPerCutoff (4 samples
//    per cut-off); coarser sampling is INVALID_ARGUMENT because the discrete
//    kernel would no longer transmit 50 % at lambda_c.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "clawplan/status.h"

namespace clawplan {

// alpha = sqrt(ln 2 / pi) of ISO 16610-21.
inline constexpr double kGaussianFilterAlpha = 0.46971863934982566;
// Half-width of the truncated kernel, in cut-off wavelengths.
inline constexpr double kGaussianSupportCutoffs = 1.5;
// Minimum number of samples per cut-off wavelength.
inline constexpr double kMinSamplesPerCutoff = 4.0;

// s(x) of ISO 16610-21 for cut-off lambda_c (1/m). Precondition: cutoff > 0.
double GaussianFilterWeight(double x_m, double cutoff_m);

// Continuous mean-line amplitude transmission at `wavelength_m`:
// exp(-pi (alpha lambda_c / lambda)^2), in [0, 1]. The roughness signal
// transmits 1 minus this. Preconditions: both arguments > 0.
double GaussianMeanLineTransmission(double wavelength_m, double cutoff_m);

// Mean line of a profile: heights_m[i] sampled at positions_m[i] (metres).
// Positions must be sorted non-decreasing (not necessarily uniform); each
// sample is weighted by s(u_i - u_j) times its cell width
// (u_{i+1} - u_{i-1}) / 2 (end samples: the adjacent gap), so uniform
// sampling reduces to a plain discrete convolution. Returns one value per
// sample. INVALID_ARGUMENT for: size mismatch, fewer than 2 samples,
// non-finite values, unsorted or all-equal positions, cutoff not finite and
// > 0, mean spacing > cutoff / kMinSamplesPerCutoff.
// Cost: O(n * window) where window = 3 lambda_c / spacing samples.
Result<std::vector<double>> GaussianProfileMeanLine(std::span<const double> positions_m,
                                                    std::span<const double> heights_m,
                                                    double cutoff_m);

// Mean surface of a regular grid: heights_m[row * width + col], spacing
// `spacing_x_m` between columns and `spacing_y_m` between rows (metres).
// Separable: the profile filter along every row, then along every column,
// each with the end rule above. Returns width*height values.
// INVALID_ARGUMENT for: heights_m.size() != width*height, width or height
// < 2, non-finite heights, spacings not finite and > 0, cutoff not finite and
// > 0, a spacing > cutoff / kMinSamplesPerCutoff.
// Cost: O(width * height * 3 lambda_c / spacing) per direction.
Result<std::vector<double>> GaussianArealMeanSurface(std::span<const double> heights_m,
                                                     std::size_t width, std::size_t height,
                                                     double spacing_x_m, double spacing_y_m,
                                                     double cutoff_m);

}  // namespace clawplan
