// Coloured point cloud of an analysed patch and its graspable points, as a
// PLY file for CloudCompare, MeshLab and the like.
//
// Layout (binary_little_endian 1.0, one "vertex" element, one vertex per
// point of the analysed patch, in its order, so indices stay valid):
//   property double x, y, z        absolute coordinates (origin + point), metres
//   property uchar red, green, blue
//   property uchar graspable_mask  bit k set iff the point is graspable for
//                                  directions[k]
// Colours:
//   * a point graspable for no direction: grey (150,150,150), mask 0;
//   * a point graspable for one or more directions: the colour of the first
//     such direction k, DirectionColour(k) from graspable_sets.h:
//       0 red (228,26,28)      1 white (255,255,255)   2 black (0,0,0)
//       3 orange (255,127,0)   4 magenta (231,41,138)  5 cyan (0,230,230)
//       6 brown (166,86,40)    7 pink (247,129,191)
// The header carries a comment per direction naming it, its colour, its mask
// bit and its number of graspable points, e.g.
//   "comment direction 0 drag (0,-1,0): red (228 26 28), graspable_mask bit 0 (1), 123 points"
// and a comment with the patch's source (control and non-ASCII characters
// replaced). The coordinates are stored bit-exactly: ReadScan() of the file
// returns origin + point for every point.
#pragma once

#include <string>
#include <vector>

#include "clawplan/point_patch.h"
#include "clawplan/status.h"
#include "cli/output/graspable_sets.h"

namespace clawplan {

// Grey of the points graspable for no direction.
inline constexpr Rgb kOrdinaryPointColour = {150, 150, 150, "grey"};

// The most directions one file can describe (the bits of graspable_mask).
inline constexpr std::size_t kMaxPlyDirections = 8;

// Writes `analysed` with the graspable points of `directions` to `path` as
// described above (replacing an existing file). Duplicate indices within a
// direction count once.
//
// Errors (messages start with `path`): INVALID_ARGUMENT for an empty patch,
// a non-finite point, origin or direction, an index out of range (naming the
// direction, the position and the index), or more than kMaxPlyDirections
// directions; UNAVAILABLE when the file cannot be created or written
// completely (a partly written file is removed). Nothing is written on
// INVALID_ARGUMENT.
Status WriteGraspabilityPly(const std::string& path, const PointPatch& analysed,
                            const std::vector<DirectionPoints>& directions);

}  // namespace clawplan
