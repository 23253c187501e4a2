// TokenAuth: the bearer-token check of every GraspPlanner call.
//
// With a token configured, each call of Analyze, StreamAnalyze and
// GetServerInfo must carry the metadata "authorization: Bearer <token>"
// (the scheme name in any case, the token exactly);
// otherwise the handler answers UNAUTHENTICATED before doing any work. The
// check is made in the handlers (not by an AuthMetadataProcessor) because
// it must also work on plaintext channels, where gRPC runs no auth
// processors.
//
// Exempt, on purpose: the health service (grpc.health.v1.Health: load
// balancers and orchestrators probe it without credentials, and it tells
// nothing but SERVING / NOT_SERVING) and server reflection (it only lists
// the public schema of proto/). Over plaintext the token travels in the
// clear: combine it with --tls-cert outside loopback.
#pragma once

#include <string>

#include <grpcpp/server_context.h>
#include <grpcpp/support/status.h>

#include "clawplan/status.h"

namespace clawplan::service {

class TokenAuth {
 public:
  // No token: every call passes.
  TokenAuth() = default;
  // Precondition: !token.empty().
  explicit TokenAuth(std::string token) : token_(std::move(token)) {}

  bool required() const { return !token_.empty(); }

  // OK, or UNAUTHENTICATED: "missing authorization metadata (expected
  // 'authorization: Bearer <token>')", "authorization metadata is not a
  // Bearer token", "wrong token". The comparison takes the same time
  // wherever the tokens differ.
  grpc::Status Check(const grpc::ServerContext& context) const;

 private:
  std::string token_;
};

}  // namespace clawplan::service
