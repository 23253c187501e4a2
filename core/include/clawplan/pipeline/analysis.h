// The main job: one scanned patch in, graspability out.
//
// RunAnalysis is the single pipeline that the CLI's --local mode and the
// gRPC service both call, so that a remote answer equals a local one:
//   0. drop non-finite points (optional, finite_points.h);
//   1. wall frame (optional): fit the wall plane, rotate into the spec's
//      frame (x, y in the wall, y up, z out of the wall);
//   2. crop (optional) to a rectangle of the (framed) wall plane;
//   3. resample (optional) onto a regular grid of spacing s;
//   4. 3D discriminator for every drag direction;
//   5. areal roughness and the pre-screen against the paper's wall.
// Nothing is done implicitly: without a frame or a resample option the cloud
// is analysed exactly as given.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/frame/wall_frame.h"
#include "clawplan/point_patch.h"
#include "clawplan/resample/crop.h"
#include "clawplan/resample/grid_resampler.h"
#include "clawplan/roughness/roughness.h"
#include "clawplan/status.h"

namespace clawplan {

struct AnalysisOptions {
  // Remove points with a NaN or infinite coordinate before anything else
  // (depth cameras fill organized clouds with NaN); without it such a point
  // is an error naming it. The report says how many were dropped and, while
  // the analysed cloud is the kept points in order (no crop, no resample),
  // how to map its indices back to the cloud as given.
  bool drop_non_finite = false;

  // Estimate the wall frame from the cloud and analyse in it.
  bool estimate_wall_frame = false;
  WallFrameOptions wall_frame;

  // Crop to this rectangle (metres, coordinates after step 1) before
  // resampling; without resampling the points inside are kept as they are.
  std::optional<Rect> crop;

  // Resample onto a regular grid (paper: 4 µm). Its `crop` is ignored: use
  // the crop above.
  std::optional<ResampleOptions> resample;

  DiscriminatorOptions discriminator;
  // How step 4 finds contacts (spec steps 1-6); unset: FindContacts on this
  // machine. The server plugs in tiled processing, the client library's
  // FanOutAnalysis a fan-out over servers; whatever is plugged in must
  // return FindContacts' exact result (the grasp test per direction always
  // runs here, on what it returns).
  FindContactsFn find_contacts;

  bool compute_roughness = true;
  RoughnessOptions roughness;

  // Largest cloud the discriminator is asked to analyse (after
  // resampling); 0 means no limit. Exceeding it is RESOURCE_EXHAUSTED.
  std::size_t max_points = 0;
};

struct AnalysisTimings {
  double wall_frame_s = 0;
  double crop_s = 0;
  double resample_s = 0;
  double discriminate_s = 0;
  double roughness_s = 0;
  double total_s = 0;
};

struct AnalysisReport {
  std::size_t input_points = 0;  // as given, dropped points included
  // Points removed by options.drop_non_finite.
  std::size_t dropped_non_finite = 0;
  // When points were dropped and the analysed cloud is the kept points in
  // their order (neither crop nor resample): received_index[i] is the index
  // in the cloud as given of analysed point i (FiniteSubset::kept). Empty
  // otherwise: indices refer to `analysed` only (as they always do after a
  // crop or a resample). The response codecs map indices through it
  // (ToReceivedIndex), so answers number points as the caller sent them.
  std::vector<std::uint32_t> received_index;
  // The cloud that was analysed: point indices in every result refer to it.
  PointPatch analysed;
  std::optional<WallFrame> wall_frame;
  std::optional<ResampleReport> resample;
  DiscriminatorResult discrimination;
  // Empty when roughness was not asked for or could not be computed (a
  // degenerate cloud); roughness_note then says why.
  std::optional<RoughnessReport> roughness;
  std::optional<AttachmentPrescreen> prescreen;
  std::string roughness_note;
  AnalysisTimings timings;
};

// Runs the pipeline above on `patch`. Errors: INVALID_ARGUMENT for bad
// options (naming the field) or a cloud with fewer than 3 points (as given,
// after dropping non-finite points, after cropping/resampling); RESOURCE_EXHAUSTED past max_points or the
// resampler's limit; CANCELLED when options.discriminator.should_stop
// fired; any error of the stages, unchanged.
Result<AnalysisReport> RunAnalysis(PointPatch patch, const AnalysisOptions& options);

}  // namespace clawplan
