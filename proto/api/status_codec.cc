#include "api/status_codec.h"

#include <cctype>
#include <chrono>

#include "google/rpc/error_details.pb.h"

namespace clawplan::api {
namespace {

grpc::StatusCode WireCode(const Status& status) {
  switch (status.code()) {
    case StatusCode::kOk:
      return grpc::StatusCode::OK;
    case StatusCode::kCancelled:
      return grpc::StatusCode::CANCELLED;
    case StatusCode::kInvalidArgument:
      return grpc::StatusCode::INVALID_ARGUMENT;
    case StatusCode::kNotFound:
      return grpc::StatusCode::NOT_FOUND;
    case StatusCode::kOutOfRange:
      return grpc::StatusCode::OUT_OF_RANGE;
    case StatusCode::kResourceExhausted:
      return status.retry_after() ? grpc::StatusCode::RESOURCE_EXHAUSTED
                                  : grpc::StatusCode::FAILED_PRECONDITION;
    case StatusCode::kDeadlineExceeded:
      return grpc::StatusCode::DEADLINE_EXCEEDED;
    case StatusCode::kInternal:
      return grpc::StatusCode::INTERNAL;
    case StatusCode::kUnavailable:
      return grpc::StatusCode::UNAVAILABLE;
    case StatusCode::kDataLoss:
      return grpc::StatusCode::DATA_LOSS;
    case StatusCode::kUnauthenticated:
      return grpc::StatusCode::UNAUTHENTICATED;
    case StatusCode::kPermissionDenied:
      return grpc::StatusCode::PERMISSION_DENIED;
    case StatusCode::kUnimplemented:
      return grpc::StatusCode::UNIMPLEMENTED;
  }
  return grpc::StatusCode::UNKNOWN;
}

StatusCode CoreCode(int wire) {
  switch (static_cast<grpc::StatusCode>(wire)) {
    case grpc::StatusCode::OK:
      return StatusCode::kOk;
    case grpc::StatusCode::CANCELLED:
      return StatusCode::kCancelled;
    case grpc::StatusCode::INVALID_ARGUMENT:
      return StatusCode::kInvalidArgument;
    case grpc::StatusCode::NOT_FOUND:
      return StatusCode::kNotFound;
    case grpc::StatusCode::OUT_OF_RANGE:
      return StatusCode::kOutOfRange;
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
    case grpc::StatusCode::FAILED_PRECONDITION:  // a limit of the server
      return StatusCode::kResourceExhausted;
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      return StatusCode::kDeadlineExceeded;
    case grpc::StatusCode::UNAVAILABLE:
      return StatusCode::kUnavailable;
    case grpc::StatusCode::DATA_LOSS:
      return StatusCode::kDataLoss;
    case grpc::StatusCode::UNAUTHENTICATED:
      return StatusCode::kUnauthenticated;
    case grpc::StatusCode::PERMISSION_DENIED:
      return StatusCode::kPermissionDenied;
    case grpc::StatusCode::UNIMPLEMENTED:
      return StatusCode::kUnimplemented;
    default:
      return StatusCode::kInternal;
  }
}

bool IsIdentifierStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool IsIdentifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Longest valid path from `type` along the steps of `message`.
std::string PathIn(const std::string& message, const google::protobuf::Descriptor* type) {
  std::string path, valid;
  std::size_t at = 0;
  while (type != nullptr && at < message.size() && IsIdentifierStart(message[at])) {
    std::size_t end = at;
    while (end < message.size() && IsIdentifierChar(message[end])) ++end;
    const google::protobuf::FieldDescriptor* field =
        type->FindFieldByName(message.substr(at, end - at));
    if (field == nullptr) break;
    std::string step = message.substr(at, end - at);
    if (end < message.size() && message[end] == '[') {
      std::size_t close = end + 1;
      while (close < message.size() && std::isdigit(static_cast<unsigned char>(message[close]))) {
        ++close;
      }
      if (!field->is_repeated() || close == end + 1 || close >= message.size() ||
          message[close] != ']') {
        break;
      }
      step += message.substr(end, close + 1 - end);
      end = close + 1;
      // A fine patch's name: " ('name')", skipped.
      if (message.compare(end, 3, " ('") == 0) {
        const std::size_t quote = message.find("')", end + 3);
        if (quote == std::string::npos) break;
        end = quote + 2;
      }
    }
    path += (path.empty() ? "" : ".") + step;
    // A step ends at the end, a space, a colon or the next step's dot; else
    // it is a word that merely starts like a field ("cloud-like").
    const bool at_end =
        end >= message.size() || message[end] == ' ' || message[end] == ':' || message[end] == '.';
    if (!at_end) break;
    valid = path;
    if (end >= message.size() || message[end] != '.') break;
    type = field->message_type();
    at = end + 1;
  }
  return valid;
}

google::rpc::Status RpcStatus(const Status& status, grpc::StatusCode code,
                              const RequestTypes& request) {
  google::rpc::Status out;
  out.set_code(static_cast<int>(code));
  out.set_message(status.message());
  if (code == grpc::StatusCode::INVALID_ARGUMENT || code == grpc::StatusCode::FAILED_PRECONDITION) {
    const std::string field = FieldNamedBy(status.message(), request);
    if (!field.empty()) {
      google::rpc::BadRequest bad;
      google::rpc::BadRequest::FieldViolation* v = bad.add_field_violations();
      v->set_field(field);
      v->set_description(status.message());
      (void)out.add_details()->PackFrom(bad);  // type.googleapis.com/google.rpc.BadRequest
    }
  }
  if (status.retry_after()) {
    google::rpc::RetryInfo retry;
    const auto ms = status.retry_after()->count();
    retry.mutable_retry_delay()->set_seconds(ms / 1000);
    retry.mutable_retry_delay()->set_nanos(static_cast<int>(ms % 1000) * 1'000'000);
    (void)out.add_details()->PackFrom(retry);
  }
  return out;
}

}  // namespace

std::string FieldNamedBy(const std::string& message, const RequestTypes& request) {
  for (const google::protobuf::Descriptor* type : request) {
    std::string path = PathIn(message, type);
    if (!path.empty()) return path;
  }
  return "";
}

google::rpc::Status ToRpcStatus(const Status& status, const RequestTypes& request) {
  if (status.ok()) return google::rpc::Status();
  return RpcStatus(status, WireCode(status), request);
}

grpc::Status ToGrpcStatus(const Status& status, const RequestTypes& request) {
  if (status.ok()) return grpc::Status::OK;
  const grpc::StatusCode code = WireCode(status);
  const google::rpc::Status details = RpcStatus(status, code, request);
  return grpc::Status(code, status.message(), details.SerializeAsString());
}

Status FromRpcStatus(const google::rpc::Status& status) {
  const StatusCode code = CoreCode(status.code());
  if (code == StatusCode::kOk) return Status::Ok();
  Status out(code, status.message());
  for (const google::protobuf::Any& any : status.details()) {
    google::rpc::RetryInfo retry;
    if (any.Is<google::rpc::RetryInfo>() && any.UnpackTo(&retry)) {
      const auto& d = retry.retry_delay();
      if (d.seconds() >= 0 && d.nanos() >= 0 && d.seconds() < 86'400) {
        out = out.WithRetryAfter(
            std::chrono::milliseconds(d.seconds() * 1000 + d.nanos() / 1'000'000));
      }
    }
  }
  return out;
}

Status FromGrpcStatus(const grpc::Status& status) {
  if (status.ok()) return Status::Ok();
  google::rpc::Status details;
  if (!status.error_details().empty() && details.ParseFromString(status.error_details()) &&
      details.code() == static_cast<int>(status.error_code())) {
    details.set_message(status.error_message());
    return FromRpcStatus(details);
  }
  return Status(CoreCode(static_cast<int>(status.error_code())), status.error_message());
}

}  // namespace clawplan::api
