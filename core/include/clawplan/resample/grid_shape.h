// Inferring the grid shape of points given in file order.
//
// Formats without a grid shape (XYZ / CSV text, PLY) still often hold a
// regular grid: a profilometer or DEM export, or `grasp_client synth`,
// writes the nodes row by row. InferGridShape recognises such a list, so
// that the patch can be organized (and resampled bicubically) as if the
// file had declared width and height.
//
// What is recognised: n points, in list order p0, p1, ..., that are the
// nodes of a regular grid (in x, y; z is free) listed row by row, each row
// in the same direction: points[row * w + col] at origin + col * a + row * b
// for steps a, b. The fast direction a may be along x, along y, or any
// other direction (a rotated grid), each step of either sign; b may point
// either way across it. Precisely, with t = relative_tolerance, s = p1 - p0
// (x, y) and the row-break threshold d = max(0.01, 5 t) * |s|:
//  1. n >= 4 and |s| > 0 (finite);
//  2. the first row ends at the first index w >= 2 with
//     |(p[w] - p[w-1]) - s| > d (in x, y), that is where the step breaks;
//     there must be such a w (one row is not a grid);
//  3. n is a multiple of w, and the second row steps like the first:
//     |(p[i] - p[i-1]) - s| <= d for w < i < 2w;
//  4. DetectRegularGrid (regular_grid.h) accepts the points as a w x (n / w)
//     grid with tolerance t: every point within t times the shorter fitted
//     step of its node, steps not nearly parallel.
// Rule 4 alone decides what is a grid; rules 1-3 only pick the width in
// O(w) and reject most non-grids early. For t <= 0.002 (the default is
// 1e-4) every list that rule 4 accepts for some width is recognised with
// that width; with a larger t a grid whose steps are nearly parallel may be
// missed.
//
// Not recognised: scattered points; a grid jittered beyond t; a ragged grid
// (a point missing, or a row shorter than the others); a duplicated point
// (n no longer a multiple of w, or a zero step); a single row or column;
// fewer than 4 points; rows in alternating directions (serpentine scans);
// non-finite coordinates.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "clawplan/resample/regular_grid.h"

namespace clawplan {

// The grid (width = w, height = n / w, and its fitted geometry) when
// `points` in their given order form a grid as described above; otherwise
// nullopt and, when `why_not` is given, a one-line reason stored there
// (e.g. "the step breaks nowhere: the points form one row"). Never throws;
// O(points.size()).
std::optional<RegularGrid> InferGridShape(const std::vector<Eigen::Vector3d>& points,
                                          double relative_tolerance = kDefaultGridTolerance,
                                          std::string* why_not = nullptr);

}  // namespace clawplan
