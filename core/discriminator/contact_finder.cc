// FindContacts: the exact fast path of spec steps 1-6.
//
// Two parallel passes over the points, in input order:
//  1. For each point a: its neighbourhood N(a) (every point within
//     2r(1+tau), from a uniform grid), and its surviving edges: pairs
//     (a, b), b > a, that no third point p can spoil. All centres of balls
//     through a and b (radius r, circumradius up to r(1+tau)) lie in the
//     bisector plane of ab within rho_hi of the midpoint; if p is strictly
//     inside every ball centred there (with a margin of tau beyond the
//     spec's own tolerance), no triangle with edge ab has an empty ball.
//  2. For each point a: triangles (a, b, c), a < b < c, whose three edges
//     survived, tested literally (constraints 1-3, sides, empty ball,
//     footprint). Every point that can lie inside a ball through a is in
//     N(a) (locality fact of the spec), so the empty-ball test scans N(a),
//     recomputed here rather than kept from pass 1 to save memory; the
//     open-side test of vertical triangles scans a column of the grid.
// Every skip is of work whose outcome is already decided, so the output
// equals the brute-force oracle's.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>

#include <Eigen/Geometry>

#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/discriminator/occupancy_grid.h"
#include "discriminator/parallel_chunks.h"
#include "discriminator/point_validation.h"
#include "discriminator/radius_grid.h"
#include "geometry/orient2d.h"

namespace clawplan {
namespace {

using Vec = Eigen::Vector3d;
constexpr std::size_t kChunk = 1024;  // points per unit of parallel work
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Pass-1 output for the points of one chunk, in compressed rows.
struct ChunkAdjacency {
  std::vector<std::uint32_t> edge_offsets;  // chunk length + 1
  std::vector<std::uint32_t> edges;         // surviving b > a, increasing
  std::size_t pairs = 0;
};

struct Span {
  const std::uint32_t* begin;
  const std::uint32_t* end;
};

class ContactFinder {
 public:
  ContactFinder(std::vector<Vec> points, const DiscriminatorOptions& options,
                std::optional<OccupancyGrid> occupancy)
      : P_(std::move(points)),
        r_(options.hook_radius_m),
        tau_(options.tolerance),
        occupancy_(std::move(occupancy)),
        include_boundary_(options.include_boundary),
        options_(options),
        grid_(PointsView(P_), 2 * r_ * (1 + tau_) * (1 + 1e-6)) {
    max_side2_ = Square(2 * r_ * (1 + tau_));
    max_area_ = (3 * std::sqrt(3.0) / 4) * r_ * r_ * (1 + tau_) * (1 + tau_);
    max_R_ = r_ * (1 + tau_);
    min_R_for_zero_h_ = r_ * (1 - tau_);
    inside2_ = Square(r_ * (1 - tau_));
    covered2_ = Square(r_ * (1 - 2 * tau_));
    rho_hi_base2_ = Square(r_ * (1 + tau_));
    SetFootprint(options);
    chunk_count_ = (P_.size() + kChunk - 1) / kChunk;
    threads_ = EffectiveThreads(options.num_threads, chunk_count_);
  }

  Result<ContactSet> Run() {
    ContactSet set;
    set.stats.points = P_.size();
    set.stats.threads = threads_;
    if (P_.size() < 3) return set;

    auto t0 = std::chrono::steady_clock::now();
    adjacency_.resize(chunk_count_);
    std::vector<Scratch> scratch(threads_);
    if (!ParallelChunks(chunk_count_, threads_, options_.compute_pool, options_.should_stop,
                        [&](std::size_t chunk, int slot) {
                          BuildAdjacency(chunk, scratch[slot]);
                          ReportProgress();
                        })) {
      return Cancelled("contact search cancelled during the neighbour pass");
    }
    set.stats.neighbours_s = Seconds(t0);
    for (const ChunkAdjacency& c : adjacency_) {
      set.stats.neighbour_pairs += c.pairs;
      set.stats.surviving_edges += c.edges.size();
    }

    t0 = std::chrono::steady_clock::now();
    std::vector<std::vector<Contact>> out(chunk_count_);  // shrunk per chunk
    std::vector<std::size_t> candidates(chunk_count_, 0), boundary(chunk_count_, 0);
    if (!ParallelChunks(chunk_count_, threads_, options_.compute_pool, options_.should_stop,
                        [&](std::size_t chunk, int slot) {
                          FindChunkContacts(chunk, scratch[slot], out[chunk], candidates[chunk],
                                            boundary[chunk]);
                          ReportProgress();
                        })) {
      return Cancelled("contact search cancelled during the triangle pass");
    }
    adjacency_.clear();
    adjacency_.shrink_to_fit();

    std::size_t total = 0;
    for (const auto& v : out) total += v.size();
    set.contacts.reserve(total);
    for (std::size_t k = 0; k < chunk_count_; ++k) {
      set.contacts.insert(set.contacts.end(), out[k].begin(), out[k].end());
      std::vector<Contact>().swap(out[k]);
      set.stats.candidate_triangles += candidates[k];
      set.stats.boundary_contacts += boundary[k];
    }
    for (std::size_t i = 0; i < set.contacts.size(); ++i) {
      if (i == 0 || set.contacts[i].triangle != set.contacts[i - 1].triangle) {
        ++set.contactable_triangle_count;
      }
    }
    set.stats.triangles_s = Seconds(t0);
    return set;
  }

