#include "server/patch_assembler.h"

#include <string>

namespace clawplan::service {
namespace {

std::string PatchName(std::uint64_t sequence_id) { return "patch " + std::to_string(sequence_id); }

}  // namespace

void PatchAssembler::Start(std::uint64_t sequence_id) {
  active_ = true;
  current_ = AssembledPatch();
  current_.sequence_id = sequence_id;
  next_index_ = 0;
  precision_ = Precision::kUnknown;
  values_ = 0;
}

void PatchAssembler::Fail(Status status) {
  if (!current_.status.ok()) return;  // the first error is the one reported
  current_.status = std::move(status);
  current_.request = grasp::v1::AnalyzeRequest();  // free the points at once
}

AssembledPatch PatchAssembler::Take() {
  active_ = false;
  return std::move(current_);
}

Status PatchAssembler::Append(grasp::v1::PatchChunk& chunk) {
  const std::string name = PatchName(chunk.sequence_id());
  if (chunk.chunk_index() != next_index_) {
    return InvalidArgument("chunk_index: " + name + " got chunk " +
                           std::to_string(chunk.chunk_index()) + ", expected " +
                           std::to_string(next_index_));
  }
  const std::string where = name + " chunk " + std::to_string(chunk.chunk_index());
  if (chunk.has_request()) {
    if (chunk.chunk_index() != 0) {
      return InvalidArgument("request: only chunk 0 carries the request (" + where + ")");
    }
    current_.request = std::move(*chunk.mutable_request());
  }
  if (chunk.chunk_index() == 0) {
    // Points that came inside request.cloud (or its fine patches' clouds)
    // set the precision (both kinds there is DecodeAnalyzeRequest's error
    // to report).
    const grasp::v1::AnalyzeRequest& r = current_.request;
    values_ = 0;
    for (int k = -1; k < r.fine_patches_size(); ++k) {
      const grasp::v1::PointCloud& c = k < 0 ? r.cloud() : r.fine_patches(k).cloud();
      if (precision_ == Precision::kUnknown && c.xyz_size() > 0 && c.xyz_f64_size() == 0) {
        precision_ = Precision::kFloat;
      }
      if (precision_ == Precision::kUnknown && c.xyz_f64_size() > 0 && c.xyz_size() == 0) {
        precision_ = Precision::kDouble;
      }
      values_ += static_cast<std::size_t>(c.xyz_size()) + c.xyz_f64_size();
    }
  }
  // Whose points: the cloud, or fine_patches[fine_patch - 1].
  if (chunk.fine_patch() > static_cast<std::uint32_t>(current_.request.fine_patches_size())) {
    return InvalidArgument("fine_patch: " + where + " appends to fine patch " +
                           std::to_string(chunk.fine_patch()) + " but chunk 0's request has " +
                           std::to_string(current_.request.fine_patches_size()) +
                           " fine_patches (1-based; 0 is the cloud)");
  }
  grasp::v1::PointCloud* cloud =
      chunk.fine_patch() == 0
          ? current_.request.mutable_cloud()
          : current_.request.mutable_fine_patches(static_cast<int>(chunk.fine_patch()) - 1)
                ->mutable_cloud();
  const bool has_float = chunk.xyz_size() > 0, has_double = chunk.xyz_f64_size() > 0;
  if (has_float && has_double) {
    return InvalidArgument("xyz, xyz_f64: " + where + " holds both; send one precision");
  }
  if (has_float || has_double) {
    const Precision p = has_float ? Precision::kFloat : Precision::kDouble;
    if (precision_ != Precision::kUnknown && precision_ != p) {
      return InvalidArgument(std::string(has_float ? "xyz" : "xyz_f64") + ": " + where + " sends " +
                             (has_float ? "floats" : "doubles") + " but the patch started with " +
                             (has_float ? "doubles (xyz_f64)" : "floats (xyz)"));
    }
    precision_ = p;
    values_ += has_float ? chunk.xyz_size() : chunk.xyz_f64_size();
  }
  if (values_ / 3 > max_points_) {
    return ResourceExhausted(name + ": more than the limit of " + std::to_string(max_points_) +
                             " points (at chunk " + std::to_string(chunk.chunk_index()) + ")");
  }
  if (has_float) {
    if (cloud->xyz_size() == 0) {
      cloud->mutable_xyz()->Swap(chunk.mutable_xyz());
    } else {
      cloud->mutable_xyz()->Add(chunk.xyz().begin(), chunk.xyz().end());
    }
  } else if (has_double) {
    if (cloud->xyz_f64_size() == 0) {
      cloud->mutable_xyz_f64()->Swap(chunk.mutable_xyz_f64());
    } else {
      cloud->mutable_xyz_f64()->Add(chunk.xyz_f64().begin(), chunk.xyz_f64().end());
    }
  }
  return Status::Ok();
}

std::vector<AssembledPatch> PatchAssembler::Add(grasp::v1::PatchChunk& chunk) {
  std::vector<AssembledPatch> done;
  if (active_ && chunk.sequence_id() != current_.sequence_id) {
    const std::uint64_t unfinished = current_.sequence_id;
    Fail(InvalidArgument("sequence_id: " + PatchName(unfinished) + " had no chunk with last = " +
                         "true before a chunk of " + PatchName(chunk.sequence_id()) + " arrived"));
    done.push_back(Take());
  }
  if (!active_) Start(chunk.sequence_id());
  ++current_.chunks;
  if (current_.status.ok()) {
    Status appended = Append(chunk);
    if (!appended.ok()) Fail(std::move(appended));
  }
  ++next_index_;
  if (chunk.last()) done.push_back(Take());
  return done;
}

std::optional<AssembledPatch> PatchAssembler::Finish() {
  if (!active_) return std::nullopt;
  Fail(InvalidArgument(PatchName(current_.sequence_id) +
                       ": the stream ended before its chunk with last = true"));
  return Take();
}

}  // namespace clawplan::service
