// Reader of PCL's PCD files (format versions 0.7, and leniently 0.5 / 0.6).
//
// Header: '#' comment lines, then VERSION, FIELDS (or the old COLUMNS),
// SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS and finally DATA, which
// must be ascii, binary or binary_compressed. Missing SIZE / TYPE / COUNT
// lines default to 4 / F / 1 for every field (old files); a missing POINTS is
// WIDTH * HEIGHT, missing WIDTH and HEIGHT mean POINTS x 1, a missing HEIGHT
// is 1. VIEWPOINT is validated and ignored, as PCL does when loading: the
// points are returned in the sensor frame they are stored in.
//
// Fields: x, y and z must exist, each with TYPE F, SIZE 4 or 8 and COUNT 1.
// Every other field (rgb, rgba, normal_*, curvature, intensity, label, the
// "_" padding, multi-count descriptors) is skipped whatever its SIZE / TYPE
// (F 4/8, I or U 1/2/4/8) and COUNT.
//
// Data: ascii has one point per line with exactly sum(COUNT) values (blank
// lines are skipped); binary is packed rows of sum(SIZE * COUNT) bytes in
// little-endian byte order (what PCL writes on every common machine);
// binary_compressed is a uint32 compressed size, a uint32 uncompressed size
// and an LZF stream (core/io/lzf.h) that decompresses to the fields stored
// one after the other, each as an array over all points. Bytes after the
// declared points are ignored, as PCL does.
//
// Grid: HEIGHT > 1 is an organized cloud and keeps width / height (unless
// non-finite points are dropped, see core/io/scan_reader.h); HEIGHT == 1 is
// unorganized.
//
// Errors (all messages start with `name`): INVALID_ARGUMENT for an empty
// input, an unknown header keyword, SIZE / TYPE / COUNT lists whose length
// differs from FIELDS, unsupported SIZE / TYPE pairs, POINTS != WIDTH *
// HEIGHT, a missing or non-float x / y / z, an unknown DATA kind, ascii rows
// with too few or too many values or a non-numeric coordinate; DATA_LOSS for
// a header without DATA line, data shorter than declared (binary, compressed
// or ascii; checked before anything is allocated), and corrupt compressed
// data.
#pragma once

#include <string_view>

#include "clawplan/io/scan_reader.h"
#include "clawplan/point_patch.h"
#include "clawplan/status.h"

namespace clawplan {

// Parses the whole content of a PCD file. See above and scan_reader.h.
Result<PointPatch> ReadPcd(std::string_view bytes, const ScanReadOptions& options,
                           std::string_view name);

}  // namespace clawplan
