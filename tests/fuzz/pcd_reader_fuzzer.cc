// libFuzzer target: arbitrary bytes as the content of a .pcd scan file
// (core/io/pcd_reader.h through ReadScanFromBuffer). Seeds:
// tests/fuzz/corpus/pcd_reader_fuzzer/, regressions:
// tests/fuzz/regressions/pcd_reader_fuzzer/. See tests/fuzz/README.md.
#include <cstddef>
#include <cstdint>

#include "scan_reader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return clawplan::fuzz::FuzzScanReader(data, size, clawplan::ScanFormat::kPcd, "fuzz.pcd");
}
