// Dropping non-finite points without losing the caller's numbering.
//
// Depth cameras and PCL fill the missing points of an organized cloud with
// NaN. A caller that asks for them to be dropped still wants every index of
// an answer to refer to its own cloud (to index the organized cloud it
// holds), so dropping returns the map from the compacted numbering back to
// the numbering as received, and ToReceivedIndex applies it. Used by
// RunAnalysis (AnalysisOptions::drop_non_finite) and by the response
// codecs, the one place where indices are mapped back.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "clawplan/point_patch.h"
#include "clawplan/points_view.h"
#include "clawplan/status.h"

namespace clawplan {

// The points kept by DropNonFinitePoints.
struct FiniteSubset {
  std::size_t received = 0;  // points before dropping
  // kept[i]: the index, as received, of point i after dropping; strictly
  // increasing (the kept points keep their order).
  std::vector<std::uint32_t> kept;

  std::size_t dropped() const { return received - kept.size(); }
};

// True when x, y and z of `p` are all finite (not NaN, not +-Inf).
inline bool IsFinitePoint(const Eigen::Vector3d& p) { return p.allFinite(); }

// Number of points of `points` whose three coordinates are finite.
std::size_t CountFinitePoints(PointsView points);

// Removes from `patch` every point with a NaN or infinite coordinate,
// keeping the others in order. When a point was removed the grid shape no
// longer matches and is cleared (width = height = 0: unorganized); with
// nothing removed the patch is unchanged. INVALID_ARGUMENT, with `patch`
// unchanged, for 2^32 - 1 points or more (indices are 32-bit, as
// everywhere in the discriminator).
Result<FiniteSubset> DropNonFinitePoints(PointPatch& patch);

// The index, as received, of compacted point `index` (< kept.size()).
// `received_index` is FiniteSubset::kept; empty means nothing was dropped
// and `index` is returned unchanged. Strictly increasing, so sorted index
// lists and ordered triples (a < b < c) stay sorted and ordered.
inline std::uint32_t ToReceivedIndex(const std::vector<std::uint32_t>& received_index,
                                     std::uint32_t index) {
  return received_index.empty() ? index : received_index[index];
}

}  // namespace clawplan
