// Shared body of the scan-reader fuzz targets (pcd_reader_fuzzer.cc,
// ply_reader_fuzzer.cc, xyz_reader_fuzzer.cc): the bytes are the whole
// content of a scan file, parsed as the server and grasp_client parse an
// upload (ReadScanFromBuffer), once refusing and once dropping non-finite
// points. Beyond "no crash, no leak, no hang" it checks the guarantees of
// core/io/scan_reader.h and traps when one is broken.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "clawplan/io/scan_reader.h"

namespace clawplan::fuzz {

[[noreturn]] inline void Violated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz invariant violated: %s: %s\n", what, detail.c_str());
  std::abort();
}

inline void CheckScanResult(const Result<PointPatch>& result, const ScanReadOptions& options,
                            std::string_view name, std::size_t input_size) {
  if (!result.ok()) {
    const Status& s = result.status();
    const StatusCode c = s.code();
    if (c != StatusCode::kInvalidArgument && c != StatusCode::kDataLoss) {
      Violated("error code is neither INVALID_ARGUMENT nor DATA_LOSS", s.message());
    }
    if (s.message().rfind(std::string(name), 0) != 0) {
      Violated("error message does not start with the name", s.message());
    }
    return;
  }
  const PointPatch& p = *result;
  if (p.source != name) Violated("patch.source is not the name", p.source);
  if (!p.origin.isZero()) Violated("origin is not zero", "");
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    if (!p.points[i].allFinite()) {
      Violated("non-finite point returned", std::to_string(i));
    }
  }
  if ((p.width == 0) != (p.height == 0)) Violated("half a grid shape", "");
  if (p.width != 0 && p.width * p.height != p.points.size()) {
    Violated("grid shape does not match the points", "");
  }
  (void)options;
  (void)input_size;
}

inline int FuzzScanReader(const std::uint8_t* data, std::size_t size, ScanFormat format,
                          std::string_view name) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  for (bool drop : {false, true}) {
    ScanReadOptions options;
    options.drop_non_finite = drop;
    // A second unit exercises the scaling (values multiplied by 1e-3).
    options.units = drop ? LengthUnit::kMillimetre : LengthUnit::kMetre;
    Result<PointPatch> result = ReadScanFromBuffer(bytes, format, options, name);
    CheckScanResult(result, options, name, size);
  }
  return 0;
}

}  // namespace clawplan::fuzz