 private:
  // Number of distance rings N(a) is bucketed into (equal-area rings of the
  // 2r ball's squared radius): cheaper than a sort and enough to scan near
  // points first and to stop at the edge filter's reach.
  static constexpr int kRings = 8;

  // Per-thread work space: N(a) of the current point a, ordered by ring,
  // with coordinates relative to a (structure of arrays, so the hot loops
  // stream) and squared distances to a.
  struct Scratch {
    std::vector<std::uint32_t> neighbours;
    std::vector<double> rel_x, rel_y, rel_z, rel_n2;
    std::size_t ring_end[kRings] = {};  // neighbours[0, ring_end[k]) are in rings 0..k
    // Unordered neighbours, before bucketing; raw.size() is a capacity.
    struct Raw {
      double x, y, z, n2;
      std::uint32_t index;
      int ring;
    };
    std::vector<Raw> raw = std::vector<Raw>(256);
    std::uint32_t last_edge_blocker = kNone;
    std::uint32_t last_ball_blocker = kNone;
  };

  static double Square(double v) { return v * v; }

  void SetFootprint(const DiscriminatorOptions& options) {
    if (options.footprint) {
      box_ = *options.footprint;
      return;
    }
    box_ = {P_[0].x(), P_[0].x(), P_[0].y(), P_[0].y()};
    for (const Vec& p : P_) {
      box_.x_min = std::min(box_.x_min, p.x());
      box_.x_max = std::max(box_.x_max, p.x());
      box_.y_min = std::min(box_.y_min, p.y());
      box_.y_max = std::max(box_.y_max, p.y());
    }
  }

  bool IsBoundary(const Vec& o) const {
    const double margin = r_ * (1 - tau_);
    if (o.x() < box_.x_min + margin || o.x() > box_.x_max - margin || o.y() < box_.y_min + margin ||
        o.y() > box_.y_max - margin) {
      return true;
    }
    return occupancy_ && occupancy_->NearEmptyCell(o.x(), o.y(), margin);
  }

  void ReportProgress() {
    if (!options_.on_progress) return;
    const std::size_t done = done_chunks_.fetch_add(1) + 1;
    const double fraction = static_cast<double>(done) / static_cast<double>(2 * chunk_count_);
    std::lock_guard<std::mutex> lock(progress_mu_);
    if (fraction > last_progress_) {
      last_progress_ = fraction;
      options_.on_progress(fraction);
    }
  }

  Span Edges(std::uint32_t a) const {
    const ChunkAdjacency& c = adjacency_[a / kChunk];
    const std::size_t i = a % kChunk;
    return {c.edges.data() + c.edge_offsets[i], c.edges.data() + c.edge_offsets[i + 1]};
  }

