#include "api/tile_codec.h"

#include <cmath>
#include <string>

#include "api/request_codec.h"

namespace clawplan::api {

grasp::v1::AnalyzeRequest EncodeTileRequest(PointsView points, const Eigen::Vector3d& origin,
                                            const TilePlan& plan, int tile) {
  const TilePoints& t = plan.tiles[tile];
  PointPatch part;
  part.origin = origin;
  part.source = "tile " + std::to_string(tile);
  part.points.reserve(t.global.size());
  for (std::uint32_t g : t.global) part.points.push_back(points[g]);
  AnalysisOptions options;
  options.discriminator = plan.tile_options;
  options.compute_roughness = false;
  grasp::v1::AnalyzeRequest request =
      EncodeAnalyzeRequest(part, options, grasp::v1::ResultDetail());

  std::string mask((t.core.size() + 7) / 8, '\0');
  for (std::size_t i = 0; i < t.core.size(); ++i) {
    if (t.core[i]) mask[i / 8] = static_cast<char>(mask[i / 8] | (1 << (i % 8)));
  }
  request.mutable_tile()->set_core_mask(std::move(mask));
  return request;
}

Result<std::vector<bool>> DecodeTileSpec(const grasp::v1::TileSpec& tile, std::size_t point_count) {
  const std::string& mask = tile.core_mask();
  const std::size_t want = (point_count + 7) / 8;
  if (mask.size() != want) {
    return InvalidArgument("tile.core_mask: " + std::to_string(mask.size()) + " bytes for " +
                           std::to_string(point_count) + " points (need " + std::to_string(want) +
                           ", one bit per point)");
  }
  std::vector<bool> owned(point_count);
  std::size_t cores = 0;
  for (std::size_t i = 0; i < want * 8; ++i) {
    const bool bit = (static_cast<unsigned char>(mask[i / 8]) >> (i % 8)) & 1;
    if (i >= point_count) {
      if (bit) {
        return InvalidArgument("tile.core_mask: bit " + std::to_string(i) +
                               " is set but the cloud has " + std::to_string(point_count) +
                               " points");
      }
      continue;
    }
    owned[i] = bit;
    cores += bit;
  }
  if (cores == 0) return InvalidArgument("tile.core_mask: no core point");
  return owned;
}

void EncodeTileContacts(const ContactSet& contacts, grasp::v1::TileContacts* out) {
  const int n = static_cast<int>(contacts.contacts.size());
  out->mutable_triangles()->Reserve(3 * n);
  out->mutable_centre_m()->Reserve(3 * n);
  out->mutable_normal()->Reserve(3 * n);
  for (const Contact& c : contacts.contacts) {
    for (int k = 0; k < 3; ++k) {
      out->add_triangles(c.triangle[k]);
      out->add_centre_m(c.centre[k]);
      out->add_normal(c.normal[k]);
    }
  }
  out->set_contactable_triangle_count(contacts.contactable_triangle_count);
  out->set_boundary_contact_count(contacts.stats.boundary_contacts);
  out->mutable_stats()->set_neighbour_pairs(contacts.stats.neighbour_pairs);
  out->mutable_stats()->set_surviving_edges(contacts.stats.surviving_edges);
  out->mutable_stats()->set_candidate_triangles(contacts.stats.candidate_triangles);
  out->set_neighbours_s(contacts.stats.neighbours_s);
  out->set_triangles_s(contacts.stats.triangles_s);
}

Result<ContactSet> DecodeTileContacts(const grasp::v1::TileContacts& in, std::size_t point_count) {
  const int length = in.triangles_size();
  if (length % 3 != 0 || in.centre_m_size() != length || in.normal_size() != length) {
    return DataLoss("tile_contacts: " + std::to_string(in.triangles_size()) + " indices, " +
                    std::to_string(in.centre_m_size()) + " centre and " +
                    std::to_string(in.normal_size()) +
                    " normal values (need 3 of each per contact)");
  }
  ContactSet out;
  out.contacts.reserve(length / 3);
  std::size_t triangles = 0;
  for (int i = 0; i < length; i += 3) {
    Contact c;
    for (int k = 0; k < 3; ++k) {
      c.triangle[k] = in.triangles(i + k);
      c.centre[k] = in.centre_m(i + k);
      c.normal[k] = in.normal(i + k);
    }
    const std::string which = "tile_contacts: contact " + std::to_string(i / 3);
    if (!(c.triangle[0] < c.triangle[1] && c.triangle[1] < c.triangle[2] &&
          c.triangle[2] < point_count)) {
      return DataLoss(which + " has indices " + std::to_string(c.triangle[0]) + ", " +
                      std::to_string(c.triangle[1]) + ", " + std::to_string(c.triangle[2]) +
                      " (need a < b < c < " + std::to_string(point_count) + ")");
    }
    if (!c.centre.allFinite() || !c.normal.allFinite()) {
      return DataLoss(which + " has a non-finite centre or normal");
    }
    if (!out.contacts.empty()) {
      const auto& prev = out.contacts.back().triangle;
      if (c.triangle < prev) return DataLoss(which + " is out of order");
      if (c.triangle == prev) {
        out.contacts.push_back(c);
        continue;
      }
    }
    ++triangles;
    out.contacts.push_back(c);
  }
  if (triangles != in.contactable_triangle_count()) {
    return DataLoss("tile_contacts: contactable_triangle_count " +
                    std::to_string(in.contactable_triangle_count()) + " but " +
                    std::to_string(triangles) + " triangles listed");
  }
  out.contactable_triangle_count = triangles;
  out.stats.points = point_count;
  out.stats.boundary_contacts = in.boundary_contact_count();
  out.stats.neighbour_pairs = in.stats().neighbour_pairs();
  out.stats.surviving_edges = in.stats().surviving_edges();
  out.stats.candidate_triangles = in.stats().candidate_triangles();
  out.stats.neighbours_s = in.neighbours_s();
  out.stats.triangles_s = in.triangles_s();
  out.stats.threads = 1;
  return out;
}

}  // namespace clawplan::api
