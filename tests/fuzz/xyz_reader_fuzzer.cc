// libFuzzer target: arbitrary bytes as the content of a .xyz scan file
// (core/io/xyz_reader.h through ReadScanFromBuffer). Seeds:
// tests/fuzz/corpus/xyz_reader_fuzzer/, regressions:
// tests/fuzz/regressions/xyz_reader_fuzzer/. See tests/fuzz/README.md.
#include <cstddef>
#include <cstdint>

#include "scan_reader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return clawplan::fuzz::FuzzScanReader(data, size, clawplan::ScanFormat::kXyz, "fuzz.xyz");
}
