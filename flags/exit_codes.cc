#include "flags/exit_codes.h"

namespace clawplan::flags {

int ExitCodeFor(const Status& status, bool input_error) {
  switch (status.code()) {
    case StatusCode::kOk:
      return kExitOk;
    case StatusCode::kInvalidArgument:
      return input_error ? kExitBadInput : kExitUsage;
    case StatusCode::kNotFound:
    case StatusCode::kDataLoss:
      return kExitBadInput;
    case StatusCode::kOutOfRange:
      return kExitUsage;
    case StatusCode::kResourceExhausted:
      // With retry advice it is a server that stayed busy, not a limit.
      return status.retry_after() ? kExitUnavailable : kExitLimit;
    case StatusCode::kCancelled:
    case StatusCode::kDeadlineExceeded:
      return kExitInterrupted;
    case StatusCode::kUnavailable:
      return kExitUnavailable;
    case StatusCode::kInternal:
      return kExitInternal;
    case StatusCode::kUnauthenticated:
    case StatusCode::kPermissionDenied:
      return kExitNotAuthorised;
    case StatusCode::kUnimplemented:
      return kExitUnavailable;
  }
  return kExitInternal;
}

}  // namespace clawplan::flags
