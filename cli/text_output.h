// Where a command's text output (a JSON report) goes: a file, or standard
// output when the user gives "-".
#pragma once

#include <string>
#include <string_view>

#include "clawplan/status.h"

namespace clawplan::cli {

// Writes `text` to standard output if `path_or_dash` is "-", otherwise to
// the file `path_or_dash`, created or truncated. Returns UNAVAILABLE
// "cannot write PATH" if the file cannot be opened or fully written; the
// standard-output case always returns OK.
Status WriteTextOutput(const std::string& path_or_dash, std::string_view text);

}  // namespace clawplan::cli
