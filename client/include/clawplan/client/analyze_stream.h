// AnalyzeStream: one StreamAnalyze call. A robot sends patches as it scans
// them and gets one PatchResult per patch, in the order it sent them, while
// it keeps sending.
//
//   StreamOptions so;
//   so.chunk_points = 50'000;
//   auto stream = client->OpenStream(so, [](grasp::v1::PatchResult r) {
//     // runs on the stream's reader thread, in sending order
//   });
//   (*stream)->Send(1, request1);
//   (*stream)->Send(2, request2);
//   clawplan::Status final = (*stream)->Finish();  // waits for both answers
//
// Chunking (the protocol of grasp.proto, PatchChunk): Send() splits a
// request's cloud into chunks of at most chunk_points points, all with the
// patch's sequence_id and chunk_index 0, 1, ...: chunk 0 carries the request
// (every parameter and the cloud's metadata: origin_m, width, height,
// frame) with its cloud's point arrays emptied, and the first points in the
// chunk's own xyz / xyz_f64 field; later chunks carry only points, in the
// same precision (float when the request had cloud.xyz, double when it had
// cloud.xyz_f64); the last chunk has last = true. A patch of at most
// chunk_points points is one chunk. A multi-scale planning unit (request
// with fine_patches) is sent the same way: the cloud's chunks first, then
// each fine patch's points in chunks with fine_patch = 1, 2, ... (its
// metadata travels in chunk 0's request); every cloud of the unit must use
// one precision (INVALID_ARGUMENT naming the field otherwise).
//
// Errors: a patch the server refuses comes back as a PatchResult with a
// non-zero status_code (PatchStatus() converts it); the stream goes on.
// The stream itself failing (server gone, deadline, authorization) ends
// it: Send() then returns UNAVAILABLE "stream is closed" and Finish() (or
// Receive()) returns the reason the server or gRPC gave.
//
// Threads: Send() from one thread at a time; Receive() from one thread at a
// time (it may be another than the sending one). Not retried.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include <grpcpp/client_context.h>

#include "clawplan/status.h"
#include "grasp/v1/grasp.grpc.pb.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::client {

class PlannerClient;

struct StreamOptions {
  // Points per chunk, >= 1; also capped so that a chunk fits in the
  // client's max_message_bytes.
  std::size_t chunk_points = 262'144;
  // Deadline of the whole stream; 0 = none.
  std::chrono::milliseconds deadline{0};
};

// The Status of one answer: OK, or its code and message.
Status PatchStatus(const grasp::v1::PatchResult& result);

class AnalyzeStream {
 public:
  ~AnalyzeStream();  // cancels the call if Finish() was not called
  AnalyzeStream(const AnalyzeStream&) = delete;
  AnalyzeStream& operator=(const AnalyzeStream&) = delete;

  // Sends one patch (see Chunking above). INVALID_ARGUMENT without sending
  // anything when the cloud has points in both xyz and xyz_f64 or a length
  // that is not a multiple of 3 (the patch is skipped, the stream goes on);
  // UNAVAILABLE when the stream is closed or was finished.
  Status Send(std::uint64_t sequence_id, const grasp::v1::AnalyzeRequest& request);
  // Same, taking the points out of `request` instead of copying them.
  Status Send(std::uint64_t sequence_id, grasp::v1::AnalyzeRequest&& request);

  // The next answer (blocking). At the end of the stream: the stream's
  // final status when it failed, else OUT_OF_RANGE "end of stream".
  // INTERNAL when the stream was opened with a callback (a usage bug).
  Result<grasp::v1::PatchResult> Receive();

  // Tells the server no more patches come, waits for the answers still due
  // (delivered to the callback; without one, answers not yet Receive()d are
  // dropped) and returns the stream's final status. Idempotent.
  Status Finish();

  // Chunks written so far (for tests and logs).
  std::uint64_t chunks_sent() const { return chunks_sent_; }

 private:
  friend class PlannerClient;
  AnalyzeStream(PlannerClient* client, const StreamOptions& options,
                std::function<void(grasp::v1::PatchResult)> on_result);
  Status Write(const grasp::v1::PatchChunk& chunk);
  void ReaderLoop();
  Status FinishCall();  // stream_->Finish() once

  std::size_t chunk_points_;
  std::function<void(grasp::v1::PatchResult)> on_result_;
  std::unique_ptr<grpc::ClientContext> context_;
  std::unique_ptr<grpc::ClientReaderWriter<grasp::v1::PatchChunk, grasp::v1::PatchResult>> stream_;
  std::thread reader_;
  std::mutex mutex_;
  std::atomic<bool> writes_done_{false};
  std::atomic<bool> write_failed_{false};
  std::atomic<bool> read_ended_{false};
  std::atomic<bool> finished_{false};
  Status final_status_;
  std::uint64_t chunks_sent_ = 0;
};

}  // namespace clawplan::client
