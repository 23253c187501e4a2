#include "clawplan/client/analyze_stream.h"

#include <algorithm>
#include <string>
#include <vector>

#include "api/status_codec.h"
#include "clawplan/client/planner_client.h"

namespace clawplan::client {
namespace {

// Bytes of a chunk besides its points: the request's parameters and
// metadata, framing. Generous on purpose.
constexpr std::size_t kChunkOverheadBytes = 64 * 1024;
constexpr std::size_t kBytesPerPoint = 3 * sizeof(double);

Status StreamClosed() {
  return Status(StatusCode::kUnavailable, "stream is closed (Finish() gives the reason)");
}

}  // namespace

Status PatchStatus(const grasp::v1::PatchResult& result) {
  if (result.status_code() == 0) return Status::Ok();
  // A server that sends the details: their RetryInfo too.
  if (result.has_status() && result.status().code() == result.status_code()) {
    return api::FromRpcStatus(result.status());
  }
  return api::FromGrpcStatus(
      grpc::Status(static_cast<grpc::StatusCode>(result.status_code()), result.status_message()));
}

AnalyzeStream::AnalyzeStream(PlannerClient* client, const StreamOptions& options,
                             std::function<void(grasp::v1::PatchResult)> on_result)
    : on_result_(std::move(on_result)), context_(std::make_unique<grpc::ClientContext>()) {
  const std::size_t max_bytes = client->options().max_message_bytes;
  const std::size_t room =
      max_bytes > 2 * kChunkOverheadBytes ? max_bytes - kChunkOverheadBytes : max_bytes / 2;
  chunk_points_ = std::max<std::size_t>(1, std::min(options.chunk_points, room / kBytesPerPoint));
  client->PrepareContext(*context_);
  if (options.deadline.count() > 0) {
    context_->set_deadline(std::chrono::system_clock::now() + options.deadline);
  }
  stream_ = client->stub_->StreamAnalyze(context_.get());
  if (on_result_) reader_ = std::thread([this] { ReaderLoop(); });
}

AnalyzeStream::~AnalyzeStream() {
  if (!finished_) {
    context_->TryCancel();
    if (reader_.joinable()) {
      reader_.join();
    } else if (!read_ended_) {
      grasp::v1::PatchResult ignored;
      while (stream_->Read(&ignored)) {
      }
    }
    (void)FinishCall();
  } else if (reader_.joinable()) {
    reader_.join();
  }
}

void AnalyzeStream::ReaderLoop() {
  grasp::v1::PatchResult result;
  while (stream_->Read(&result)) {
    on_result_(std::move(result));
    result.Clear();
  }
  read_ended_ = true;
}

Status AnalyzeStream::Write(const grasp::v1::PatchChunk& chunk) {
  if (!stream_->Write(chunk)) {
    write_failed_ = true;
    return StreamClosed();
  }
  ++chunks_sent_;
  return Status::Ok();
}

Status AnalyzeStream::Send(std::uint64_t sequence_id, const grasp::v1::AnalyzeRequest& request) {
  grasp::v1::AnalyzeRequest copy = request;
  return Send(sequence_id, std::move(copy));
}

Status AnalyzeStream::Send(std::uint64_t sequence_id, grasp::v1::AnalyzeRequest&& request) {
  if (finished_ || writes_done_) {
    return Status(StatusCode::kUnavailable, "stream is finished: no more patches can be sent");
  }
  if (write_failed_) return StreamClosed();
  // The clouds of the planning unit: the request's, then its fine
  // patches' (PatchChunk.fine_patch 0, 1, ...), each emptied into `parts`.
  struct Part {
    std::uint32_t fine_patch = 0;
    google::protobuf::RepeatedField<float> xyz;
    google::protobuf::RepeatedField<double> xyz_f64;
    std::size_t points = 0;
  };
  std::vector<Part> parts(static_cast<std::size_t>(request.fine_patches_size()) + 1);
  int precision = 0;  // 1 float, 2 double
  for (std::size_t k = 0; k < parts.size(); ++k) {
    grasp::v1::PointCloud* cloud =
        k == 0 ? request.mutable_cloud()
               : request.mutable_fine_patches(static_cast<int>(k) - 1)->mutable_cloud();
    const std::string field =
        k == 0 ? "cloud" : "fine_patches[" + std::to_string(k - 1) + "].cloud";
    const bool has_float = cloud->xyz_size() > 0;
    const bool has_double = cloud->xyz_f64_size() > 0;
    if (has_float && has_double) {
      return InvalidArgument(field + ": give the points in " + field + ".xyz or " + field +
                             ".xyz_f64, not both");
    }
    const std::size_t length = has_float ? cloud->xyz_size() : cloud->xyz_f64_size();
    if (length % 3 != 0) {
      return InvalidArgument(field + (has_float ? ".xyz" : ".xyz_f64") + ": length " +
                             std::to_string(length) + " is not a multiple of 3 (x, y, z per point)");
    }
    if (has_float || has_double) {
      const int p = has_float ? 1 : 2;
      if (precision != 0 && precision != p) {
        return InvalidArgument(field + ": points in " + (has_float ? "float" : "double") +
                               " but the planning unit started in " +
                               (has_float ? "double" : "float") + " (one precision per stream patch)");
      }
      precision = p;
    }
    Part& part = parts[k];
    part.fine_patch = static_cast<std::uint32_t>(k);
    part.points = length / 3;
    part.xyz.Swap(cloud->mutable_xyz());
    part.xyz_f64.Swap(cloud->mutable_xyz_f64());
  }

  std::uint32_t index = 0;
  grasp::v1::PatchChunk chunk;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Part& part = parts[k];
    // The cloud always sends at least one chunk (it carries the request);
    // an empty fine patch sends none.
    if (k > 0 && part.points == 0) continue;
    std::size_t offset = 0;
    do {
      chunk.Clear();
      chunk.set_sequence_id(sequence_id);
      chunk.set_chunk_index(index);
      chunk.set_fine_patch(part.fine_patch);
      if (index == 0) *chunk.mutable_request() = std::move(request);
      const std::size_t count = std::min(chunk_points_, part.points - offset);
      const int begin = static_cast<int>(3 * offset), end = static_cast<int>(3 * (offset + count));
      if (!part.xyz.empty()) {
        chunk.mutable_xyz()->Add(part.xyz.begin() + begin, part.xyz.begin() + end);
      } else if (!part.xyz_f64.empty()) {
        chunk.mutable_xyz_f64()->Add(part.xyz_f64.begin() + begin, part.xyz_f64.begin() + end);
      }
      offset += count;
      bool last = offset >= part.points;
      for (std::size_t later = k + 1; last && later < parts.size(); ++later) {
        if (parts[later].points > 0) last = false;
      }
      chunk.set_last(last);
      CLAWPLAN_RETURN_IF_ERROR(Write(chunk));
      ++index;
    } while (offset < part.points);
  }
  return Status::Ok();
}

Result<grasp::v1::PatchResult> AnalyzeStream::Receive() {
  if (on_result_) return Internal("Receive() on a stream that delivers to a callback");
  if (!read_ended_) {
    grasp::v1::PatchResult result;
    if (stream_->Read(&result)) return result;
    read_ended_ = true;
  }
  Status final_status = FinishCall();
  if (!final_status.ok()) return final_status;
  return OutOfRange("end of stream");
}

Status AnalyzeStream::FinishCall() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!finished_) {
    final_status_ = api::FromGrpcStatus(stream_->Finish());
    finished_ = true;
  }
  return final_status_;
}

Status AnalyzeStream::Finish() {
  if (finished_) return final_status_;
  if (!writes_done_) {
    writes_done_ = true;
    stream_->WritesDone();
  }
  if (reader_.joinable()) {
    reader_.join();
  } else if (!read_ended_) {
    grasp::v1::PatchResult ignored;
    while (stream_->Read(&ignored)) {
    }
    read_ended_ = true;
  }
  return FinishCall();
}

}  // namespace clawplan::client
