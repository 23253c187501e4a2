// The environment variables a client tool (grasp_client, claw_adapter)
// reads for its connection flags when the command line does not give them:
// one table, so that both tools and their docs agree.
#pragma once

#include <utility>

namespace clawplan::flags {

// Flag name -> variable. CLAWPLAN_TOKEN_FILE is also grasp_server's
// variable for its own --token-file: one file serves both sides. The TLS
// client files have their own names (CLAWPLAN_TLS_CERT / _KEY are the
// server's certificate). There is no variable for --token: a token belongs
// in a file (token_file.h).
inline constexpr std::pair<const char*, const char*> kConnectionVariables[] = {
    {"server", "CLAWPLAN_SERVER"},      {"token-file", "CLAWPLAN_TOKEN_FILE"},
    {"tls-ca", "CLAWPLAN_TLS_CA"},      {"tls-cert", "CLAWPLAN_CLIENT_CERT"},
    {"tls-key", "CLAWPLAN_CLIENT_KEY"}, {"tls-server-name", "CLAWPLAN_TLS_SERVER_NAME"},
};

}  // namespace clawplan::flags
