// The listening port's credentials: plaintext, TLS or mutual TLS.
#pragma once

#include <memory>

#include <grpcpp/security/server_credentials.h>

#include "clawplan/status.h"
#include "server/server_config.h"

namespace clawplan::service {

// Insecure credentials without config.tls_cert; otherwise TLS with the PEM
// certificate chain and key of --tls-cert / --tls-key and, with
// --tls-client-ca, client certificates required and verified against that
// CA. NOT_FOUND naming the flag and file if one cannot be read,
// INVALID_ARGUMENT if one is empty or holds no PEM block. (Whether gRPC
// accepts the material is only known when the server starts.)
Result<std::shared_ptr<grpc::ServerCredentials>> MakeServerCredentials(const ServerConfig& config);

}  // namespace clawplan::service
