// `grasp_client info --server HOST:PORT`: the server's version, limits and
// defaults. `grasp_client health --server HOST:PORT`: exit 0 when the
// server reports SERVING, 6 otherwise (not serving, unreachable, refused).
#pragma once

#include <string>
#include <vector>

namespace clawplan::cli {

int RunInfoCommand(const std::vector<std::string>& args);
int RunHealthCommand(const std::vector<std::string>& args);

}  // namespace clawplan::cli
