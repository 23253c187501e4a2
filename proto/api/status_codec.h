// The single mapping between the core's Status codes and gRPC's.
#pragma once

#include <grpcpp/support/status.h>

#include "clawplan/status.h"

namespace clawplan::api {

grpc::Status ToGrpcStatus(const Status& status);
Status FromGrpcStatus(const grpc::Status& status);

}  // namespace clawplan::api
