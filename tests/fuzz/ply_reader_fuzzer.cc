// libFuzzer target: arbitrary bytes as the content of a .ply scan file
// (core/io/ply_reader.h through ReadScanFromBuffer). Seeds:
// tests/fuzz/corpus/ply_reader_fuzzer/, regressions:
// tests/fuzz/regressions/ply_reader_fuzzer/. See tests/fuzz/README.md.
#include <cstddef>
#include <cstdint>

#include "scan_reader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return clawplan::fuzz::FuzzScanReader(data, size, clawplan::ScanFormat::kPly, "fuzz.ply");
}
