// Reader of PLY (Stanford polygon) files.
//
// Header: the "ply" magic line, "format ascii 1.0" | "format
// binary_little_endian 1.0" | "format binary_big_endian 1.0", "comment" and
// "obj_info" lines, "element <name> <count>" followed by its "property <type>
// <name>" and "property list <count type> <item type> <name>" lines, and
// "end_header". Types: char uchar short ushort int uint float double and
// their aliases int8 uint8 int16 uint16 int32 uint32 float32 float64.
//
// Points: the x, y and z properties of the "vertex" element, wherever they
// sit among its other properties, of any scalar type (values are converted
// to double exactly). Elements before "vertex" are skipped (their lists
// walked in binary files); elements after it (faces, edges, ...) are not
// read. The ascii body has one element instance per line (blank lines are
// skipped); a vertex line must hold exactly the values its properties
// declare.
//
// Grid shape: as for XYZ (xyz_reader.h), the result is organized when the
// vertices, in file order, form a regular grid row by row as
// InferGridShape (clawplan/resample/grid_shape.h) recognises it with the
// default tolerance, and no vertex was dropped; otherwise unorganized.
//
// Errors (messages start with `name`): INVALID_ARGUMENT for an empty input,
// a missing magic line, an unknown format or version, unknown keywords or
// property types, no vertex element, a missing x / y / z or one declared as
// a list, ascii vertex lines with too few / too many / non-numeric values;
// DATA_LOSS for a header without end_header and a body shorter than the
// header declares (checked before anything is allocated).
#pragma once

#include <string_view>

#include "clawplan/io/scan_reader.h"
#include "clawplan/point_patch.h"
#include "clawplan/status.h"

namespace clawplan {

// Parses the whole content of a PLY file. See above and scan_reader.h.
Result<PointPatch> ReadPly(std::string_view bytes, const ScanReadOptions& options,
                           std::string_view name);

}  // namespace clawplan
