#include "support/wall_requests.h"

#include "api/request_codec.h"
#include "clawplan/synth/synthetic_wall.h"

namespace clawplan::test_support {

PointPatch RoughWall(std::size_t nx, std::size_t ny, std::uint64_t seed) {
  RoughWallOptions o;
  o.nx = nx;
  o.ny = ny;
  o.seed = seed;
  return MakeGaussianRoughWall(o);
}

grasp::v1::AnalyzeRequest AnalyzeRequestFor(const PointPatch& patch, const AnalysisOptions& options,
                                            const grasp::v1::ResultDetail& detail) {
  return api::EncodeAnalyzeRequest(patch, options, detail);
}

}  // namespace clawplan::test_support
