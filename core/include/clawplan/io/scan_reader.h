// Scan input: the one entry point that turns a scanner's file (or the bytes
// of one) into a PointPatch.
//
// Supported formats, chosen by the file's extension (case-insensitive):
//   .pcd                      PCL point cloud data, DATA ascii / binary /
//                             binary_compressed (see core/io/pcd_reader.h)
//   .ply                      PLY ascii, binary_little_endian and
//                             binary_big_endian (see core/io/ply_reader.h)
//   .xyz .txt .csv .asc       delimited text "x y z ..." as scanners export it
//                             (see core/io/xyz_reader.h)
//
// Guarantees shared by every reader:
//  * Coordinates are returned in metres: the file's numbers are multiplied by
//    MetresPer(options.units). Values stored as float32 are widened to double
//    exactly; nothing else is rounded (apart from the unit multiplication).
//  * The patch's origin is zero and its points are the file's coordinates;
//    call CentreOrigin() to move the origin next to the points.
//  * patch.source is the path (or the `name` given to ReadScanFromBuffer).
//  * Non-finite coordinates (NaN, +-Inf; PCL writes the missing points of an
//    organized cloud as NaN) are an INVALID_ARGUMENT error naming the file,
//    the 0-based point index and, for text data, the 1-based line number.
//    With options.drop_non_finite they are dropped instead. An organized cloud
//    that lost points this way is returned unorganized (width = height = 0),
//    because its grid no longer matches the points.
//  * PCD keeps its declared grid shape (HEIGHT > 1; HEIGHT 1 is
//    unorganized). PLY and XYZ declare none: they are organized when their
//    points in file order form a regular grid row by row (x or y fastest,
//    rotated allowed; InferGridShape in clawplan/resample/grid_shape.h,
//    default tolerance) and no point was dropped, else unorganized.
//  * A well-formed file that declares zero points yields an empty patch.
//  * Malformed input never crashes or hangs, and declared sizes are checked
//    against the bytes present before anything is allocated: memory stays
//    within a small multiple of the input's size (for PCD binary_compressed,
//    of the size the LZF bytes can at most expand to). Error codes:
//      NOT_FOUND          the file does not exist
//      INVALID_ARGUMENT   empty file, bad header, unknown extension / format /
//                         DATA kind, missing x/y/z, malformed text values,
//                         non-finite coordinates (unless dropped)
//      DATA_LOSS          the data is shorter than the header declares
//                         (truncated file) or compressed data is corrupt
//      UNAVAILABLE        the file exists but cannot be read (permissions,
//                         I/O error)
//    Every message starts with the file name ("scan.pcd: ..." or
//    "scan.xyz:12: ..." when a line is known).
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "clawplan/point_patch.h"
#include "clawplan/status.h"
#include "clawplan/units.h"

namespace clawplan {

enum class ScanFormat { kPcd, kPly, kXyz };

// "PCD", "PLY" or "XYZ".
const char* ScanFormatName(ScanFormat format);

// The format implied by the extension of `path` (case-insensitive):
// .pcd -> kPcd; .ply -> kPly; .xyz, .txt, .csv, .asc -> kXyz. Any other (or
// no) extension is INVALID_ARGUMENT naming it and listing the accepted ones.
Result<ScanFormat> ScanFormatFromPath(std::string_view path);

struct ScanReadOptions {
  // Unit of the numbers in the file; they are converted to metres.
  LengthUnit units = LengthUnit::kMetre;
  // Drop points with a NaN or infinite coordinate instead of failing.
  bool drop_non_finite = false;
  // When not null, receives the number of points dropped (0 unless
  // drop_non_finite) once a read succeeds; left alone on an error.
  std::size_t* dropped_non_finite_count = nullptr;
};

// Reads the scan at `path`, choosing the format with ScanFormatFromPath().
// See the guarantees and error codes at the top of this file.
Result<PointPatch> ReadScan(const std::string& path, const ScanReadOptions& options = {});

// Parses `bytes` (the whole content of a scan file) as `format`. `name` only
// names the data in messages and becomes patch.source. Same guarantees as
// ReadScan, minus NOT_FOUND / UNAVAILABLE. Safe on arbitrary bytes (fuzzers,
// network uploads).
Result<PointPatch> ReadScanFromBuffer(std::string_view bytes, ScanFormat format,
                                      const ScanReadOptions& options, std::string_view name);

// Writes the patch as XYZ text: a few '#' comment lines, then one line
// "x y z" per point with the absolute coordinates (origin + point) in metres,
// 17 significant digits, so that ReadScan() of the file returns exactly these
// doubles. The grid shape is not stored, but the row-major order is: an
// organized patch that DetectRegularGrid (clawplan/resample/regular_grid.h)
// accepts with kDefaultGridTolerance reads back organized with the same
// width and height (see ReadScan). Replaces an existing file. Errors:
// NOT_FOUND when the directory does not exist, UNAVAILABLE when the file
// cannot be created or written completely.
Status WriteXyz(const std::string& path, const PointPatch& patch);

}  // namespace clawplan
