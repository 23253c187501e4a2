#include "oracle/brute_force_discriminator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <Eigen/Geometry>

#include "geometry/orient2d.h"

namespace clawplan::oracle {
namespace {

using Vec = Eigen::Vector3d;

struct Box {
  double x_min, x_max, y_min, y_max;
};

// Spec step 3, "open" side test for a vertical triangle, over all of P.
bool SideIsOpen(const std::vector<Vec>& P, const Vec& a, const Vec& s, const Vec& o, double r,
                double tau) {
  for (const Vec& p : P) {
    const double signed_distance = (p - a).dot(s);
    const double horizontal = std::hypot(p.x() - o.x(), p.y() - o.y());
    if (signed_distance > tau * r && horizontal < r * (1 - tau) && p.z() > o.z() + tau * r) {
      return false;
    }
  }
  return true;
}

// Spec step 4: no point other than a, b, c strictly inside the ball.
bool BallIsEmpty(const std::vector<Vec>& P, std::uint32_t ia, std::uint32_t ib, std::uint32_t ic,
                 const Vec& o, double r, double tau) {
  for (std::uint32_t k = 0; k < P.size(); ++k) {
    if (k == ia || k == ib || k == ic) continue;
    if ((P[k] - o).norm() < r * (1 - tau)) return false;
  }
  return true;
}

}  // namespace

OracleResult BruteForceDiscriminate(const std::vector<Vec>& P,
                                    const DiscriminatorOptions& options) {
  const double r = options.hook_radius_m;
  const double tau = options.tolerance;
  const std::uint32_t n = static_cast<std::uint32_t>(P.size());
  OracleResult result;

  Box box{0, 0, 0, 0};
  if (options.footprint) {
    box = {options.footprint->x_min, options.footprint->x_max, options.footprint->y_min,
           options.footprint->y_max};
  } else if (n > 0) {
    box = {P[0].x(), P[0].x(), P[0].y(), P[0].y()};
    for (const Vec& p : P) {
      box.x_min = std::min(box.x_min, p.x());
      box.x_max = std::max(box.x_max, p.x());
      box.y_min = std::min(box.y_min, p.y());
      box.y_max = std::max(box.y_max, p.y());
    }
  }
  // Spec step 5, occupancy footprint: cells of side c anchored at the
  // bounding box's (x_min, y_min) of P, occupied when they hold a point.
  const double c = options.occupancy_cell_m;
  double ax = 0, ay = 0;
  std::set<std::pair<long, long>> occupied;
  if (c > 0 && n > 0) {
    ax = P[0].x();
    ay = P[0].y();
    for (const Vec& p : P) {
      ax = std::min(ax, p.x());
      ay = std::min(ay, p.y());
    }
    for (const Vec& p : P) {
      occupied.insert({static_cast<long>(std::floor((p.x() - ax) / c)),
                       static_cast<long>(std::floor((p.y() - ay) / c))});
    }
  }
  // Some empty cell has its closest point at distance < r(1 - tau) from
  // o_xy: every cell within ceil(r / c) + 2 cells of o's is looked at.
  auto near_empty_cell = [&](const Vec& o) {
    const double reach = r * (1 - tau);
    const long ci = static_cast<long>(std::floor((o.x() - ax) / c));
    const long cj = static_cast<long>(std::floor((o.y() - ay) / c));
    const long k = static_cast<long>(std::ceil(r / c)) + 2;
    for (long j = cj - k; j <= cj + k; ++j) {
      for (long i = ci - k; i <= ci + k; ++i) {
        if (occupied.count({i, j})) continue;
        const double x0 = ax + static_cast<double>(i) * c, x1 = ax + static_cast<double>(i + 1) * c;
        const double y0 = ay + static_cast<double>(j) * c, y1 = ay + static_cast<double>(j + 1) * c;
        const double dx = std::max({0.0, x0 - o.x(), o.x() - x1});
        const double dy = std::max({0.0, y0 - o.y(), o.y() - y1});
        if (dx * dx + dy * dy < reach * reach) return true;
      }
    }
    return false;
  };
  auto is_boundary = [&](const Vec& o) {
    const double margin = r * (1 - tau);
    if (o.x() < box.x_min + margin || o.x() > box.x_max - margin || o.y() < box.y_min + margin ||
        o.y() > box.y_max - margin) {
      return true;
    }
    return c > 0 && near_empty_cell(o);
  };

  const double max_side = 2 * r * (1 + tau);
  const double max_area = (3 * std::sqrt(3.0) / 4) * r * r * (1 + tau) * (1 + tau);
  for (std::uint32_t ia = 0; ia < n; ++ia) {
    for (std::uint32_t ib = ia + 1; ib < n; ++ib) {
      for (std::uint32_t ic = ib + 1; ic < n; ++ic) {
        const Vec& a = P[ia];
        const Vec& b = P[ib];
        const Vec& c = P[ic];
        // Constraint 1.
        if ((b - a).norm() > max_side || (c - a).norm() > max_side || (c - b).norm() > max_side) {
          continue;
        }
        // Constraint 2 (cross product; area 0 is collinear).
        const Vec cross = (b - a).cross(c - a);
        const double area = 0.5 * cross.norm();
        if (!(area > 0) || area > max_area) continue;
        // Step 3: circumcentre and circumradius, in a frame centred on the
        // triangle's centroid.
        const Vec g = (a + b + c) / 3.0;
        const Vec A = a - g, B = b - g, C = c - g;
        const Vec ab = B - A, ac = C - A;
        const Vec nrm = ab.cross(ac);
        const Vec q = g + A +
                      (ab.squaredNorm() * ac.cross(nrm) + ac.squaredNorm() * nrm.cross(ab)) /
                          (2 * nrm.squaredNorm());
        const double R = (a - q).norm();
        if (R > r * (1 + tau)) continue;
        const bool h_zero = R >= r * (1 - tau);
        const double h = h_zero ? 0.0 : std::sqrt(std::max(0.0, r * r - R * R));
        const Vec m = cross.normalized();
        const int orient = Orient2dSign(a.x(), a.y(), b.x(), b.y(), c.x(), c.y());

        // Candidate (centre, normal) pairs.
        std::vector<std::pair<Vec, Vec>> candidates;
        if (orient != 0) {
          if (h_zero) {
            candidates.push_back({q, m});
            candidates.push_back({q, -m});
          } else if (orient > 0) {  // m_z > 0: o+ has the larger z
            candidates.push_back({q + h * m, m});
          } else {
            candidates.push_back({q - h * m, -m});
          }
        } else {
          for (const Vec& s : {Vec(m), Vec(-m)}) {
            const Vec o = q + h * s;
            if (SideIsOpen(P, a, s, o, r, tau)) candidates.push_back({o, s});
          }
        }
        bool contactable = false;
        for (const auto& [o, normal] : candidates) {
          // Step 4.
          if (!BallIsEmpty(P, ia, ib, ic, o, r, tau)) continue;
          // Step 5.
          OracleContact contact{{ia, ib, ic}, o, normal, is_boundary(o)};
          if (contact.boundary) {
            ++result.boundary_contacts;
            if (!options.include_boundary) {
              result.contacts.push_back(contact);
              continue;
            }
          }
          contactable = true;
          result.contacts.push_back(contact);
        }
        if (contactable) result.contactable_triangles.push_back({ia, ib, ic});
      }
    }
  }

  // Steps 7-8 per drag direction.
  for (const Vec& direction : options.drag_directions) {
    const Vec d = direction.normalized();
    std::set<std::array<std::uint32_t, 3>> triangles;
    std::set<std::uint32_t> points;
    for (const OracleContact& contact : result.contacts) {
      if (contact.boundary && !options.include_boundary) continue;
      const double cosine = std::clamp(contact.normal.dot(-d), -1.0, 1.0);
      const double theta = std::acos(cosine);
      if (std::numbers::pi / 2 - theta >= options.theta_min_rad) {
        triangles.insert(contact.triangle);
        points.insert(contact.triangle.begin(), contact.triangle.end());
      }
    }
    result.directions.push_back(
        {{triangles.begin(), triangles.end()}, {points.begin(), points.end()}});
  }
  return result;
}

}  // namespace clawplan::oracle