  // True when some point other than a and b lies strictly inside every
  // ball of radius r (circumradius up to r(1+tau)) through a and b.
  // Precondition: scratch holds N(a) (LoadNeighbours).
  bool EdgeIsCovered(std::uint32_t a, std::uint32_t b, Span nb, Scratch& scratch) const {
    const Vec e = P_[b] - P_[a];
    const double len2 = e.squaredNorm();
    if (len2 == 0) return true;  // duplicates: every triangle has area 0
    const double len = std::sqrt(len2);
    const double rho2 = std::max(0.0, rho_hi_base2_ - 0.25 * len2);
    // With w = p - a - e/2: |w|^2 = |p-a|^2 - (p-a).e + len2/4 and
    // w.u = ((p-a).e - len2/2) / len. The farthest possible centre from p
    // is at distance^2 |w|^2 + 2*L*rho + rho^2, L = |w - (w.u)u|. Point b
    // itself never passes (its distance is r), so it needs no skip.
    auto covers = [&](double dot, double n2) {
      const double w2 = n2 - dot + 0.25 * len2;
      if (w2 >= covered2_) return false;
      const double rhs = covered2_ - w2 - rho2;
      if (rhs <= 0) return false;
      const double wpar = (dot - 0.5 * len2) / len;
      const double L2 = std::max(0.0, w2 - wpar * wpar);
      return 4 * L2 * rho2 < rhs * rhs;
    };
    const std::uint32_t last = scratch.last_edge_blocker;
    if (last != kNone && last != a && last != b) {
      const Vec d = P_[last] - P_[a];
      if (covers(d.dot(e), d.squaredNorm())) return true;
    }
    const double* rx = scratch.rel_x.data();
    const double* ry = scratch.rel_y.data();
    const double* rz = scratch.rel_z.data();
    const double* rn = scratch.rel_n2.data();
    // A coverer lies within r of the midpoint, so within len/2 + r of a:
    // the rings beyond cannot hold one.
    const double reach = 0.5 * len + r_;
    const std::size_t k = NeighboursWithin(scratch, reach * reach);
    // Blocks of 8: a branch-free pre-test (|w| < r, true for about one
    // candidate in four, too unpredictable to branch on one at a time)
    // keeps the early exit at block granularity.
    constexpr std::size_t kBlock = 8;
    const double quarter_len2 = 0.25 * len2;
    for (std::size_t base = 0; base < k; base += kBlock) {
      const std::size_t end = std::min(k, base + kBlock);
      double dots[kBlock];
      unsigned near = 0;
      for (std::size_t i = base; i < end; ++i) {
        const double dot = rx[i] * e.x() + ry[i] * e.y() + rz[i] * e.z();
        dots[i - base] = dot;
        near |= static_cast<unsigned>(rn[i] - dot + quarter_len2 < covered2_) << (i - base);
      }
      while (near != 0) {
        const int bit = __builtin_ctz(near);
        near &= near - 1;
        const std::size_t i = base + bit;
        if (covers(dots[bit], rn[i]) && nb.begin[i] != b) {
          scratch.last_edge_blocker = nb.begin[i];
          return true;
        }
      }
    }
    return false;
  }

  // A scaled squared distance as a ring index, saturated at kRings. A far
  // candidate's d2 can be huge or +Inf (coordinates near 1e300 are finite
  // but their squared differences overflow), and converting a double that
  // is out of int's range to int is undefined behaviour.
  static int RingIndex(double scaled) {
    return scaled < kRings ? static_cast<int>(scaled) : kRings;
  }

  // Fills scratch with N(a) (every other point within 2r(1+tau) of a),
  // bucketed by distance rings, nearest ring first, with coordinates
  // relative to a. Recomputed in both passes: storing N(a) would cost
  // ~200 MB at 1e6 points.
  void LoadNeighbours(std::uint32_t a, Scratch& s) const {
    const Vec pa = P_[a];
    const double ring_scale = kRings / max_side2_;
    std::size_t k = 0;
    grid_.ForEachCandidate(pa, [&](std::uint32_t j, const double* q) {
      const double dx = q[0] - pa.x(), dy = q[1] - pa.y(), dz = q[2] - pa.z();
      const double d2 = dx * dx + dy * dy + dz * dz;
      // Branch-free: write every candidate, keep it by advancing k (about
      // one candidate in five is kept, too unpredictable for a branch).
      if (k == s.raw.size()) s.raw.resize(2 * k);
      s.raw[k] = {dx, dy, dz, d2, j, std::min(kRings - 1, RingIndex(d2 * ring_scale))};
      k += (d2 <= max_side2_) & (j != a);
    });
    std::size_t start[kRings + 1] = {};
    for (std::size_t i = 0; i < k; ++i) ++start[s.raw[i].ring + 1];
    for (int r = 0; r < kRings; ++r) {
      start[r + 1] += start[r];
      s.ring_end[r] = start[r + 1];
    }
    s.neighbours.resize(k);
    s.rel_x.resize(k);
    s.rel_y.resize(k);
    s.rel_z.resize(k);
    s.rel_n2.resize(k);
    for (std::size_t i = 0; i < k; ++i) {
      const Scratch::Raw& n = s.raw[i];
      const std::size_t to = start[n.ring]++;
      s.neighbours[to] = n.index;
      s.rel_x[to] = n.x;
      s.rel_y[to] = n.y;
      s.rel_z[to] = n.z;
      s.rel_n2[to] = n.n2;
    }
  }

