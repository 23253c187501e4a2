// grasp_client: the project's command-line tool.
//   grasp_client analyze FILE --local [flags]   analyse a scan in-process
//   grasp_client analyze FILE --server ADDR     ... on a grasp_server
//   grasp_client stream|info|health|bench --server ADDR
//   grasp_client plan FILE --local|--server A  recommended claw poses
//   grasp_client profile FILE --local [flags]   2D discriminator on a profile
//   grasp_client synth OUT.xyz [flags]          write a synthetic rough wall
// Run `grasp_client help` or `grasp_client analyze --help` for the flags.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/analyze_command.h"
#include "cli/plan_command.h"
#include "cli/profile_command.h"
#include "cli/remote_bench.h"
#include "cli/remote_info.h"
#include "cli/remote_stream.h"
#include "cli/synth_command.h"
#include "flags/exit_codes.h"

namespace {

const char kUsage[] =
    "usage: grasp_client COMMAND [args]\n"
    "commands:\n"
    "  analyze FILE --local [flags]   find graspable points on a scanned wall\n"
    "  plan FILE --local|--server A    recommended claw poses (centre, yaw) on a wall\n"
    "  profile FILE --local [flags]   the paper's 2D method on a line of the wall\n"
    "  synth OUT.xyz [flags]          write a seeded Gaussian rough wall\n"
    "  analyze FILE --server ADDR     the same analysis on a grasp_server\n"
    "  stream DIR --server ADDR       stream every scan of DIR to a grasp_server\n"
    "  info --server ADDR             the server's version, limits and defaults\n"
    "  health --server ADDR           exit 0 when the server is SERVING, 6 otherwise\n"
    "  bench --server ADDR [flags]    load test: --clients N --requests M --points P\n"
    "  help                           this text\n"
    "Run 'grasp_client analyze --help' for the analysis flags.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return clawplan::flags::kExitUsage;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "analyze") return clawplan::cli::RunAnalyzeCommand(args);
  if (command == "stream") return clawplan::cli::RunStreamCommand(args);
  if (command == "info") return clawplan::cli::RunInfoCommand(args);
  if (command == "health") return clawplan::cli::RunHealthCommand(args);
  if (command == "bench") return clawplan::cli::RunBenchCommand(args);
  if (command == "plan") return clawplan::cli::RunPlanCommand(args);
  if (command == "profile") return clawplan::cli::RunProfileCommand(args);
  if (command == "synth") return clawplan::cli::RunSynthCommand(args);
  if (command == "help" || command == "--help" || command == "-h") {
    std::fputs(kUsage, stdout);
    return clawplan::flags::kExitOk;
  }
  std::fprintf(stderr, "grasp_client: unknown command '%s'\n%s", command.c_str(), kUsage);
  return clawplan::flags::kExitUsage;
}
