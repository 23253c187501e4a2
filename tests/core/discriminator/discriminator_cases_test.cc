// Hand-checkable cases of the 3D discriminator, each with an answer one can
// reason out on paper, plus its validation, cancellation and progress.
#include <algorithm>
#include <atomic>
#include <cmath>

#include <gtest/gtest.h>

#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/units.h"
#include "oracle/brute_force_discriminator.h"

namespace clawplan {
namespace {

constexpr double kS = 4e-6;  // grid spacing (m)

// An upward-facing ledge: rows with y < y0 protrude to z = H, rows above
// are at z = 0, and the vertical face at y = y0 (facing +y, up the wall) is
// sampled every kS in z. A hook dragged down the wall (-y) catches on the
// face; dragged up (+y) it finds nothing to catch on.
std::vector<Eigen::Vector3d> UpwardLedge(int n, double H, std::vector<bool>* on_face) {
  std::vector<Eigen::Vector3d> P;
  const double y0 = (n / 2 - 0.5) * kS;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      P.emplace_back(i * kS, j * kS, j * kS < y0 ? H : 0.0);
      on_face->push_back(false);
    }
  }
  for (int k = 1; k * kS < H; ++k) {
    for (int i = 0; i < n; ++i) {
      P.emplace_back(i * kS, y0, k * kS);
      on_face->push_back(true);
    }
  }
  return P;
}

TEST(DiscriminatorCases, UpwardLedgeIsGraspableDraggingDownNotUp) {
  std::vector<bool> on_face;
  const auto P = UpwardLedge(16, 16e-6, &on_face);
  DiscriminatorOptions options;  // r = 10 µm, theta_min = 40°
  options.drag_directions = {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 1, 0)};
  auto result = Discriminate(P, options);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  const auto& down = result->directions[0];
  const auto& up = result->directions[1];
  std::size_t face_points = 0;
  for (std::uint32_t i : down.graspable_points) face_points += on_face[i];
  EXPECT_GT(face_points, 10u);
  for (const auto& t : down.graspable_triangles) {
    EXPECT_GT(t.normal.y(), std::sin(DegToRad(40)));  // faces up the wall
  }
  EXPECT_TRUE(up.graspable_points.empty());
  EXPECT_TRUE(up.graspable_triangles.empty());
}

// A knife-edge crest along grid row j0 whose height varies along the row:
// triples of crest points are vertical triangles (collinear in x, y) with
// both sides open, so each is contactable from both sides.
TEST(DiscriminatorCases, SharpCrestIsContactableFromBothSides) {
  const int n = 14, j0 = 7;
  std::vector<Eigen::Vector3d> P;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double z = j == j0 ? 6e-6 * std::sin(1.7 * i) : -20e-6 * std::abs(j - j0);
      P.emplace_back(i * kS, j * kS, z);
    }
  }
  DiscriminatorOptions options;
  auto result = FindContacts(P, options);
  ASSERT_TRUE(result.ok());
  std::size_t both_sides = 0;
  const auto& C = result->contacts;
  for (std::size_t k = 0; k + 1 < C.size(); ++k) {
    const auto& t = C[k].triangle;
    const bool crest = t[0] / n == j0 && t[1] / n == j0 && t[2] / n == j0;
    if (crest && C[k + 1].triangle == t) {
      EXPECT_GT(C[k].normal.y() * C[k + 1].normal.y(), -1.01);
      EXPECT_LT(C[k].normal.y() * C[k + 1].normal.y(), -0.99);  // +y and -y
      ++both_sides;
    }
  }
  EXPECT_GE(both_sides, 3u);
}

TEST(DiscriminatorCases, PlaneHasNoGraspableTriangleAboveOneDegree) {
  // Flat, and tilted by 0.5° about x: the normal leans 0.5° from +z.
  for (double tilt_deg : {0.0, 0.5}) {
    std::vector<Eigen::Vector3d> P;
    for (int j = 0; j < 20; ++j) {
      for (int i = 0; i < 20; ++i) {
        P.emplace_back(i * kS, j * kS, std::tan(DegToRad(tilt_deg)) * j * kS);
      }
    }
    DiscriminatorOptions options;
    options.theta_min_rad = DegToRad(1);
    options.drag_directions = ClawDragDirections();
    auto result = Discriminate(P, options);
    ASSERT_TRUE(result.ok());
    EXPECT_GT(result->summary.contactable_triangles, 100u);
    for (const auto& d : result->directions) {
      EXPECT_TRUE(d.graspable_triangles.empty()) << "tilt " << tilt_deg;
    }
  }
}

