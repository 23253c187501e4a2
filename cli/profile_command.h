// `grasp_client profile FILE --local [flags]`: the paper's 2D method
// (Section 3.1) on a real scan. Extracts the profile under a line of the
// wall plane (a band of given half-width), runs the 2D discriminator and
// the A/B/C curve typing, prints a summary and optionally writes JSON.
#pragma once

#include <string>
#include <vector>

namespace clawplan::cli {

int RunProfileCommand(const std::vector<std::string>& args);

}  // namespace clawplan::cli
