#include "server/token_auth.h"

#include <cctype>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

namespace clawplan::service {
namespace {

constexpr char kBearer[] = "Bearer ";

// Equal strings, in a time that depends only on the lengths.
bool ConstantTimeEquals(std::string_view a, std::string_view b) {
  const std::size_t n = a.size() > b.size() ? a.size() : b.size();
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff |= static_cast<unsigned char>(x ^ y);
  }
  return diff == 0;
}

}  // namespace

grpc::Status TokenAuth::Check(const grpc::ServerContext& context) const {
  if (!required()) return grpc::Status::OK;
  const auto& metadata = context.client_metadata();
  const auto it = metadata.find("authorization");
  if (it == metadata.end()) {
    return grpc::Status(grpc::StatusCode::UNAUTHENTICATED,
                        "missing authorization metadata (expected 'authorization: Bearer "
                        "<token>')");
  }
  const std::string_view value(it->second.data(), it->second.size());
  const std::size_t prefix = std::strlen(kBearer);
  // The scheme name is case-insensitive (RFC 7235); the token is not.
  auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  bool bearer = value.size() >= prefix;
  for (std::size_t i = 0; bearer && i < prefix; ++i) bearer = lower(value[i]) == lower(kBearer[i]);
  if (!bearer) {
    return grpc::Status(grpc::StatusCode::UNAUTHENTICATED,
                        "authorization metadata is not a Bearer token");
  }
  if (!ConstantTimeEquals(value.substr(prefix), token_)) {
    return grpc::Status(grpc::StatusCode::UNAUTHENTICATED, "wrong token");
  }
  return grpc::Status::OK;
}

}  // namespace clawplan::service
