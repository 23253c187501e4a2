#include "clawplan/discriminator/discriminator_3d.h"

#include <chrono>

namespace clawplan {

Result<DiscriminatorResult> EvaluateAllDirections(ContactSet contacts, std::size_t point_count,
                                                  const DiscriminatorOptions& options) {
  DiscriminatorResult result;
  result.contacts = std::move(contacts);
  for (const Eigen::Vector3d& d : options.drag_directions) {
    if (options.should_stop && options.should_stop()) {
      return Cancelled("discrimination cancelled during the grasp test");
    }
    result.directions.push_back(EvaluateGrasp(result.contacts, point_count, d,
                                              options.theta_min_rad, options.num_threads,
                                              options.compute_pool));
  }
  result.summary.contact = result.contacts.stats;
  result.summary.contacts = result.contacts.contacts.size();
  result.summary.contactable_triangles = result.contacts.contactable_triangle_count;
  return result;
}

Result<DiscriminatorResult> Discriminate(PointsView points, const DiscriminatorOptions& options) {
  return DiscriminateWith(FindContacts, points, options);
}

Result<DiscriminatorResult> DiscriminateWith(const FindContactsFn& find_contacts, PointsView points,
                                             const DiscriminatorOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Result<ContactSet> contacts = find_contacts(points, options);
  if (!contacts.ok()) return contacts.status();
  Result<DiscriminatorResult> result =
      EvaluateAllDirections(std::move(contacts).value(), points.size(), options);
  if (!result.ok()) return result;
  result->summary.total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::vector<Eigen::Vector3d> ClawDragDirections() {
  return {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 0),
          Eigen::Vector3d(-1, 0, 0)};
}

}  // namespace clawplan
