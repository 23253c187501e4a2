// RoughWall and AnalyzeRequestFor: what the client and service tests send
// to a grasp_server. A seeded Gaussian rough wall on the paper's 4 µm grid,
// and the AnalyzeRequest the client library sends for a patch.
//
// In the target clawplan_test_wall_requests, apart from the rest of
// tests/support/, because it needs clawplan_api and so gRPC.
#pragma once

#include <cstddef>
#include <cstdint>

#include "clawplan/pipeline/analysis.h"
#include "clawplan/point_patch.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::test_support {

// MakeGaussianRoughWall with nx x ny points, 4 µm apart, from `seed`.
PointPatch RoughWall(std::size_t nx, std::size_t ny, std::uint64_t seed = 7);

// api::EncodeAnalyzeRequest(patch, options, detail): the request for
// `patch` analysed with `options`, answered with `detail`.
grasp::v1::AnalyzeRequest AnalyzeRequestFor(const PointPatch& patch,
                                            const AnalysisOptions& options = AnalysisOptions(),
                                            const grasp::v1::ResultDetail& detail = {});

}  // namespace clawplan::test_support
