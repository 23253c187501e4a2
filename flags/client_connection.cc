#include "flags/client_connection.h"

#include "flags/token_file.h"

namespace clawplan::flags {

void AddClientConnectionFlags(FlagParser& f) {
  f.AddValue("token-file", "F", "read the bearer token from file F (the token alone)");
  f.AddSwitch("tls", "use TLS with the system's root certificates");
  f.AddValue("tls-ca", "F", "use TLS, trusting the CA certificate(s) in PEM file F");
  f.AddValue("tls-cert", "F", "client certificate (PEM) for servers that require one");
  f.AddValue("tls-key", "F", "private key (PEM) of --tls-cert");
  f.AddValue("tls-server-name", "NAME",
             "check the server's certificate against NAME instead of the host");
  for (const auto& [flag, variable] : kConnectionVariables) f.BindEnv(flag, variable);
}

Result<ClientConnection> ReadClientConnection(const FlagParser& f, bool token_given) {
  ClientConnection c;
  const bool file_from_command_line = f.Source("token-file") == ValueSource::kCommandLine;
  if (token_given && file_from_command_line) {
    return InvalidArgument("--token and --token-file: give one, not both");
  }
  if (std::optional<std::string> path = f.Get("token-file"); path && !token_given) {
    Result<std::string> token = ReadTokenFile(*path, f.Origin("token-file"));
    if (!token.ok()) return token.status();
    c.token = *token;
  }
  c.tls = f.Has("tls");
  c.tls_root_ca_file = f.Get("tls-ca").value_or("");
  c.tls_client_cert_file = f.Get("tls-cert").value_or("");
  c.tls_client_key_file = f.Get("tls-key").value_or("");
  c.tls_server_name = f.Get("tls-server-name").value_or("");
  if (c.tls_client_cert_file.empty() != c.tls_client_key_file.empty()) {
    return InvalidArgument("--tls-cert and --tls-key: give both or neither");
  }
  return c;
}

}  // namespace clawplan::flags
