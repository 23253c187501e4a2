// PlainChannel, TlsChannel, Stub and SetTimeout: the client side of the
// grasp_server tests, channels to a ServerProcess without message size
// limits and GraspPlanner stubs on them.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>

#include "grasp/v1/grasp.grpc.pb.h"

namespace clawplan::test_support {

// A plaintext channel to `address` without message size limits.
std::shared_ptr<grpc::Channel> PlainChannel(const std::string& address);

// A TLS channel trusting `ca_pem`; with `cert_pem`/`key_pem` it presents
// that client certificate.
std::shared_ptr<grpc::Channel> TlsChannel(const std::string& address, const std::string& ca_pem,
                                          const std::string& cert_pem = "",
                                          const std::string& key_pem = "");

std::unique_ptr<grasp::v1::GraspPlanner::Stub> Stub(const std::shared_ptr<grpc::Channel>& c);

// Sets a deadline `timeout` from now on `context`.
void SetTimeout(grpc::ClientContext& context, std::chrono::milliseconds timeout);

}  // namespace clawplan::test_support
