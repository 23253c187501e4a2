// PlannerClient: the C++ client of a grasp_server (grasp.v1.GraspPlanner).
//
//   clawplan::client::ClientOptions options;
//   options.address = "127.0.0.1:50051";
//   options.deadline = std::chrono::seconds(10);
//   auto client = clawplan::client::PlannerClient::Connect(options);
//   if (!client.ok()) ...                        // bad options (files, address)
//   grasp::v1::AnalyzeRequest request =
//       clawplan::api::EncodeAnalyzeRequest(patch, analysis_options, detail);
//   clawplan::Result<grasp::v1::AnalyzeResponse> r = (*client)->Analyze(request);
//   if (!r.ok()) std::cerr << r.status().ToString();  // the server's message
//
//   grasp::v1::PlanGraspRequest plan;            // claw poses too
//   *plan.mutable_analysis() = request;
//   *plan.mutable_claw() = clawplan::api::EncodeClawModel(claw);
//   *plan.mutable_search() = clawplan::api::EncodePoseSearch(planner_options);
//   auto p = (*client)->PlanGrasp(plan);         // p->poses(), p->no_pose_reason()
//
// Errors are the core's Status (api::FromGrpcStatus): the code maps one to
// one from gRPC's and the message is the server's (or gRPC's, for transport
// failures) unchanged. Retries and the deadline: see client_options.h.
//
// Thread safety: a PlannerClient is safe to use from several threads at once
// (one channel, calls multiplexed on it). Open one stream per thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "clawplan/client/client_options.h"
#include "clawplan/status.h"
#include "grasp/v1/grasp.grpc.pb.h"
#include "grasp/v1/grasp.pb.h"

namespace grpc {
class Channel;
class ClientContext;
class Status;
}  // namespace grpc

namespace clawplan::client {

class AnalyzeStream;
struct StreamOptions;

// Counters over the life of a client (all calls, all threads).
struct ClientStats {
  std::uint64_t calls = 0;     // unary calls made
  std::uint64_t attempts = 0;  // attempts made (calls + retries)
  std::uint64_t retries_unavailable = 0;
  std::uint64_t retries_resource_exhausted = 0;
};

// What one unary call did, for callers that spread work over servers.
struct CallInfo {
  int attempts = 0;  // 1 + retries
  std::string peer;  // the server of the last attempt, as gRPC names it
                     // ("ipv4:127.0.0.1:50051"); empty if never connected
};

class PlannerClient {
 public:
  // Validates `options` and creates the channel. Does not wait for the
  // server: the first call connects (and retries while it is UNAVAILABLE).
  // Errors: INVALID_ARGUMENT for an empty address or out-of-range numbers
  // (naming the field), NOT_FOUND / UNAVAILABLE for a TLS file that does
  // not exist / cannot be read (naming the file).
  static Result<std::unique_ptr<PlannerClient>> Connect(const ClientOptions& options);

  ~PlannerClient();
  PlannerClient(const PlannerClient&) = delete;
  PlannerClient& operator=(const PlannerClient&) = delete;

  // Analyse one patch (build the request with api::EncodeAnalyzeRequest).
  // A request larger than max_message_bytes is RESOURCE_EXHAUSTED at once,
  // without a call: send it with an AnalyzeStream in chunks instead.
  // `info` (optional) gets the attempts made and the server that answered.
  Result<grasp::v1::AnalyzeResponse> Analyze(const grasp::v1::AnalyzeRequest& request,
                                             CallInfo* info = nullptr);

  // Analyse one patch and plan claw poses on it (PlanGrasp). Build the
  // request with api::EncodeAnalyzeRequest for `analysis` and
  // api::EncodeClawModel / EncodePoseSearch (plan_codec.h) for `claw` and
  // `search`. Same size check, retries and deadline as Analyze. No feasible
  // pose is OK: empty poses and no_pose_reason.
  Result<grasp::v1::PlanGraspResponse> PlanGrasp(const grasp::v1::PlanGraspRequest& request);

  // The server's version, limits and defaults.
  Result<grasp::v1::ServerInfo> GetServerInfo();

  // true when the server reports SERVING on the standard gRPC health service
  // (grpc.health.v1.Health/Check, service ""), false for NOT_SERVING or any
  // other state. A server without the health service (UNIMPLEMENTED) counts
  // as SERVING when GetServerInfo succeeds. An error when the server cannot
  // be reached (after the retries) or refuses the call.
  Result<bool> CheckHealth();

  // A StreamAnalyze call (see analyze_stream.h). With `on_result`, answers
  // are delivered to it on a reader thread the stream owns; without, read
  // them with AnalyzeStream::Receive().
  Result<std::unique_ptr<AnalyzeStream>> OpenStream(
      const StreamOptions& stream_options,
      std::function<void(grasp::v1::PatchResult)> on_result = nullptr);

  ClientStats stats() const;
  const ClientOptions& options() const { return options_; }

 private:
  PlannerClient(ClientOptions options, std::shared_ptr<grpc::Channel> channel);

  // Runs `attempt` (one RPC on the context it is given) under the retry
  // policy and the call's total deadline.
  Status CallWithRetries(const std::function<grpc::Status(grpc::ClientContext&)>& attempt);
  // Deadline (if any) and the authorization metadata.
  void PrepareContext(grpc::ClientContext& context) const;

  friend class AnalyzeStream;

  ClientOptions options_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<grasp::v1::GraspPlanner::Stub> stub_;
  std::atomic<std::uint64_t> calls_{0}, attempts_{0}, retries_unavailable_{0},
      retries_resource_exhausted_{0};
};

}  // namespace clawplan::client
