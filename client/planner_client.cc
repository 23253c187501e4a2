#include "clawplan/client/planner_client.h"

#include <cerrno>
#include <climits>
#include <cstring>
#include <fstream>
#include <future>
#include <random>
#include <sstream>
#include <thread>

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/wire_format_lite.h>
#include <grpcpp/channel.h>
#include <grpcpp/create_channel.h>
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/security/credentials.h>
#include <grpcpp/support/byte_buffer.h>
#include <grpcpp/support/channel_arguments.h>

#include "api/status_codec.h"
#include "clawplan/client/analyze_stream.h"
#include "clawplan/client/retry_policy.h"

namespace clawplan::client {
namespace {

constexpr char kPushbackKey[] = "grpc-retry-pushback-ms";
constexpr char kHealthCheckMethod[] = "/grpc.health.v1.Health/Check";

// Reads a whole PEM file; errors name it.
Result<std::string> ReadPemFile(const std::string& what, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    if (err == ENOENT) return NotFound(what + " " + path + ": no such file");
    return Status(StatusCode::kUnavailable,
                  what + " " + path + ": cannot read (" + std::strerror(err) + ")");
  }
  std::stringstream s;
  s << in.rdbuf();
  if (s.str().empty()) return InvalidArgument(what + " " + path + ": empty file");
  return s.str();
}

Result<std::shared_ptr<grpc::ChannelCredentials>> MakeCredentials(const ClientOptions& o) {
  const bool tls = o.tls || !o.tls_root_ca_file.empty() || !o.tls_client_cert_file.empty();
  if (!tls) return grpc::InsecureChannelCredentials();
  grpc::SslCredentialsOptions ssl;
  if (!o.tls_root_ca_file.empty()) {
    Result<std::string> ca = ReadPemFile("TLS root CA file", o.tls_root_ca_file);
    if (!ca.ok()) return ca.status();
    ssl.pem_root_certs = std::move(ca).value();
  }
  if (!o.tls_client_cert_file.empty()) {
    Result<std::string> cert = ReadPemFile("TLS client certificate", o.tls_client_cert_file);
    if (!cert.ok()) return cert.status();
    Result<std::string> key = ReadPemFile("TLS client key", o.tls_client_key_file);
    if (!key.ok()) return key.status();
    ssl.pem_cert_chain = std::move(cert).value();
    ssl.pem_private_key = std::move(key).value();
  }
  return grpc::SslCredentials(ssl);
}

int ClampToInt(std::int64_t v) {
  return static_cast<int>(std::min<std::int64_t>(std::max<std::int64_t>(v, 0), INT_MAX));
}

// Per-thread generator for the jitter, seeded once per thread.
double UnitRandom() {
  thread_local std::mt19937_64 rng(std::random_device{}() ^
                                   std::hash<std::thread::id>{}(std::this_thread::get_id()));
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

// grpc.health.v1.HealthCheckResponse: field 1 "status", an enum
// (0 UNKNOWN, 1 SERVING, 2 NOT_SERVING, 3 SERVICE_UNKNOWN). Parsed by hand
// so that the client needs no generated code of the health proto (and
// cannot clash with a server or tool that compiles it).
Result<int> ParseHealthStatus(const grpc::ByteBuffer& buffer) {
  std::vector<grpc::Slice> slices;
  std::string bytes;
  if (buffer.Valid() && buffer.Dump(&slices).ok()) {
    for (const grpc::Slice& s : slices) {
      bytes.append(reinterpret_cast<const char*>(s.begin()), s.size());
    }
  }
  google::protobuf::io::CodedInputStream in(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                            static_cast<int>(bytes.size()));
  int status = 0;
  while (std::uint32_t tag = in.ReadTag()) {
    if (tag == ((1u << 3) | 0u)) {  // field 1, varint
      std::uint32_t v = 0;
      if (!in.ReadVarint32(&v)) break;
      status = static_cast<int>(v);
    } else if (!google::protobuf::internal::WireFormatLite::SkipField(&in, tag)) {
      return Internal("health check: malformed response");
    }
  }
  return status;
}

}  // namespace

Result<std::unique_ptr<PlannerClient>> PlannerClient::Connect(const ClientOptions& options) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateClientOptions(options));
  Result<std::shared_ptr<grpc::ChannelCredentials>> creds = MakeCredentials(options);
  if (!creds.ok()) return creds.status();

  grpc::ChannelArguments args;
  const int max_bytes = ClampToInt(static_cast<std::int64_t>(options.max_message_bytes));
  args.SetMaxReceiveMessageSize(max_bytes);
  args.SetMaxSendMessageSize(max_bytes);
  // Reconnect as fast as we retry: gRPC's own reconnect backoff (1 s, up to
  // 120 s) would otherwise fail our retries fast while it waits.
  args.SetInt(GRPC_ARG_INITIAL_RECONNECT_BACKOFF_MS,
              ClampToInt(std::max<std::int64_t>(options.initial_backoff.count(), 10)));
  args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS,
              ClampToInt(std::max<std::int64_t>(options.max_backoff.count(), 10)));
  if (!options.tls_server_name.empty()) args.SetSslTargetNameOverride(options.tls_server_name);
  args.SetString(GRPC_ARG_PRIMARY_USER_AGENT_STRING, "clawplan-client");
  if (!options.load_balancing.empty()) args.SetLoadBalancingPolicyName(options.load_balancing);
  if (options.keepalive_time.count() > 0) {
    args.SetInt(GRPC_ARG_KEEPALIVE_TIME_MS, ClampToInt(options.keepalive_time.count()));
    args.SetInt(GRPC_ARG_KEEPALIVE_TIMEOUT_MS,
                ClampToInt(std::max<std::int64_t>(options.keepalive_timeout.count(), 1)));
    // Pings while calls are open only (an idle channel has nothing to lose),
    // and however long the call has sent no data (a stream waiting for the
    // robot's next scan).
    args.SetInt(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 0);
    args.SetInt(GRPC_ARG_HTTP2_MAX_PINGS_WITHOUT_DATA, 0);
  }

  std::shared_ptr<grpc::Channel> channel =
      grpc::CreateCustomChannel(options.address, creds.value(), args);
  if (!channel)
    return Status(StatusCode::kUnavailable, "cannot create a channel to " + options.address);
  return std::unique_ptr<PlannerClient>(new PlannerClient(options, std::move(channel)));
}

