// What every grasp_client command does the same way: parse its flags (with
// --help), and report a failure as one stderr line with the exit code of
// its Status (flags/exit_codes.h).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "clawplan/status.h"
#include "flags/flag_parser.h"

namespace clawplan::cli {

// `message` with every line break replaced by a space, so that one error is
// one line of a log.
std::string OneLine(std::string message);

// Prints "grasp_client COMMAND: MESSAGE" (one line) to stderr; returns
// `exit_code`.
int PrintError(const std::string& command, const std::string& message, int exit_code);

// PrintError with the message and exit code of `status`
// (flags::ExitCodeFor(status, input_error)).
int CommandFailure(const std::string& command, const Status& status, bool input_error = false);

// Parses `args` into `flags` (declared by the caller, including a "help"
// switch). Returns the exit code when the command is already finished: a
// usage error (printed as CommandFailure) or --help (help() printed to
// stdout, kExitOk). std::nullopt: go on and run the command.
std::optional<int> ParseCommandFlags(const std::string& command, flags::FlagParser& flags,
                                     const std::vector<std::string>& args,
                                     const std::function<std::string()>& help);

}  // namespace clawplan::cli
