// PlanStreamer: keeps one StreamAnalyze call to grasp_server open and
// survives the server going away.
//
// Enqueue() hands it a patch with the adapter's sequence id (increasing).
// Patches stay "unanswered" until their PatchResult arrives. When the
// stream fails (server killed, restarted, network), the streamer reports
// the link down, waits with exponential backoff (client::BackoffDelay over
// PlanStreamerOptions::backoff: 200 ms doubling to 5 s by default), opens a
// new stream and resends every unanswered patch, in sequence order, with
// its original sequence id, before any new one. An answer for a sequence id
// already answered (a patch resent after the server had answered it but
// before the answer arrived) is dropped; so every id gets exactly one
// on_result, in increasing order, and none is lost while the streamer runs.
// The backoff restarts at its first step after a stream that delivered
// answers.
//
// A stream is known to have failed when a Send fails (UNAVAILABLE) or when
// the health probe (PlannerClient::CheckHealth on the stream's channel,
// every probe_interval while the stream is open) answers UNAVAILABLE: the
// server is gone or going away. Any other probe answer keeps the stream
// (a busy server that is slow to answer the probe is not a failure).
//
// Stop() is a clean shutdown: it cancels the open stream (answers not yet
// received are not delivered; those patches stay counted in unanswered()),
// joins every thread the streamer started, and returns within about one
// probe call (the probe's deadline is the client's, see ClawAdapter). No
// callback runs after Stop() returns.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "clawplan/client/analyze_stream.h"
#include "clawplan/client/client_options.h"
#include "clawplan/client/planner_client.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::adapter {

struct PlanStreamerCallbacks {
  // One answer per sequence id (on the stream's reader thread).
  std::function<void(const grasp::v1::PatchResult&, const std::string& file)> on_result;
  // Link transitions: up with the attempt number, down with the reason.
  std::function<void(bool up, const std::string& detail, int attempt)> on_link;
};

struct PlanStreamerOptions {
  client::StreamOptions stream;
  // The reconnect backoff: only initial_backoff, max_backoff,
  // backoff_multiplier and jitter are used (client::BackoffDelay).
  client::ClientOptions backoff = [] {
    client::ClientOptions o;
    o.initial_backoff = std::chrono::milliseconds(200);
    o.max_backoff = std::chrono::milliseconds(5000);
    o.backoff_multiplier = 2.0;
    o.jitter = 0.0;
    return o;
  }();
  // How often an open stream's server is probed for liveness.
  std::chrono::milliseconds probe_interval{250};
};

class PlanStreamer {
 public:
  // `connect` makes a PlannerClient (a fresh channel) for each stream
  // attempt after a failure, so that reconnecting does not wait for gRPC's
  // own channel backoff (up to minutes) once the server is back.
  using ConnectFn = std::function<Result<std::unique_ptr<client::PlannerClient>>()>;
  PlanStreamer(ConnectFn connect, PlanStreamerOptions options, PlanStreamerCallbacks callbacks);
  ~PlanStreamer();  // Stop()

  // Starts the streaming thread; once.
  void Start();
  // Queues a patch; thread-safe, also before Start() and after Stop().
  void Enqueue(std::uint64_t sequence_id, grasp::v1::AnalyzeRequest request, std::string file);
  // See the header comment; idempotent.
  void Stop();

  // Patches enqueued and not answered yet.
  std::size_t unanswered() const;
  // Answers dropped because their id was already answered (or unknown).
  std::uint64_t duplicates_dropped() const;

 private:
  struct Pending {
    grasp::v1::AnalyzeRequest request;
    std::string file;
  };
  void Run();
  // Sends unanswered, then new patches on `stream` until it breaks or
  // Stop(); probes the server in between.
  void SendLoop(client::PlannerClient& client, client::AnalyzeStream& stream);
  void OnResult(grasp::v1::PatchResult result, int attempt);

  ConnectFn connect_;
  PlanStreamerOptions options_;
  PlanStreamerCallbacks callbacks_;

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::map<std::uint64_t, Pending> pending_;  // unanswered, by sequence id
  std::set<std::uint64_t> answered_;
  std::uint64_t duplicates_ = 0;
  bool stream_broken_ = false;
  bool stop_ = false;
  bool link_up_ = false;
  bool reported_down_ = false;
  std::string down_reason_;
  std::thread thread_;
};

}  // namespace clawplan::adapter