  // Number of leading neighbours in rings that can hold a point closer
  // than sqrt(d2) to a.
  std::size_t NeighboursWithin(const Scratch& s, double d2) const {
    const int ring = RingIndex(d2 * (kRings / max_side2_));
    return ring >= kRings ? s.neighbours.size() : s.ring_end[ring];
  }

  void BuildAdjacency(std::size_t chunk, Scratch& scratch) {
    ChunkAdjacency& out = adjacency_[chunk];
    const std::uint32_t first = static_cast<std::uint32_t>(chunk * kChunk);
    const std::uint32_t last =
        static_cast<std::uint32_t>(std::min(P_.size(), (chunk + 1) * kChunk));
    out.edge_offsets.assign(1, 0);
    for (std::uint32_t a = first; a < last; ++a) {
      LoadNeighbours(a, scratch);
      const std::vector<std::uint32_t>& nb = scratch.neighbours;
      const Span span{nb.data(), nb.data() + nb.size()};
      const std::size_t first_edge = out.edges.size();
      for (std::uint32_t b : nb) {
        if (b < a) continue;
        ++out.pairs;
        if (!EdgeIsCovered(a, b, span, scratch)) out.edges.push_back(b);
      }
      std::sort(out.edges.begin() + first_edge, out.edges.end());
      out.edge_offsets.push_back(static_cast<std::uint32_t>(out.edges.size()));
    }
    // Growth by doubling leaves up to half of the array unused.
    out.edges.shrink_to_fit();
  }

  // Spec step 3: is side `s` of the vertical triangle through `a` open?
  bool SideIsOpen(const Vec& pa, const Vec& s, const Vec& o) const {
    const double limit2 = inside2_;
    bool open = true;
    grid_.ForEachInColumnAbove(o, r_, o.z() + tau_ * r_, [&](std::uint32_t j) {
      if (!open) return;
      const Vec& p = P_[j];
      if (p.z() <= o.z() + tau_ * r_) return;
      if (Square(p.x() - o.x()) + Square(p.y() - o.y()) >= limit2) return;
      if ((p - pa).dot(s) > tau_ * r_) open = false;
    });
    return open;
  }

  // Precondition: scratch holds N(a) (LoadNeighbours).
  bool BallIsEmpty(std::uint32_t a, std::uint32_t b, std::uint32_t c, const Vec& o_rel, Span nb,
                   Scratch& scratch) const {
    const std::uint32_t last = scratch.last_ball_blocker;
    if (last != kNone && last != a && last != b && last != c &&
        ((P_[last] - P_[a]) - o_rel).squaredNorm() < inside2_) {
      return false;
    }
    const std::size_t k = static_cast<std::size_t>(nb.end - nb.begin);
    const double* rx = scratch.rel_x.data();
    const double* ry = scratch.rel_y.data();
    const double* rz = scratch.rel_z.data();
    const double ox = o_rel.x(), oy = o_rel.y(), oz = o_rel.z();
    // Blocks of 8 with a branch-free inside test, as in EdgeIsCovered.
    constexpr std::size_t kBlock = 8;
    for (std::size_t base = 0; base < k; base += kBlock) {
      const std::size_t end = std::min(k, base + kBlock);
      unsigned inside = 0;
      for (std::size_t i = base; i < end; ++i) {
        const double dx = rx[i] - ox, dy = ry[i] - oy, dz = rz[i] - oz;
        inside |= static_cast<unsigned>(dx * dx + dy * dy + dz * dz < inside2_) << (i - base);
      }
      while (inside != 0) {
        const std::size_t i = base + __builtin_ctz(inside);
        inside &= inside - 1;
        if (nb.begin[i] != b && nb.begin[i] != c) {
          scratch.last_ball_blocker = nb.begin[i];
          return false;
        }
      }
    }
    return true;
  }

