// grasp_server: the grasp.v1.GraspPlanner gRPC service. See --help.
#include <cstdio>
#include <string>
#include <vector>

#include "clawplan/compute/usable_cores.h"
#include "flags/environment.h"
#include "flags/exit_codes.h"
#include "server/grasp_server.h"
#include "server/server_config.h"

int main(int argc, char** argv) {
  namespace svc = clawplan::service;
  namespace flags = clawplan::flags;
  // In a container or under taskset: the cores this process may use.
  const int cores = clawplan::UsableCores();
  const std::vector<std::string> args(argv + 1, argv + argc);
  clawplan::Result<svc::ServerConfig> config =
      svc::ParseServerConfig(args, flags::ProcessEnvironment(), cores);
  if (!config.ok()) {
    std::fprintf(stderr, "grasp_server: %s\n", config.status().message().c_str());
    return flags::kExitUsage;
  }
  if (config->help) {
    std::fputs(svc::Usage(cores).c_str(), stdout);
    return flags::kExitOk;
  }
  return svc::RunGraspServer(*config);
}