PlannerClient::PlannerClient(ClientOptions options, std::shared_ptr<grpc::Channel> channel)
    : options_(std::move(options)),
      channel_(std::move(channel)),
      stub_(grasp::v1::GraspPlanner::NewStub(channel_)) {}

PlannerClient::~PlannerClient() = default;

void PlannerClient::PrepareContext(grpc::ClientContext& context) const {
  if (!options_.token.empty()) context.AddMetadata("authorization", "Bearer " + options_.token);
}

Status PlannerClient::CallWithRetries(
    const std::function<grpc::Status(grpc::ClientContext&)>& attempt_rpc) {
  using Clock = std::chrono::steady_clock;
  calls_.fetch_add(1, std::memory_order_relaxed);
  const bool has_deadline = options_.deadline.count() > 0;
  const Clock::time_point deadline = Clock::now() + options_.deadline;
  for (int attempt = 1;; ++attempt) {
    grpc::ClientContext context;
    PrepareContext(context);
    if (has_deadline) {
      // gRPC takes system_clock deadlines; the budget is kept on the steady
      // clock so that a clock change cannot stretch it.
      context.set_deadline(std::chrono::system_clock::now() + (deadline - Clock::now()));
    }
    attempts_.fetch_add(1, std::memory_order_relaxed);
    const grpc::Status grpc_status = attempt_rpc(context);
    if (grpc_status.ok()) return Status::Ok();
    Status status = api::FromGrpcStatus(grpc_status);
    if (!IsRetryable(status) || attempt >= options_.max_attempts) return status;

    // The server's advice (RetryInfo; the pushback trailer below wins) when
    // it gave one, else our own backoff.
    std::chrono::milliseconds delay =
        status.retry_after().value_or(BackoffDelay(attempt, options_, UnitRandom()));
    const auto& trailers = context.GetServerTrailingMetadata();
    if (auto it = trailers.find(kPushbackKey); it != trailers.end()) {
      const std::string text(it->second.data(), it->second.size());
      char* end = nullptr;
      const long long ms = std::strtoll(text.c_str(), &end, 10);
      if (end != text.c_str()) {
        if (ms < 0) return status;  // the server says: do not retry
        delay = std::chrono::milliseconds(ms);
      }
    }
    if (has_deadline && Clock::now() + delay >= deadline) return status;
    (status.code() == StatusCode::kUnavailable ? retries_unavailable_ : retries_resource_exhausted_)
        .fetch_add(1, std::memory_order_relaxed);
    std::this_thread::sleep_for(delay);
  }
}