TEST(DiscriminatorCases, ReportsTrianglesWithCentreNormalAndTheta) {
  std::vector<bool> on_face;
  const auto P = UpwardLedge(12, 12e-6, &on_face);
  DiscriminatorOptions options;
  auto result = Discriminate(P, options);
  ASSERT_TRUE(result.ok());
  ASSERT_FALSE(result->directions[0].graspable_triangles.empty());
  const double r = options.hook_radius_m;
  for (const auto& t : result->directions[0].graspable_triangles) {
    EXPECT_LT(t.triangle[0], t.triangle[1]);
    EXPECT_LT(t.triangle[1], t.triangle[2]);
    for (std::uint32_t v : t.triangle) {
      EXPECT_NEAR((P[v] - t.centre).norm(), r, 1e-6 * r);  // ball rests on it
    }
    EXPECT_NEAR(t.normal.norm(), 1.0, 1e-12);
    EXPECT_NEAR(t.theta_rad, std::acos(t.normal.dot(Eigen::Vector3d(0, 1, 0))), 1e-12);
    EXPECT_LE(t.theta_rad, DegToRad(50) + 1e-12);
  }
}

TEST(DiscriminatorCases, BoundaryContactsAreCountedApartAndOptional) {
  std::vector<bool> on_face;
  const auto P = UpwardLedge(10, 12e-6, &on_face);
  DiscriminatorOptions options;
  auto excluded = Discriminate(P, options);
  options.include_boundary = true;
  auto included = Discriminate(P, options);
  ASSERT_TRUE(excluded.ok() && included.ok());
  EXPECT_GT(excluded->summary.contact.boundary_contacts, 0u);
  EXPECT_EQ(excluded->summary.contact.boundary_contacts,
            included->summary.contact.boundary_contacts);
  EXPECT_EQ(included->summary.contacts,
            excluded->summary.contacts + excluded->summary.contact.boundary_contacts);
}

TEST(DiscriminatorCases, FewerThanThreePointsGiveAnEmptyResult) {
  std::vector<Eigen::Vector3d> P = {{0, 0, 0}, {1e-6, 0, 0}};
  auto result = Discriminate(P, DiscriminatorOptions());
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result->summary.contacts, 0u);
  EXPECT_TRUE(result->directions[0].graspable_points.empty());
}

TEST(DiscriminatorValidation, EveryBadOptionNamesItsField) {
  const std::vector<Eigen::Vector3d> P = {{0, 0, 0}, {1e-6, 0, 0}, {0, 1e-6, 0}};
  struct Bad {
    const char* field;
    void (*mutate)(DiscriminatorOptions&);
  };
  const Bad bad[] = {
      {"hook_radius_m", [](DiscriminatorOptions& o) { o.hook_radius_m = 0; }},
      {"hook_radius_m", [](DiscriminatorOptions& o) { o.hook_radius_m = -1e-5; }},
      {"hook_radius_m", [](DiscriminatorOptions& o) { o.hook_radius_m = NAN; }},
      {"theta_min_rad", [](DiscriminatorOptions& o) { o.theta_min_rad = -0.1; }},
      {"theta_min_rad", [](DiscriminatorOptions& o) { o.theta_min_rad = M_PI / 2; }},
      {"theta_min_rad", [](DiscriminatorOptions& o) { o.theta_min_rad = NAN; }},
      {"drag_directions", [](DiscriminatorOptions& o) { o.drag_directions = {}; }},
      {"drag_directions[1]",
       [](DiscriminatorOptions& o) {
         o.drag_directions = {{0, -1, 0}, {0, 0, 0}};
       }},
      {"drag_directions[0]",
       [](DiscriminatorOptions& o) {
         o.drag_directions = {{INFINITY, 0, 0}};
       }},
      {"tolerance", [](DiscriminatorOptions& o) { o.tolerance = -1; }},
      {"footprint",
       [](DiscriminatorOptions& o) {
         o.footprint = FootprintRect{1, 0, 0, 1};
       }},
      {"num_threads", [](DiscriminatorOptions& o) { o.num_threads = -2; }},
  };
  for (const Bad& b : bad) {
    DiscriminatorOptions options;
    b.mutate(options);
    auto result = Discriminate(P, options);
    ASSERT_FALSE(result.ok()) << b.field;
    EXPECT_EQ(result.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(result.status().message().find(b.field), std::string::npos)
        << result.status().message();
  }
}

TEST(DiscriminatorValidation, NonFinitePointIsNamedByIndex) {
  std::vector<Eigen::Vector3d> P(10, Eigen::Vector3d(0, 0, 0));
  for (int i = 0; i < 10; ++i) P[i].x() = i * 1e-6;
  P[7].z() = NAN;
  auto result = Discriminate(P, DiscriminatorOptions());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(result.status().message().find("point 7"), std::string::npos);
}

std::vector<Eigen::Vector3d> RoughGrid(int n) {
  std::vector<Eigen::Vector3d> P;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      P.emplace_back(i * kS, j * kS, 6e-6 * std::sin(0.7 * i) * std::cos(0.45 * j));
    }
  }
  return P;
}

TEST(DiscriminatorControl, CancellationStopsWithCancelled) {
  const auto P = RoughGrid(120);
  std::atomic<int> polls{0};
  DiscriminatorOptions options;
  options.should_stop = [&] { return ++polls > 3; };
  auto result = Discriminate(P, options);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kCancelled);
}

