#include "server/call_log.h"

#include <spdlog/fmt/fmt.h>

#include "api/request_codec.h"
#include "clawplan/number_text.h"

namespace clawplan::service {
namespace {

std::string Seconds(double s) { return fmt::format("{:.6f}", s); }

}  // namespace

const char* GrpcCodeName(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::OK:
      return "OK";
    case grpc::StatusCode::CANCELLED:
      return "CANCELLED";
    case grpc::StatusCode::UNKNOWN:
      return "UNKNOWN";
    case grpc::StatusCode::INVALID_ARGUMENT:
      return "INVALID_ARGUMENT";
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      return "DEADLINE_EXCEEDED";
    case grpc::StatusCode::NOT_FOUND:
      return "NOT_FOUND";
    case grpc::StatusCode::ALREADY_EXISTS:
      return "ALREADY_EXISTS";
    case grpc::StatusCode::PERMISSION_DENIED:
      return "PERMISSION_DENIED";
    case grpc::StatusCode::UNAUTHENTICATED:
      return "UNAUTHENTICATED";
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
      return "RESOURCE_EXHAUSTED";
    case grpc::StatusCode::FAILED_PRECONDITION:
      return "FAILED_PRECONDITION";
    case grpc::StatusCode::ABORTED:
      return "ABORTED";
    case grpc::StatusCode::OUT_OF_RANGE:
      return "OUT_OF_RANGE";
    case grpc::StatusCode::UNIMPLEMENTED:
      return "UNIMPLEMENTED";
    case grpc::StatusCode::INTERNAL:
      return "INTERNAL";
    case grpc::StatusCode::UNAVAILABLE:
      return "UNAVAILABLE";
    case grpc::StatusCode::DATA_LOSS:
      return "DATA_LOSS";
    default:
      return "UNKNOWN_CODE";
  }
}

void CallRecord::DescribeRequest(const grasp::v1::AnalyzeRequest& request) {
  static const grasp::v1::DiscriminatorParams kDefaults = api::DefaultDiscriminatorParams();
  has_request = true;
  const grasp::v1::PointCloud& cloud = request.cloud();
  if (cloud.xyz_size() > 0) {
    points = static_cast<std::uint64_t>(cloud.xyz_size()) / 3;
    precision = "f32";
  } else if (cloud.xyz_f64_size() > 0) {
    points = static_cast<std::uint64_t>(cloud.xyz_f64_size()) / 3;
    precision = "f64";
  }
  frame_id = cloud.frame().frame_id();
  const grasp::v1::DiscriminatorParams& d = request.discriminator();
  hook_radius_m = d.has_hook_radius_m() ? d.hook_radius_m() : kDefaults.hook_radius_m();
  theta_min_deg = d.has_theta_min_deg() ? d.theta_min_deg() : kDefaults.theta_min_deg();
  directions =
      d.drag_directions_size() > 0 ? d.drag_directions_size() : kDefaults.drag_directions_size();
  include_boundary = d.has_include_boundary() ? d.include_boundary() : false;
  wall_frame = request.has_wall_frame() && request.wall_frame().estimate();
  resample_m = request.has_resample() ? request.resample().spacing_m() : 0;
}

void CallRecord::DescribeAnswer(const grasp::v1::AnalyzeResponse& response,
                                const grasp::v1::PlanSummary* plan) {
  const grasp::v1::Timings& t = response.timings();
  const std::pair<const char*, double> stages[] = {
      {"wall_frame", t.wall_frame_s()}, {"crop", t.crop_s()},
      {"resample", t.resample_s()},     {"neighbours", t.neighbours_s()},
      {"triangles", t.triangles_s()},   {"discriminate", t.discriminate_s()},
      {"roughness", t.roughness_s()},   {"plan", plan != nullptr ? plan->total_s() : 0.0},
  };
  answer_stages.clear();
  for (const auto& [name, seconds] : stages) {
    if (seconds > 0) answer_stages.emplace_back(name, seconds);
  }
}

LogLine CallRecordLine(const CallRecord& r) {
  LogLine line;
  line.Plain("rpc", r.method).Plain("peer", r.peer);  // gRPC's own text
  if (r.sequence_id) line.Plain("seq", std::to_string(*r.sequence_id));
  if (r.has_request) {
    line.Plain("points", std::to_string(r.points));
    if (!r.precision.empty()) line.Plain("precision", r.precision);
    line.Plain("analysed", std::to_string(r.points_analysed))
        .Plain("hook_radius_m", NumberText(r.hook_radius_m))
        .Plain("theta_min_deg", NumberText(r.theta_min_deg))
        .Plain("directions", std::to_string(r.directions))
        .Plain("boundary", r.include_boundary ? "included" : "excluded")
        .Plain("wall_frame", r.wall_frame ? "yes" : "no")
        .Plain("resample_m", r.resample_m > 0 ? NumberText(r.resample_m) : std::string("none"));
  }
  line.Plain("status", GrpcCodeName(r.status.error_code()));
  if (r.has_request) {
    line.Plain("queue_s", Seconds(r.queue_s))
        .Plain("decode_s", Seconds(r.decode_s))
        .Plain("analysis_s", Seconds(r.analysis_s))
        .Plain("encode_s", Seconds(r.encode_s));
  }
  line.Plain("total_s", Seconds(r.total_s));
  if (!r.graspable.empty()) {
    std::string list = "[";
    for (std::size_t i = 0; i < r.graspable.size(); ++i) {
      if (i > 0) list += ",";
      list += std::to_string(r.graspable[i]);
    }
    line.Plain("graspable", list + "]");
  }
  for (const auto& [key, value] : r.extra) line.Plain(key, value);
  if (!r.frame_id.empty()) line.Quoted("frame", r.frame_id);
  if (!r.status.error_message().empty()) line.Quoted("message", r.status.error_message());
  return line;
}

std::string FormatCallRecord(const CallRecord& r) { return CallRecordLine(r).Text(); }

void LogCallRecord(const CallRecord& record) {
  const grpc::StatusCode c = record.status.error_code();
  const bool server_side = c == grpc::StatusCode::INTERNAL || c == grpc::StatusCode::UNKNOWN ||
                           c == grpc::StatusCode::UNAVAILABLE || c == grpc::StatusCode::DATA_LOSS;
  if (server_side) {
    LogWarn(CallRecordLine(record));
  } else {
    LogInfo(CallRecordLine(record));
  }
}

}  // namespace clawplan::service
