// libFuzzer target: arbitrary bytes as a serialized grasp.v1.PlanGraspRequest,
// decoded, analysed and planned as grasp_server's PlanGrasp does. See
// request_fuzz.h and tests/fuzz/README.md.
#include "request_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return clawplan::fuzz::FuzzPlanGraspRequest(data, size);
}
