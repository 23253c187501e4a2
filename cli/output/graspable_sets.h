// The input every graspability writer (SVG, PLY) takes: per drag direction,
// the graspable points of an analysed patch, plus the colours the writers
// share and the checks they share.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "clawplan/point_patch.h"
#include "clawplan/status.h"

namespace clawplan {

struct DirectionPoints {
  Eigen::Vector3d direction;                 // unit drag direction (wall frame)
  std::vector<std::uint32_t> point_indices;  // graspable points, indices into the analysed patch
};

// An 8-bit RGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  const char* name = "";  // a word for legends and PLY comments, e.g. "red"
};

// Number of distinct direction colours; direction k gets colour
// DirectionColour(k % kDirectionColourCount).
inline constexpr std::size_t kDirectionColourCount = 8;

// The colour of graspable points of direction k, the same in SVG and PLY:
//   0 red (228,26,28)      1 white (255,255,255)   2 black (0,0,0)
//   3 orange (255,127,0)   4 magenta (231,41,138)  5 cyan (0,230,230)
//   6 brown (166,86,40)    7 pink (247,129,191)
// Indices past 7 cycle. None of them is grey (the PLY colour of ordinary
// points) and none lies on the SVG height ramp's purple-blue-green-yellow.
inline Rgb DirectionColour(std::size_t k) {
  static constexpr Rgb kPalette[kDirectionColourCount] = {
      {228, 26, 28, "red"},    {255, 255, 255, "white"},  {0, 0, 0, "black"},
      {255, 127, 0, "orange"}, {231, 41, 138, "magenta"}, {0, 230, 230, "cyan"},
      {166, 86, 40, "brown"},  {247, 129, 191, "pink"},
  };
  return kPalette[k % kDirectionColourCount];
}

// "(0,-1,0)", "(0.707,0.707,0)": each component with up to 3 significant
// digits, |v| < 5e-4 printed as 0 (never "-0").
inline std::string FormatDirection(const Eigen::Vector3d& d) {
  std::string s = "(";
  for (int k = 0; k < 3; ++k) {
    char buf[32];
    const double v = std::abs(d[k]) < 5e-4 ? 0.0 : d[k];
    // to_chars, unlike printf, ignores the C locale's decimal separator.
    const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 3);
    s.append(buf, r.ptr);
    s += k < 2 ? "," : ")";
  }
  return s;
}

// The checks both writers make before touching `path` (named first in every
// message): INVALID_ARGUMENT when the patch is empty, its origin or one of
// its points is not finite (naming the point index), a direction is not
// finite, or a point index is out of range (naming the direction, the
// position in point_indices, the index and the patch size).
inline Status ValidateGraspableSets(const std::string& path, const PointPatch& analysed,
                                    const std::vector<DirectionPoints>& directions) {
  const std::string source = analysed.source.empty() ? "the patch" : "patch " + analysed.source;
  if (analysed.empty()) {
    return InvalidArgument(path + ": " + source + " is empty (no points to draw)");
  }
  if (!analysed.origin.allFinite()) {
    return InvalidArgument(path + ": " + source + " has a non-finite origin");
  }
  for (std::size_t i = 0; i < analysed.points.size(); ++i) {
    if (!analysed.points[i].allFinite()) {
      return InvalidArgument(path + ": " + source + ": point " + std::to_string(i) +
                             " has a non-finite coordinate");
    }
  }
  const std::size_t n = analysed.points.size();
  for (std::size_t k = 0; k < directions.size(); ++k) {
    const DirectionPoints& d = directions[k];
    if (!d.direction.allFinite()) {
      return InvalidArgument(path + ": direction " + std::to_string(k) +
                             " has a non-finite component");
    }
    for (std::size_t j = 0; j < d.point_indices.size(); ++j) {
      if (d.point_indices[j] >= n) {
        return InvalidArgument(
            path + ": direction " + std::to_string(k) + " (drag " + FormatDirection(d.direction) +
            "): point_indices[" + std::to_string(j) + "] = " + std::to_string(d.point_indices[j]) +
            " is out of range (the analysed patch has " + std::to_string(n) + " points)");
      }
    }
  }
  return Status();
}

}  // namespace clawplan
