// Status and Result<T>: errors as values inside the geometry core.
//
// The core never throws for bad input and never aborts; every function that
// can fail on user data returns a Status or a Result<T>. The service maps
// StatusCode once, at its edge, to a gRPC status code (the codes below are
// named after their gRPC counterparts on purpose); the CLI maps them to exit
// codes. Messages name the problem: the file, the field, the point index.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace clawplan {

enum class StatusCode {
  kOk = 0,
  kCancelled,          // the caller's cancel hook asked to stop
  kInvalidArgument,    // bad parameter or malformed input data
  kNotFound,           // a file that does not exist
  kOutOfRange,         // a value or a size outside what is supported
  kResourceExhausted,  // a limit (points, memory) would be exceeded; with retry_after():
                       // a server that is busy now
  kDeadlineExceeded,   // the caller's deadline passed during the work
  kInternal,           // a broken invariant: a bug, never a user error
  kUnavailable,
  kDataLoss,          // a truncated or corrupt file
  kUnauthenticated,   // a service call without valid credentials
  kPermissionDenied,  // credentials valid but not allowed
  kUnimplemented,     // the peer does not offer that call
};

// Short upper-case name of a code, e.g. "INVALID_ARGUMENT".
const char* StatusCodeName(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;  // OK
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status Ok() { return Status(); }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

  // A transient error (a server busy or shutting down) says how long to
  // wait before the same call may succeed; every other error, which would
  // fail again unchanged, has none. The service sends it as RetryInfo and
  // grpc-retry-pushback-ms; the client library retries only such errors
  // and UNAVAILABLE (client_options.h).
  const std::optional<std::chrono::milliseconds>& retry_after() const { return retry_after_; }
  Status WithRetryAfter(std::chrono::milliseconds delay) const {
    Status s = *this;
    s.retry_after_ = delay;
    return s;
  }

  // "INVALID_ARGUMENT: hook radius must be > 0 (got -1)"; "OK" when ok().
  std::string ToString() const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
  std::optional<std::chrono::milliseconds> retry_after_;
};

inline Status InvalidArgument(std::string m) {
  return Status(StatusCode::kInvalidArgument, std::move(m));
}
inline Status DataLoss(std::string m) { return Status(StatusCode::kDataLoss, std::move(m)); }
inline Status NotFound(std::string m) { return Status(StatusCode::kNotFound, std::move(m)); }
inline Status OutOfRange(std::string m) { return Status(StatusCode::kOutOfRange, std::move(m)); }
inline Status ResourceExhausted(std::string m) {
  return Status(StatusCode::kResourceExhausted, std::move(m));
}
inline Status Cancelled(std::string m) { return Status(StatusCode::kCancelled, std::move(m)); }
inline Status Internal(std::string m) { return Status(StatusCode::kInternal, std::move(m)); }

// A field whose value breaks its rule, as every validator of the core and of
// the wire codecs reports it: INVALID_ARGUMENT "FIELD must be RULE (got GOT)",
// e.g. "stroke_m must be finite and > 0 (got -1)". FIELD carries the prefix
// that names the field's owner ("PosePlannerOptions.top_k"). This overload
// takes GOT as text (e.g. NumberTextDigits(v, 17), number_text.h) ...
Status FieldOutOfRange(const std::string& field, const std::string& rule, const std::string& got);
// ... and this one writes it as NumberText(got).
Status FieldOutOfRange(const std::string& field, const std::string& rule, double got);

// A value or the Status explaining why there is none. Constructing a Result
// from an OK Status is a bug and yields an kInternal error instead.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}         // NOLINT: implicit by design
  Result(Status status) : status_(std::move(status)) {  // NOLINT
    if (status_.ok()) {
      status_ = Internal("Result constructed from an OK status without value");
    }
  }

  bool ok() const { return value_.has_value(); }
  const Status& status() const { return status_; }

  // Precondition: ok().
  T& value() & { return *value_; }
  const T& value() const& { return *value_; }
  T&& value() && { return std::move(*value_); }
  T* operator->() { return &*value_; }
  const T* operator->() const { return &*value_; }
  T& operator*() & { return *value_; }
  const T& operator*() const& { return *value_; }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace clawplan

// Returns early from the enclosing function when `expr` is not OK.
#define CLAWPLAN_RETURN_IF_ERROR(expr) \
  do {                                 \
    ::clawplan::Status _st = (expr);   \
    if (!_st.ok()) return _st;         \
  } while (0)
