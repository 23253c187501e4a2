#include "server/server_credentials.h"

#include <fstream>
#include <sstream>
#include <string>

namespace clawplan::service {
namespace {

Result<std::string> ReadPem(const std::string& flag, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return NotFound(flag + " " + path + ": cannot be read");
  std::stringstream s;
  s << in.rdbuf();
  std::string pem = s.str();
  if (pem.find("-----BEGIN ") == std::string::npos) {
    return InvalidArgument(flag + " " + path + ": no PEM block (-----BEGIN ...)");
  }
  return pem;
}

}  // namespace

Result<std::shared_ptr<grpc::ServerCredentials>> MakeServerCredentials(const ServerConfig& config) {
  if (!config.tls()) return grpc::InsecureServerCredentials();
  Result<std::string> cert = ReadPem("--tls-cert", config.tls_cert);
  if (!cert.ok()) return cert.status();
  Result<std::string> key = ReadPem("--tls-key", config.tls_key);
  if (!key.ok()) return key.status();

  const bool mutual = !config.tls_client_ca.empty();
  grpc::SslServerCredentialsOptions options(
      mutual ? GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY
             : GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE);
  if (mutual) {
    Result<std::string> ca = ReadPem("--tls-client-ca", config.tls_client_ca);
    if (!ca.ok()) return ca.status();
    options.pem_root_certs = std::move(ca).value();
  }
  options.pem_key_cert_pairs.push_back({std::move(key).value(), std::move(cert).value()});
  return grpc::SslServerCredentials(options);
}

}  // namespace clawplan::service