TEST(DiscriminatorControl, ProgressIsMonotonicAndReachesOne) {
  const auto P = RoughGrid(100);
  std::vector<double> seen;
  DiscriminatorOptions options;
  options.on_progress = [&](double f) { seen.push_back(f); };
  ASSERT_TRUE(Discriminate(P, options).ok());
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
}

TEST(DiscriminatorControl, ThreadCountDoesNotChangeTheAnswer) {
  const auto P = RoughGrid(90);
  DiscriminatorOptions options;
  options.drag_directions = ClawDragDirections();
  options.num_threads = 1;
  auto one = Discriminate(P, options);
  options.num_threads = 3;
  auto three = Discriminate(P, options);
  ASSERT_TRUE(one.ok() && three.ok());
  ASSERT_EQ(one->contacts.contacts.size(), three->contacts.contacts.size());
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(one->directions[k].graspable_points, three->directions[k].graspable_points);
  }
}

TEST(FrictionLink, ThetaMinFromFriction) {
  auto t = ThetaMinFromFriction(std::tan(DegToRad(40)), DegToRad(90));
  ASSERT_TRUE(t.ok());
  EXPECT_NEAR(RadToDeg(*t), 50.0, 1e-9);
  EXPECT_EQ(ThetaMinFromFriction(-1, 1).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(ThetaMinFromFriction(0, DegToRad(90)).status().code(), StatusCode::kOutOfRange);
  EXPECT_NEAR(*ThetaMinFromFriction(10, DegToRad(30)), 0.0, 0);
}

// Far outliers and huge coordinates (regression input:
// tests/fuzz/regressions/analyze_request_fuzzer/contact_finder_ring_overflow.pb).
// 1. The contact finder turns d2 * scale into a ring index for every grid
//    candidate; far points make that beyond INT_MAX or Inf, and converting
//    such a double to int would be undefined (gcc's -fsanitize=undefined
//    does not check float casts; clang's does). Far (but supported)
//    outliers must leave the contacts of the ordinary points exactly as
//    they are.
// 2. Coordinates near 1e300 are finite, but their squared differences are
//    Inf, which would make the radius grid loop forever (cell size growing
//    to Inf). They are refused, naming the point.
std::vector<Eigen::Vector3d> FuzzRegressionGrid() {
  std::vector<Eigen::Vector3d> P;
  for (int j = 0; j < 12; ++j) {
    for (int i = 0; i < 12; ++i) {
      P.emplace_back(i * 1e-3, j * 1e-3, 0.4e-3 * std::sin(1.7 * i + 2.3 * j));
    }
  }
  return P;
}

DiscriminatorOptions FuzzRegressionOptions() {
  DiscriminatorOptions o;
  o.hook_radius_m = 1.5e-3;
  o.include_boundary = true;  // the outliers would move the footprint
  o.num_threads = 1;
  return o;
}

TEST(DiscriminatorCases, FarOutliersLeaveTheContactsUnchanged) {
  const std::vector<Eigen::Vector3d> P = FuzzRegressionGrid();
  Result<ContactSet> plain = FindContacts(P, FuzzRegressionOptions());
  ASSERT_TRUE(plain.ok()) << plain.status().ToString();
  ASSERT_FALSE(plain->contacts.empty());

  std::vector<Eigen::Vector3d> Q = P;  // outliers last: indices unchanged
  Q.emplace_back(0.0, 0.0, 4.4999302294453146e+45);
  Q.emplace_back(-4.4658129466575636e+39, -5.77874469868716e+20, 4.5000076658249317e+45);
  Q.emplace_back(1.6436709313281726e+30, 1.5269968376096076e+17, -4.500018380911004e+45);
  Q.emplace_back(0.0, 4.4997765316905995e+45, 0.0);
  Result<ContactSet> with = FindContacts(Q, FuzzRegressionOptions());
  ASSERT_TRUE(with.ok()) << with.status().ToString();
  ASSERT_EQ(with->contacts.size(), plain->contacts.size());
  for (std::size_t i = 0; i < plain->contacts.size(); ++i) {
    EXPECT_EQ(with->contacts[i].triangle, plain->contacts[i].triangle) << i;
    EXPECT_EQ(with->contacts[i].centre, plain->contacts[i].centre) << i;
  }
}

TEST(DiscriminatorCases, CoordinatesWhoseSquaresOverflowAreRefused) {
  std::vector<Eigen::Vector3d> Q = FuzzRegressionGrid();
  Q.emplace_back(1e308, -1e308, 1e308);
  Q.emplace_back(0.0, 0.0, 4.4999302294453146e+303);
  Result<ContactSet> r = FindContacts(Q, FuzzRegressionOptions());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(r.status().message(),
            "point 144 has a coordinate beyond the supported magnitude of 1e50 m");

  DiscriminatorOptions o = FuzzRegressionOptions();
  o.hook_radius_m = 1e300;
  r = FindContacts(FuzzRegressionGrid(), o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace clawplan
