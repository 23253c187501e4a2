// ReadTokenFile: a bearer token kept in a file, read the same way by
// grasp_server, grasp_client and claw_adapter.
//
// The file holds the token and nothing else; surrounding whitespace (the
// trailing newline an editor adds, a \r from Windows) is dropped. A token
// with whitespace or control characters inside (two lines, "a b") is
// refused rather than cut: it could not travel in an "authorization:
// Bearer" header as written, and cutting it would make the client and the
// server disagree. A file is better than a --token flag, whose value other
// users see in `ps`.
#pragma once

#include <string>

#include "clawplan/status.h"

namespace clawplan::flags {

// The token in the file at `path`. NOT_FOUND when it cannot be read;
// INVALID_ARGUMENT when it holds no token or one with whitespace or control
// characters inside. Messages start with `origin` (e.g. "--token-file",
// "CLAWPLAN_TOKEN_FILE (--token-file)") and name the file.
Result<std::string> ReadTokenFile(const std::string& path, const std::string& origin);

}  // namespace clawplan::flags
