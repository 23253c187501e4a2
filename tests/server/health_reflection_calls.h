// HealthCheck and ReflectionListServices: calls to grasp_server's
// grpc.health.v1 and grpc.reflection services through a generic stub. Their
// .proto files are not installed by Debian's gRPC, so the few bytes of each
// message are written and read by hand.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <grpcpp/grpcpp.h>

namespace clawplan::test_support {

// grpc.health.v1.Health/Check for `service` ("" = the whole server): the
// ServingStatus number (1 SERVING, 2 NOT_SERVING) or nullopt when the call
// failed (`status` receives why).
std::optional<int> HealthCheck(const std::shared_ptr<grpc::Channel>& channel,
                               const std::string& service = "", grpc::Status* status = nullptr);

// grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo with one
// list_services request: the raw bytes of the answer ("" on failure), in
// which the service names appear verbatim.
std::string ReflectionListServices(const std::shared_ptr<grpc::Channel>& channel);

}  // namespace clawplan::test_support
