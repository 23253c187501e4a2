// Seeded point sets for comparing the fast discriminator with the oracle:
// small enough (<= ~200 points) for the O(n^4) oracle, and chosen to hit
// every branch of the spec: gridded rough walls, jittered clouds, exactly
// planar patches (flat and tilted: co-circular ties), duplicates, tight
// clusters, steep ledges and overhangs (B-type grooves).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace clawplan::test_support {

enum class CaseKind {
  kGriddedRough,
  kJitteredRough,
  kFlatPlane,
  kTiltedPlane,
  kDuplicates,
  kCluster,
  kLedge,
  kOverhang,
  kCrest,
};

const char* CaseKindName(CaseKind kind);

struct OracleCase {
  std::string name;
  std::vector<Eigen::Vector3d> points;
};

// A deterministic case of the given kind; `seed` varies the surface.
// Coordinates are multiples of 2^-30 m, so translating them by multiples of
// 2^-30 m keeps them exact.
OracleCase MakeOracleCase(CaseKind kind, std::uint64_t seed);

// Rounds to the nearest multiple of 2^-30 m.
double Quantize(double v);

}  // namespace clawplan::test_support