Result<grasp::v1::AnalyzeResponse> PlannerClient::Analyze(const grasp::v1::AnalyzeRequest& request,
                                                          CallInfo* info) {
  // gRPC would refuse it with RESOURCE_EXHAUSTED, which we would retry in vain.
  const std::size_t bytes = request.ByteSizeLong();
  if (bytes > options_.max_message_bytes) {
    return ResourceExhausted("request of " + std::to_string(bytes) +
                             " bytes is larger than max_message_bytes " +
                             std::to_string(options_.max_message_bytes) +
                             " (raise it, or send the patch in chunks with AnalyzeStream)");
  }
  grasp::v1::AnalyzeResponse response;
  CallInfo scratch;
  CallInfo& call = info != nullptr ? *info : scratch;
  call = CallInfo{};
  Status status = CallWithRetries([&](grpc::ClientContext& context) {
    response.Clear();
    grpc::Status s = stub_->Analyze(&context, request, &response);
    ++call.attempts;
    call.peer = context.peer();
    return s;
  });
  if (!status.ok()) return status;
  return response;
}

Result<grasp::v1::PlanGraspResponse> PlannerClient::PlanGrasp(
    const grasp::v1::PlanGraspRequest& request) {
  const std::size_t bytes = request.ByteSizeLong();
  if (bytes > options_.max_message_bytes) {
    return ResourceExhausted("request of " + std::to_string(bytes) +
                             " bytes is larger than max_message_bytes " +
                             std::to_string(options_.max_message_bytes) +
                             " (raise it, or send the patch in chunks with AnalyzeStream and "
                             "AnalyzeRequest.plan)");
  }
  grasp::v1::PlanGraspResponse response;
  Status status = CallWithRetries([&](grpc::ClientContext& context) {
    response.Clear();
    return stub_->PlanGrasp(&context, request, &response);
  });
  if (!status.ok()) return status;
  return response;
}

Result<grasp::v1::ServerInfo> PlannerClient::GetServerInfo() {
  grasp::v1::ServerInfo info;
  Status status = CallWithRetries([&](grpc::ClientContext& context) {
    info.Clear();
    return stub_->GetServerInfo(&context, grasp::v1::GetServerInfoRequest(), &info);
  });
  if (!status.ok()) return status;
  return info;
}

Result<bool> PlannerClient::CheckHealth() {
  grpc::GenericStub generic(channel_);
  grpc::ByteBuffer response;
  grpc::StatusCode last_code = grpc::StatusCode::OK;
  Status status = CallWithRetries([&](grpc::ClientContext& context) {
    // HealthCheckRequest{service: ""} serialises to zero bytes.
    grpc::Slice empty("");
    grpc::ByteBuffer request(&empty, 1);
    response.Clear();
    std::promise<grpc::Status> done;
    generic.UnaryCall(&context, kHealthCheckMethod, grpc::StubOptions(), &request, &response,
                      [&done](grpc::Status s) { done.set_value(std::move(s)); });
    grpc::Status s = done.get_future().get();
    last_code = s.error_code();
    return s;
  });
  if (last_code == grpc::StatusCode::UNIMPLEMENTED) {
    // No health service on this server: it is serving if it answers.
    Result<grasp::v1::ServerInfo> info = GetServerInfo();
    if (!info.ok()) return info.status();
    return true;
  }
  if (!status.ok()) return status;
  Result<int> serving = ParseHealthStatus(response);
  if (!serving.ok()) return serving.status();
  return *serving == 1;
}

Result<std::unique_ptr<AnalyzeStream>> PlannerClient::OpenStream(
    const StreamOptions& stream_options, std::function<void(grasp::v1::PatchResult)> on_result) {
  if (stream_options.chunk_points < 1) return InvalidArgument("chunk_points must be >= 1");
  if (stream_options.deadline.count() < 0) return InvalidArgument("stream deadline must be >= 0");
  return std::unique_ptr<AnalyzeStream>(
      new AnalyzeStream(this, stream_options, std::move(on_result)));
}

ClientStats PlannerClient::stats() const {
  ClientStats s;
  s.calls = calls_.load();
  s.attempts = attempts_.load();
  s.retries_unavailable = retries_unavailable_.load();
  s.retries_resource_exhausted = retries_resource_exhausted_.load();
  return s;
}

}  // namespace clawplan::client
