// `grasp_client synth OUT.xyz [flags]`: write a seeded Gaussian rough wall
// (the generator the tests and benchmarks use) as an XYZ file in metres.
#pragma once

#include <string>
#include <vector>

namespace clawplan::cli {

int RunSynthCommand(const std::vector<std::string>& args);

}  // namespace clawplan::cli
