// AnalyzeRequest <-> the core's AnalysisOptions and PointPatch.
//
// The one place where the wire format meets the geometry core: the server
// decodes with it, the client library encodes with it, so that a request
// built from a file means on the server exactly what --local means.
#pragma once

#include <cstddef>

#include "clawplan/pipeline/analysis.h"
#include "clawplan/pipeline/fine_patches.h"
#include "clawplan/point_patch.h"
#include "clawplan/status.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::api {

// Limits the service enforces while decoding.
struct RequestLimits {
  // Points per request: received, and after resampling.
  std::size_t max_points = 5'000'000;
};

// A decoded request, ready for RunAnalysis.
struct AnalysisJob {
  PointPatch patch;
  AnalysisOptions options;
  grasp::v1::ResultDetail detail;
  // request.fine_patches, in the cloud's input frame (PlaceFinePatches
  // puts them in the analysed cloud's coordinates); names as given (maybe
  // empty: messages then say "fine_patches[i]").
  std::vector<NamedFinePatch> fine_patches;
  // A tile of a fanned-out scan (request.tile set): options.find_contacts
  // is then FindOwnedContacts with the tile's ownership flags, roughness is
  // off, and the answer must carry AnalyzeResponse.tile_contacts.
  bool tile = false;
};

// Validates and converts `request`. Unset parameters take the defaults of
// DefaultDiscriminatorParams(). With cloud.drop_non_finite the patch keeps
// its non-finite points and options.drop_non_finite is set: RunAnalysis
// drops them first and reports the map that puts the answer's indices back
// into the numbering of the points sent (finite_points.h); limits.max_points
// counts the points sent, dropped ones included. Errors name the field, e.g.
// "cloud.xyz: length 10 is not a multiple of 3":
//   INVALID_ARGUMENT  empty cloud, fewer than 3 points, both or neither of
//                     xyz / xyz_f64, length not a multiple of 3, NaN/Inf
//                     coordinates (with the point index), width*height not
//                     matching, hook radius <= 0 or NaN, theta_min outside
//                     [0, 90), zero or non-finite direction, resample
//                     spacing <= 0, inverted rectangles, unknown enum values
//                     tile: combined with wall_frame / crop / resample /
//                     plan / claw, without discriminator.footprint, or a
//                     bad tile.core_mask (see tile_codec.h)
//                     fine_patches[i]: the cloud errors above with the
//                     patch named ("fine_patches[1] ('left arm').cloud.xyz:
//                     point 3 has a non-finite coordinate"), a frame kind
//                     other than the cloud's, combined with tile, with
//                     cloud.drop_non_finite set
//                     cloud.drop_non_finite: fewer than 3 finite points
//                     ("cloud: 2 finite points of 100 ..."); with tile
//   RESOURCE_EXHAUSTED more points than limits.max_points (the cloud and its
//                     fine patches together), or a resample grid that would
//                     be larger (checked before allocating); the server
//                     sends it as FAILED_PRECONDITION (status_codec.h)
Result<AnalysisJob> DecodeAnalyzeRequest(const grasp::v1::AnalyzeRequest& request,
                                         const RequestLimits& limits);

// The request that asks the server for `options` on `patch`. Coordinates
// go as xyz_f64 relative to patch.origin, so the server sees exactly the
// doubles the caller has (use_float: xyz as float, half the bytes, rounded).
// options.drop_non_finite becomes cloud.drop_non_finite (the patch may then
// hold NaN/Inf points: they are sent as they are).
grasp::v1::AnalyzeRequest EncodeAnalyzeRequest(const PointPatch& patch,
                                               const AnalysisOptions& options,
                                               const grasp::v1::ResultDetail& detail,
                                               bool use_float = false);

// Appends `patches` to request.fine_patches, encoded as the cloud is (xyz_f64
// relative to each patch's origin, or xyz as float), in the frame kind of
// request.cloud.
void AddFinePatches(const std::vector<NamedFinePatch>& patches, bool use_float,
                    grasp::v1::AnalyzeRequest* request);

// The server's defaults, as GetServerInfo reports them.
grasp::v1::DiscriminatorParams DefaultDiscriminatorParams();

}  // namespace clawplan::api
