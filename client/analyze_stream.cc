#include "clawplan/client/analyze_stream.h"

#include <algorithm>
#include <string>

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
  grasp::v1::PointCloud* cloud = request.mutable_cloud();
  const bool has_float = cloud->xyz_size() > 0;
  const bool has_double = cloud->xyz_f64_size() > 0;
  if (has_float && has_double) {
    return InvalidArgument("cloud: give the points in cloud.xyz or cloud.xyz_f64, not both");
  }
  const std::size_t length = has_float ? cloud->xyz_size() : cloud->xyz_f64_size();
  if (length % 3 != 0) {
    return InvalidArgument(std::string(has_float ? "cloud.xyz" : "cloud.xyz_f64") + ": length " +
                           std::to_string(length) + " is not a multiple of 3 (x, y, z per point)");
  }
  google::protobuf::RepeatedField<float> xyz;
  google::protobuf::RepeatedField<double> xyz_f64;
  xyz.Swap(cloud->mutable_xyz());
  xyz_f64.Swap(cloud->mutable_xyz_f64());

  const std::size_t n = length / 3;
  std::size_t offset = 0;
  std::uint32_t index = 0;
  grasp::v1::PatchChunk chunk;
  do {
    chunk.Clear();
    chunk.set_sequence_id(sequence_id);
    chunk.set_chunk_index(index);
    if (index == 0) *chunk.mutable_request() = std::move(request);
    const std::size_t count = std::min(chunk_points_, n - offset);
    const int begin = static_cast<int>(3 * offset), end = static_cast<int>(3 * (offset + count));
    if (has_float) {
      chunk.mutable_xyz()->Add(xyz.begin() + begin, xyz.begin() + end);
    } else if (has_double) {
      chunk.mutable_xyz_f64()->Add(xyz_f64.begin() + begin, xyz_f64.begin() + end);
    }
    offset += count;
    chunk.set_last(offset >= n);
    CLAWPLAN_RETURN_IF_ERROR(Write(chunk));
    ++index;
  } while (offset < n);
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
