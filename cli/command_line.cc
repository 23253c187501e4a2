#include "cli/command_line.h"

#include <cstdio>

#include "flags/exit_codes.h"

namespace clawplan::cli {

std::string OneLine(std::string message) {
  for (char& c : message) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return message;
}

int PrintError(const std::string& command, const std::string& message, int exit_code) {
  std::fprintf(stderr, "grasp_client %s: %s\n", command.c_str(), OneLine(message).c_str());
  return exit_code;
}

int CommandFailure(const std::string& command, const Status& status, bool input_error) {
  return PrintError(command, status.message(), flags::ExitCodeFor(status, input_error));
}

std::optional<int> ParseCommandFlags(const std::string& command, flags::FlagParser& flags,
                                     const std::vector<std::string>& args,
                                     const std::function<std::string()>& help) {
  if (Status s = flags.Parse(args); !s.ok()) return CommandFailure(command, s);
  if (flags.Has("help")) {
    std::fputs(help().c_str(), stdout);
    return flags::kExitOk;
  }
  return std::nullopt;
}

}  // namespace clawplan::cli
