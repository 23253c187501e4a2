// PatchAssembler: StreamAnalyze's chunk protocol, turning PatchChunk
// messages into whole patches (one AnalyzeRequest each). No gRPC calls:
// the service feeds it what it reads.
//
// The protocol (grasp.proto, PatchChunk): a patch is the chunks with one
// sequence_id, chunk_index 0, 1, 2, ... up to the chunk with last = true.
// Chunk 0 may carry `request` (parameters, cloud metadata, optionally the
// first points in request.cloud); every chunk appends its xyz or xyz_f64
// to the cloud, or with fine_patch = k > 0 to request.fine_patches[k - 1]'s
// cloud (a multi-scale planning unit), in the precision the patch started
// with.
//
// A protocol error fails the patch it happens in, never the stream:
//   INVALID_ARGUMENT  chunk_index out of order; `request` in a chunk other
//                     than 0; float and double points mixed in one patch
//                     (or both in one chunk); a chunk of another
//                     sequence_id before the patch's `last` (the unfinished
//                     patch fails, the new chunk starts the next patch); the
//                     stream ending before `last` (see Finish); fine_patch
//                     beyond chunk 0's fine_patches
//   RESOURCE_EXHAUSTED more than max_points points in the patch, its fine
//                     patches included (the points
//                     received so far are freed at once)
// After an error the patch's remaining chunks, up to its `last`, are
// dropped; the patch is reported once, in stream order. Messages name the
// field and the sequence id.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "clawplan/status.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::service {

struct AssembledPatch {
  std::uint64_t sequence_id = 0;
  // OK: `request` holds the whole patch (not yet validated: that is
  // DecodeAnalyzeRequest's job). Else the patch's protocol error.
  Status status;
  grasp::v1::AnalyzeRequest request;
  std::size_t chunks = 0;  // chunks received for the patch
};

class PatchAssembler {
 public:
  explicit PatchAssembler(std::size_t max_points) : max_points_(max_points) {}

  // Feeds the next chunk of the stream. Returns the patches it completes,
  // in order: none (more chunks to come), one, or two (an unfinished patch
  // failed by a chunk of a new sequence id that is itself `last`).
  std::vector<AssembledPatch> Add(grasp::v1::PatchChunk& chunk);

  // The stream ended. The unfinished patch, if any, failed with
  // INVALID_ARGUMENT (or its earlier error).
  std::optional<AssembledPatch> Finish();

 private:
  enum class Precision { kUnknown, kFloat, kDouble };

  void Start(std::uint64_t sequence_id);
  void Fail(Status status);
  Status Append(grasp::v1::PatchChunk& chunk);
  AssembledPatch Take();

  const std::size_t max_points_;
  bool active_ = false;
  AssembledPatch current_;
  std::uint32_t next_index_ = 0;
  Precision precision_ = Precision::kUnknown;
  std::size_t values_ = 0;  // coordinates received in the current patch
};

}  // namespace clawplan::service
