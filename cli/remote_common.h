// What every remote command of grasp_client shares: the connection flags
// (--server, --token, TLS, --deadline-s, --attempts), turning them into the
// client library's ClientOptions, and one-line error messages that name the
// server.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "clawplan/client/client_options.h"
#include "clawplan/status.h"
#include "cli/command_line.h"
#include "flags/flag_parser.h"

namespace clawplan::cli {

// Declares --server, --token, --token-file, --tls, --tls-ca, --tls-cert,
// --tls-key, --tls-server-name, --deadline-s, --attempts. The defaults of
// the last two are given, as they differ between commands. Absent flags
// are read from the environment (CLAWPLAN_SERVER, ...); the command line
// wins (flags/client_connection.h).
void AddConnectionFlags(flags::FlagParser& flags, double default_deadline_s, int default_attempts);

// For commands that run --local or on a server (analyze, plan): true when
// `args` ask for a server, i.e. give --server, or give no --local while
// CLAWPLAN_SERVER is set (and not empty).
bool WantsServer(const std::vector<std::string>& args);

// INVALID_ARGUMENT naming the flag: --server missing or empty, a bad
// number, --tls-cert without --tls-key; NOT_FOUND / INVALID_ARGUMENT for a
// --token-file that cannot be read or holds no token (token_file.h). A
// --token on the command line wins over CLAWPLAN_TOKEN_FILE.
Result<client::ClientOptions> ParseConnectionFlags(const flags::FlagParser& flags,
                                                   double default_deadline_s, int default_attempts);

// "server ADDR: MESSAGE" for an error the server (or the transport) gave;
// UNAVAILABLE reads "cannot reach server ADDR: ...", DEADLINE_EXCEEDED
// names the deadline.
std::string ServerError(const client::ClientOptions& options, const Status& status);

}  // namespace clawplan::cli
