// Exit codes of the command-line tools, one mapping from core Status codes
// so every tool fails the same way (documented in the README).
#pragma once

#include "clawplan/status.h"

namespace clawplan::flags {

enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,       // a bug; the message says where
  kExitUsage = 2,          // bad flag or parameter value
  kExitBadInput = 3,       // the input file is missing, malformed or truncated
  kExitLimit = 4,          // a size limit would be exceeded
  kExitInterrupted = 5,    // cancelled or past its deadline
  kExitUnavailable = 6,    // a server or file could not be reached
  kExitNotAuthorised = 7,  // the server refused the token or certificate
};

// kInvalidArgument maps to kExitUsage unless `input_error` says the
// problem is in the input data (then kExitBadInput).
int ExitCodeFor(const Status& status, bool input_error = false);

}  // namespace clawplan::flags
