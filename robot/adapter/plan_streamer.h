// PlanStreamer: keeps one StreamAnalyze call to grasp_server open and
// survives the server going away.
//
// Enqueue() hands it a patch with the adapter's sequence id (increasing).
// Patches stay "unanswered" until their PatchResult arrives. When the
// stream fails (server killed, restarted, network), the streamer reports
// the link down, waits with exponential backoff (200 ms doubling to 5 s),
// opens a new stream and resends every unanswered patch, in sequence
// order, with its original sequence id, before any new one. An answer for a
// sequence id already answered (a patch resent after the server had
// answered it but before the answer arrived) is dropped; so every id gets
// exactly one on_result, in increasing order, and none is lost while the
// adapter runs. The backoff restarts at 200 ms after a stream that
// delivered answers.
#pragma once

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
#include "clawplan/client/planner_client.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::adapter {

struct PlanStreamerCallbacks {
  // One answer per sequence id (on the streamer's reader thread).
  std::function<void(const grasp::v1::PatchResult&, const std::string& file)> on_result;
  // Link transitions: up with the attempt number, down with the reason.
  std::function<void(bool up, const std::string& detail, int attempt)> on_link;
};

class PlanStreamer {
 public:
  // `connect` makes a PlannerClient (a fresh channel) for each stream
  // attempt after a failure, so that reconnecting does not wait for gRPC's
  // own channel backoff (up to minutes) once the server is back.
  using ConnectFn = std::function<Result<std::unique_ptr<client::PlannerClient>>()>;
  PlanStreamer(ConnectFn connect, client::StreamOptions stream_options,
               PlanStreamerCallbacks callbacks);
  ~PlanStreamer();  // Stop()

  void Start();
  void Enqueue(std::uint64_t sequence_id, grasp::v1::AnalyzeRequest request, std::string file);
  void Stop();

  std::size_t unanswered() const;
  std::uint64_t duplicates_dropped() const;

 private:
  struct Pending {
    grasp::v1::AnalyzeRequest request;
    std::string file;
  };
  void Run();

  ConnectFn connect_;
  std::unique_ptr<client::PlannerClient> client_;
  client::StreamOptions stream_options_;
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
