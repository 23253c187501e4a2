// libFuzzer target: arbitrary bytes as a serialized grasp.v1.AnalyzeRequest,
// decoded, analysed (and planned, with its plan option) as grasp_server's
// Analyze does. See request_fuzz.h and tests/fuzz/README.md.
#include "request_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return clawplan::fuzz::FuzzAnalyzeRequest(data, size);
}
