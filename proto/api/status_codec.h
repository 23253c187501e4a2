// The single mapping between the core's Status and gRPC's status.
//
// Besides the code and the message, the wire status carries a
// google.rpc.Status (google/rpc/status.proto) in gRPC's
// "grpc-status-details-bin" trailer, with machine-readable details that say
// whether the same call may succeed later:
//
//   core                          wire                  details
//   kInvalidArgument              INVALID_ARGUMENT      BadRequest
//   kResourceExhausted            FAILED_PRECONDITION   BadRequest
//   kResourceExhausted + retry    RESOURCE_EXHAUSTED    RetryInfo
//   kUnavailable + retry          UNAVAILABLE           RetryInfo
//   every other code              its namesake          none
//
// FAILED_PRECONDITION is a request beyond one of the server's limits
// (max_points, the resample grid, the pose count): permanent for that
// request on that server, so never retried. RESOURCE_EXHAUSTED means only
// "busy now" (retry_after set: RetryInfo); a RESOURCE_EXHAUSTED without
// RetryInfo is gRPC's own (a message over the receive limit) and permanent
// too. BadRequest holds one field violation: the request field the message
// starts with (FieldNamedBy), when the request's message types know it.
#pragma once

#include <string>
#include <vector>

#include <google/protobuf/descriptor.h>
#include <grpcpp/support/status.h>

#include "clawplan/status.h"
#include "google/rpc/status.pb.h"

namespace clawplan::api {

// The request message types a status's field may be named in, first match
// wins (e.g. {PatchChunk, AnalyzeRequest} for a stream's patch). Empty: no
// BadRequest.
using RequestTypes = std::vector<const google::protobuf::Descriptor*>;

grpc::Status ToGrpcStatus(const Status& status, const RequestTypes& request = {});
// The same status as a message (PatchResult.status); code 0 when ok.
google::rpc::Status ToRpcStatus(const Status& status, const RequestTypes& request = {});

// The core status of a wire status; retry_after() from its RetryInfo (the
// details of a server that sends none are ignored).
Status FromGrpcStatus(const grpc::Status& status);
Status FromRpcStatus(const google::rpc::Status& status);

// The path of the request field `message` starts with, e.g.
// "discriminator.hook_radius_m" for "discriminator.hook_radius_m must be
// ...", "analysis.fine_patches[1]" for "analysis.fine_patches[1] ('b'):
// ..." (a patch's quoted name is not part of the path): the longest
// leading path whose every step is a field of one of `request`'s types
// (an index only on a repeated field). Empty when the message names none.
std::string FieldNamedBy(const std::string& message, const RequestTypes& request);

}  // namespace clawplan::api
