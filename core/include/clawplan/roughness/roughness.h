// Surface roughness height parameters: profile (ISO 4287 style, Ra, Rq, ...)
// and areal (ISO 25178 style, Sa, Sq, ...), as the spec's "Roughness"
// section defines them (paper Sections 2.2 and 4.1.2).
//
// Pipeline, the same for both:
//  1. Reference removal. With RoughnessOptions::remove_plane (default) the
//     least-squares line z = a u + c (profile) or plane z = a x + b y + c
//     (areal, fitted over the points' x, y; see least_squares_plane.h) is
//     subtracted. With remove_plane = false only the mean height is
//     subtracted (the parameters are defined about a mean reference, so raw
//     heights about an arbitrary zero are never reported).
//  2. Optional Gaussian filter (gaussian_cutoff_m > 0, ISO 16610-21; see
//     gaussian_filter.h): the mean line/surface is subtracted and the
//     parameters describe the *roughness* signal; otherwise they describe
//     the *primary* signal. RoughnessReport::signal says which. The filtered
//     signal is used as is (its mean is not subtracted again), and the whole
//     length is evaluated, ends included (see gaussian_filter.h on ends).
//  3. Parameters over all N residual heights z_i (single evaluation length):
//       Ra/Sa = mean |z|            Rq/Sq = sqrt(mean z^2)
//       Rp/Sp = max z               Rv/Sv = |min z|       Rz/Sz = Rp + Rv
//       Rsk/Ssk = mean z^3 / Rq^3   Rku/Sku = mean z^4 / Rq^4
//     When Rq is zero or at rounding level (Rq <= 1e-12 times the largest
//     |height| before reference removal) the surface is reported as `flat`
//     and Rsk/Ssk and Rku/Sku are 0 (their ratio would be 0/0 or noise).
//
// Areal input is any PointPatch. A scattered patch supports reference
// removal only; asking for the Gaussian filter on it is INVALID_ARGUMENT
// (resample onto a grid first). An organized patch is filtered as a regular
// grid whose column and row spacings are the mean xy distances between
// neighbours; every neighbour step must lie within a factor 2 of that mean
// (xy jitter up to a quarter spacing passes), else INVALID_ARGUMENT.
//
// All lengths in metres; skewness and kurtosis are dimensionless. Errors are
// values (Status / Result), never exceptions.
#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "clawplan/point_patch.h"
#include "clawplan/status.h"

namespace clawplan {

enum class RoughnessKind {
  kProfile,  // ISO 4287 names: Ra, Rq, Rp, Rv, Rz, Rsk, Rku
  kAreal,    // ISO 25178 names: Sa, Sq, Sp, Sv, Sz, Ssk, Sku
};

struct RoughnessOptions {
  // Subtract the least-squares line/plane (true) or only the mean height.
  bool remove_plane = true;
  // ISO 16610-21 Gaussian cut-off lambda_c in metres; 0 disables filtering.
  // Must be finite and >= 0.
  double gaussian_cutoff_m = 0;
};

// The seven height parameters. Field comments give the profile / areal
// symbol. Lengths in metres.
struct RoughnessParameters {
  double mean_abs_m = 0;    // Ra / Sa: arithmetic mean of |z|
  double rms_m = 0;         // Rq / Sq: root mean square of z
  double max_peak_m = 0;    // Rp / Sp: max z
  double max_valley_m = 0;  // Rv / Sv: |min z|
  double max_height_m = 0;  // Rz / Sz: Rp + Rv
  double skewness = 0;      // Rsk / Ssk: mean z^3 / Rq^3 (0 when flat)
  double kurtosis = 0;      // Rku / Sku: mean z^4 / Rq^4 (0 when flat)
};

// What was computed and how (Ceres-style summary).
struct RoughnessReport {
  RoughnessKind kind = RoughnessKind::kProfile;
  RoughnessParameters parameters;
  // "primary" or "roughness (Gaussian λc=<value> µm)" (UTF-8).
  std::string signal = "primary";
  bool gaussian_filtered = false;
  double gaussian_cutoff_m = 0;
  // Reference removed in step 1: remove_plane echoes the option. slope_x is
  // dz/du (profile) or dz/dx (areal), slope_y is dz/dy (areal, else 0); both
  // 0 when only the mean was removed. reference_height_m is the reference's
  // height at the samples' centroid (the mean height).
  bool plane_removed = false;
  double slope_x = 0;
  double slope_y = 0;
  double reference_height_m = 0;
  // Number of samples the parameters were computed over.
  std::size_t num_samples = 0;
  // True when Rq is zero or at rounding level (skewness/kurtosis set to 0).
  bool flat = false;

  // One line, e.g. "areal roughness, 10000 samples, plane removed, primary:
  // Sa=12.3 µm Sq=15.1 µm Sp=... Sv=... Sz=... Ssk=0.01 Sku=2.98".
  std::string BriefReport() const;
};

// Parameters of heights `z_m` taken as already referenced (no removal, no
// filter). Requires a non-empty span. When rms <= flat_rms_threshold_m
// (default 0: only an exact zero), skewness and kurtosis are 0.
// Non-finite input gives non-finite output; validate before calling.
RoughnessParameters ComputeHeightParameters(std::span<const double> z_m,
                                            double flat_rms_threshold_m = 0);

// Profile roughness of heights_m[i] at positions_m[i] (metres).
// Requires equal sizes >= 3, finite values, positions not all equal when
// remove_plane; the Gaussian filter additionally needs positions sorted
// non-decreasing and at least 4 samples per cut-off (mean spacing). Any
// violation is INVALID_ARGUMENT naming the problem.
Result<RoughnessReport> ComputeProfileRoughness(std::span<const double> positions_m,
                                                std::span<const double> heights_m,
                                                const RoughnessOptions& options = {});

// Areal roughness of a patch (relative coordinates; the origin is
// irrelevant). Requires >= 3 finite points whose x, y are not collinear when
// remove_plane; the Gaussian filter additionally needs an organized, regular
// grid (see above). Any violation is INVALID_ARGUMENT naming the problem.
Result<RoughnessReport> ComputeArealRoughness(const PointPatch& patch,
                                              const RoughnessOptions& options = {});

// Information-only comparison with the paper's test wall, on which the claw
// was found to attach (Ra about 93 µm, Rq about 130 µm; attachment where
// Ra > 93 µm and Rq > 130 µm). Never a refusal: planning goes on either way.
struct PrescreenThresholds {
  double mean_abs_m = 93e-6;  // Ra reference
  double rms_m = 130e-6;      // Rq reference
};

struct AttachmentPrescreen {
  bool mean_abs_exceeds = false;        // Ra (or Sa) > threshold, strictly
  bool rms_exceeds = false;             // Rq (or Sq) > threshold, strictly
  bool rougher_than_test_wall = false;  // both of the above
  // One line, no newline, e.g. "Ra 120.0 µm > 93.0 µm and Rq 150.0 µm >
  // 130.0 µm: rougher than the paper's test wall, where the claw attached
  // (information only)". Areal values are named Sa/Sq and the text notes
  // that the paper's thresholds are profile values.
  std::string text;
};

// Compares `parameters` with `thresholds` (strict >; NaN never exceeds).
AttachmentPrescreen PrescreenAttachment(const RoughnessParameters& parameters,
                                        RoughnessKind kind = RoughnessKind::kProfile,
                                        const PrescreenThresholds& thresholds = {});

// Same, from a report (uses its kind).
AttachmentPrescreen PrescreenAttachment(const RoughnessReport& report,
                                        const PrescreenThresholds& thresholds = {});

}  // namespace clawplan
