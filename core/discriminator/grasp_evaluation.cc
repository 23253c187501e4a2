// EvaluateGrasp: spec steps 7-8 over a ContactSet, for one drag direction.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "clawplan/discriminator/discriminator_3d.h"
#include "discriminator/parallel_chunks.h"

namespace clawplan {

DirectionResult EvaluateGrasp(const ContactSet& set, std::size_t point_count,
                              const Eigen::Vector3d& direction, double theta_min_rad,
                              int num_threads, ComputePool* pool) {
  const auto start = std::chrono::steady_clock::now();
  DirectionResult result;
  result.direction = direction.normalized();
  const Eigen::Vector3d minus_d = -result.direction;
  const std::vector<Contact>& contacts = set.contacts;

  // Split the contacts into ranges that never cut a triangle's contacts.
  constexpr std::size_t kRange = 1 << 15;
  std::vector<std::size_t> bounds{0};
  for (std::size_t cut = kRange; cut < contacts.size(); cut += kRange) {
    std::size_t c = std::max(cut, bounds.back());
    while (c < contacts.size() && contacts[c].triangle == contacts[c - 1].triangle) ++c;
    if (c < contacts.size() && c > bounds.back()) bounds.push_back(c);
  }
  bounds.push_back(contacts.size());
  const std::size_t ranges = bounds.size() - 1;
  std::vector<std::vector<GraspableTriangle>> partial(ranges);
  // The spec's test is pi/2 - acos(n.(-d)) >= theta_min. acos is the
  // costly part and most contacts fail by a wide margin, so a contact whose
  // cosine lies clearly below cos(pi/2 - theta_min) is rejected without it.
  // The margin (1e-9 in the cosine, ~1e-9 rad or more in the angle) is far
  // beyond the rounding of either side, so every contact still gets the
  // literal test's answer.
  // (Only for theta_min in [0, pi/2), where the cosine is monotonic in the
  // angle; any other value takes the literal test alone.)
  const bool prefilter = theta_min_rad >= 0 && theta_min_rad < std::numbers::pi / 2;
  const double reject_below =
      prefilter ? std::cos(std::numbers::pi / 2 - theta_min_rad) - 1e-9 : -INFINITY;
  const int threads = EffectiveThreads(num_threads, ranges);
  ParallelChunks(ranges, threads, pool, nullptr, [&](std::size_t k, int) {
    std::vector<GraspableTriangle>& out = partial[k];
    for (std::size_t i = bounds[k]; i < bounds[k + 1]; ++i) {
      const Contact& c = contacts[i];
      const double cosine = c.normal.dot(minus_d);
      if (cosine < reject_below) continue;
      const double theta = std::acos(std::clamp(cosine, -1.0, 1.0));
      if (!(std::numbers::pi / 2 - theta >= theta_min_rad)) continue;
      if (!out.empty() && out.back().triangle == c.triangle) {
        if (theta < out.back().theta_rad) {
          out.back() = {c.triangle, c.centre, c.normal, theta};
        }
        continue;
      }
      out.push_back({c.triangle, c.centre, c.normal, theta});
    }
  });
  std::size_t total = 0;
  for (const auto& p : partial) total += p.size();
  result.graspable_triangles.reserve(total);
  for (auto& p : partial) {
    result.graspable_triangles.insert(result.graspable_triangles.end(), p.begin(), p.end());
  }

  std::vector<std::uint8_t> marked(point_count, 0);
  for (const GraspableTriangle& t : result.graspable_triangles) {
    for (std::uint32_t v : t.triangle) marked[v] = 1;
  }
  for (std::size_t i = 0; i < point_count; ++i) {
    if (marked[i]) result.graspable_points.push_back(static_cast<std::uint32_t>(i));
  }
  result.grasp_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace clawplan
