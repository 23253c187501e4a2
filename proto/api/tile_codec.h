// grasp.v1 TileSpec / TileContacts <-> the core's tiling (tiled_discriminator.h).
//
// A client that fans one scan out over several servers sends each tile as
// an AnalyzeRequest with `tile` set (EncodeTileRequest); the server decodes
// the ownership flags (DecodeTileSpec, called by DecodeAnalyzeRequest),
// runs FindOwnedContacts and answers the kept contacts (EncodeTileContacts);
// the client checks and converts them back (DecodeTileContacts) and merges
// every tile with MergeOwnedContacts. Coordinates travel as doubles, so the
// server computes on exactly the client's numbers.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "clawplan/discriminator/contact.h"
#include "clawplan/points_view.h"
#include "clawplan/status.h"
#include "clawplan/tiling/tiled_discriminator.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::api {

// The request for tile `tile` of `plan` (made by PlanTiles over `points`,
// coordinates relative to `origin`): the tile's working set as xyz_f64 in
// global order, plan.tile_options as the discriminator parameters (the whole
// scan's footprint included), roughness disabled, and the core mask.
grasp::v1::AnalyzeRequest EncodeTileRequest(PointsView points, const Eigen::Vector3d& origin,
                                            const TilePlan& plan, int tile);

// The ownership flags of `request.tile` for a cloud of `point_count`
// points. INVALID_ARGUMENT naming "tile.core_mask" for a wrong length,
// set bits past the last point or no core point at all.
Result<std::vector<bool>> DecodeTileSpec(const grasp::v1::TileSpec& tile, std::size_t point_count);

// The kept contacts of one tile, as FindOwnedContacts returned them.
void EncodeTileContacts(const ContactSet& contacts, grasp::v1::TileContacts* out);

// A server's answer for a tile of `point_count` points, checked before it
// is trusted: array lengths (3 per contact), indices a < b < c <
// point_count, sorted by triangle, finite values, counts consistent.
// DATA_LOSS naming the field when the answer is malformed.
Result<ContactSet> DecodeTileContacts(const grasp::v1::TileContacts& in, std::size_t point_count);

}  // namespace clawplan::api
