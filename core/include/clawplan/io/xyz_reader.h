// Reader of delimited-text point lists ("XYZ", also .txt / .csv / .asc), the
// way scanner software exports them.
//
// Each data line starts with x, y and z; further columns (intensity, colour,
// normals, a trailing comment) are ignored. Columns are separated by spaces
// and tabs (any mix and number), or by a comma or a semicolon with optional
// whitespace around it. On a line that contains a semicolon the comma is not
// a separator, so "1,5;2,5;3,5" (decimal commas) is an error rather than
// being misread. Fields may be wrapped in double quotes. Lines end with "\n"
// or "\r\n".
//
// Skipped: blank lines, comment lines starting (after whitespace) with '#'
// or "//", and header lines. A header line is any line before the first data
// line that does not start with three numbers: a title such as "Exported
// selected points by TYScan 2012", a CSV header "x,y,z", a point count line.
// Once data has started, a line that does not start with three numbers is an
// error naming the file and the line: garbage is never skipped silently.
//
// Errors (messages start with "name:line: " where a line is known):
// INVALID_ARGUMENT for an empty input, no data line at all, a data line with
// fewer than three values, an empty or non-numeric x / y / z after data
// started.
//
// Grid shape: the result is organized (width x height) when its points, in
// file order, form a regular grid row by row, as InferGridShape
// (clawplan/resample/grid_shape.h) recognises it with the default tolerance:
// x or y fastest (or any rotated direction), steps of either sign, every
// point within 1e-4 times the shorter grid step of its node. This is what
// `grasp_client synth` and WriteXyz write for a grid. Otherwise (scattered,
// jittered, a point missing or repeated, one row, or a point dropped as
// non-finite) the result is unorganized.
#pragma once

#include <string_view>

#include "clawplan/io/scan_reader.h"
#include "clawplan/point_patch.h"
#include "clawplan/status.h"

namespace clawplan {

// Parses the whole content of an XYZ / CSV file. See above and
// scan_reader.h.
Result<PointPatch> ReadXyz(std::string_view bytes, const ScanReadOptions& options,
                           std::string_view name);

}  // namespace clawplan
