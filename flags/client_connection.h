// The connection flags grasp_client and claw_adapter share, and the
// environment variables they fall back on: one declaration and one reading,
// so that both tools (and their docs) agree.
#pragma once

#include <string>
#include <utility>

#include "clawplan/status.h"
#include "flags/flag_parser.h"

namespace clawplan::flags {

// Flag name -> variable, read when the command line does not give the
// flag. CLAWPLAN_TOKEN_FILE is also grasp_server's variable for its own
// --token-file: one file serves both sides. The TLS client files have their
// own names (CLAWPLAN_TLS_CERT / _KEY are the server's certificate). There
// is no variable for --token: a token belongs in a file (token_file.h).
inline constexpr std::pair<const char*, const char*> kConnectionVariables[] = {
    {"server", "CLAWPLAN_SERVER"},      {"token-file", "CLAWPLAN_TOKEN_FILE"},
    {"tls-ca", "CLAWPLAN_TLS_CA"},      {"tls-cert", "CLAWPLAN_CLIENT_CERT"},
    {"tls-key", "CLAWPLAN_CLIENT_KEY"}, {"tls-server-name", "CLAWPLAN_TLS_SERVER_NAME"},
};

// What the token-file and TLS flags say (fields as the client library's
// ClientOptions has them).
struct ClientConnection {
  std::string token;  // read from --token-file
  bool tls = false;
  std::string tls_root_ca_file, tls_client_cert_file, tls_client_key_file, tls_server_name;
};

// Declares --token-file, --tls, --tls-ca, --tls-cert, --tls-key and
// --tls-server-name, and binds every flag of kConnectionVariables that the
// parser declares (--server must be declared before this call to be bound).
void AddClientConnectionFlags(FlagParser& parser);

// Reads them: the token file (token_file.h, named by its origin), the TLS
// files as given. INVALID_ARGUMENT for --tls-cert without --tls-key (or the
// other way round); NOT_FOUND / INVALID_ARGUMENT for a token file that
// cannot be read or holds no token. A --token-file from the environment is
// skipped when `token_given` (a --token on the command line wins).
Result<ClientConnection> ReadClientConnection(const FlagParser& parser, bool token_given = false);

}  // namespace clawplan::flags