  void TestTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, Span neighbours,
                    Scratch& scratch, std::vector<Contact>& out, std::size_t& candidates,
                    std::size_t& boundary) const {
    const Vec& pa = P_[a];
    const Vec ab = P_[b] - pa, ac = P_[c] - pa;
    const Vec cross = ab.cross(ac);
    const double n2 = cross.squaredNorm();
    const double area = 0.5 * std::sqrt(n2);
    if (!(area > 0) || area > max_area_) return;
    ++candidates;
    const Vec q_rel =
        (ab.squaredNorm() * ac.cross(cross) + ac.squaredNorm() * cross.cross(ab)) / (2 * n2);
    const double R = q_rel.norm();
    if (R > max_R_) return;
    const bool h_zero = R >= min_R_for_zero_h_;
    const double h = h_zero ? 0.0 : std::sqrt(std::max(0.0, r_ * r_ - R * R));
    const Vec m = cross / std::sqrt(n2);
    const Vec& pb = P_[b];
    const Vec& pc = P_[c];
    const int orient = Orient2dSign(pa.x(), pa.y(), pb.x(), pb.y(), pc.x(), pc.y());

    auto try_contact = [&](const Vec& o_rel, const Vec& normal) {
      if (!BallIsEmpty(a, b, c, o_rel, neighbours, scratch)) return;
      const Vec o = pa + o_rel;
      if (IsBoundary(o)) {
        ++boundary;
        if (!include_boundary_) return;
      }
      out.push_back(Contact{{a, b, c}, o, normal});
    };
    if (orient != 0) {
      if (h_zero) {
        try_contact(q_rel, m);
        try_contact(q_rel, -m);
      } else if (orient > 0) {
        try_contact(q_rel + h * m, m);
      } else {
        try_contact(q_rel - h * m, -m);
      }
      return;
    }
    for (const Vec& s : {Vec(m), Vec(-m)}) {
      const Vec o_rel = q_rel + h * s;
      if (SideIsOpen(pa, s, pa + o_rel)) try_contact(o_rel, s);
    }
  }

  void FindChunkContacts(std::size_t chunk, Scratch& scratch, std::vector<Contact>& out,
                         std::size_t& candidates, std::size_t& boundary) const {
    const std::uint32_t first = static_cast<std::uint32_t>(chunk * kChunk);
    const std::uint32_t last =
        static_cast<std::uint32_t>(std::min(P_.size(), (chunk + 1) * kChunk));
    for (std::uint32_t a = first; a < last; ++a) {
      const Span ea = Edges(a);
      if (ea.begin == ea.end) continue;
      LoadNeighbours(a, scratch);
      const Span na{scratch.neighbours.data(),
                    scratch.neighbours.data() + scratch.neighbours.size()};
      for (const std::uint32_t* pb = ea.begin; pb != ea.end; ++pb) {
        const Span eb = Edges(*pb);
        const std::uint32_t* pc = pb + 1;
        const std::uint32_t* qb = eb.begin;
        // Merge: c in S+(a) after b that is also in S+(b).
        while (pc != ea.end && qb != eb.end) {
          if (*pc < *qb) {
            ++pc;
          } else if (*qb < *pc) {
            ++qb;
          } else {
            TestTriangle(a, *pb, *pc, na, scratch, out, candidates, boundary);
            ++pc;
            ++qb;
          }
        }
      }
    }
    out.shrink_to_fit();
  }

  std::vector<Vec> P_;
  double r_, tau_;
  const std::optional<OccupancyGrid> occupancy_;
  bool include_boundary_;
  const DiscriminatorOptions& options_;
  RadiusGrid grid_;
  double max_side2_ = 0, max_area_ = 0, max_R_ = 0, min_R_for_zero_h_ = 0;
  double inside2_ = 0, covered2_ = 0, rho_hi_base2_ = 0;
  FootprintRect box_;
  std::size_t chunk_count_ = 0;
  int threads_ = 1;
  std::vector<ChunkAdjacency> adjacency_;
  std::atomic<std::size_t> done_chunks_{0};
  std::mutex progress_mu_;
  double last_progress_ = 0;
};

}  // namespace

Result<ContactSet> FindContacts(PointsView points, const DiscriminatorOptions& options) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateDiscriminatorOptions(options));
  // The radius is squared like the coordinates (point_validation.h).
  if (!(options.hook_radius_m <= kMaxCoordinateMagnitudeM)) {
    return InvalidArgument("hook radius " + std::to_string(options.hook_radius_m) +
                           " m is beyond the supported magnitude of 1e50 m");
  }
  CLAWPLAN_RETURN_IF_ERROR(ValidateDiscriminatorPoints(points));
  std::optional<OccupancyGrid> occupancy;
  if (options.occupancy_cell_m > 0 && points.size() > 0) {
    Result<OccupancyGrid> grid = OccupancyGrid::Build(points, options.occupancy_cell_m);
    if (!grid.ok()) return grid.status();
    occupancy = std::move(grid).value();
  }
  std::vector<Vec> copy(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) copy[i] = points[i];
  ContactFinder finder(std::move(copy), options, std::move(occupancy));
  return finder.Run();
}

}  // namespace clawplan
