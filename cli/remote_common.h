// What every remote command of grasp_client shares: the connection flags
// (--server, --token, TLS, --deadline-s, --attempts), turning them into the
// client library's ClientOptions, and one-line error messages that name the
// server.
#pragma once

#include <string>

#include "clawplan/client/client_options.h"
#include "clawplan/status.h"
#include "cli/command_line.h"
#include "flags/flag_parser.h"

namespace clawplan::cli {

// Declares --server, --token, --token-file, --tls, --tls-ca, --tls-cert,
// --tls-key, --tls-server-name, --deadline-s, --attempts. The defaults of
// the last two are given, as they differ between commands.
void AddConnectionFlags(flags::FlagParser& flags, double default_deadline_s, int default_attempts);

// INVALID_ARGUMENT naming the flag: --server missing or empty, a bad
// number, --tls-cert without --tls-key; NOT_FOUND / UNAVAILABLE for a
// --token-file that cannot be read.
Result<client::ClientOptions> ParseConnectionFlags(const flags::FlagParser& flags,
                                                   double default_deadline_s, int default_attempts);

// "server ADDR: MESSAGE" for an error the server (or the transport) gave;
// UNAVAILABLE reads "cannot reach server ADDR: ...", DEADLINE_EXCEEDED
// names the deadline.
std::string ServerError(const client::ClientOptions& options, const Status& status);

}  // namespace clawplan::cli
