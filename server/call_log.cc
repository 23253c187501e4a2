#include "server/call_log.h"

#include <spdlog/spdlog.h>

#include "api/request_codec.h"
#include "clawplan/number_text.h"

namespace clawplan::service {
namespace {

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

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

std::string FormatCallRecord(const CallRecord& r) {
  std::string line = "rpc=" + r.method + " peer=" + r.peer;
  if (r.sequence_id) line += " seq=" + std::to_string(*r.sequence_id);
  if (r.has_request) {
    line += " points=" + std::to_string(r.points);
    if (!r.precision.empty()) line += " precision=" + r.precision;
    line += " analysed=" + std::to_string(r.points_analysed);
    line += " hook_radius_m=" + NumberText(r.hook_radius_m);
    line += " theta_min_deg=" + NumberText(r.theta_min_deg);
    line += " directions=" + std::to_string(r.directions);
    line += std::string(" boundary=") + (r.include_boundary ? "included" : "excluded");
    line += std::string(" wall_frame=") + (r.wall_frame ? "yes" : "no");
    line += " resample_m=" + (r.resample_m > 0 ? NumberText(r.resample_m) : std::string("none"));
  }
  line += std::string(" status=") + GrpcCodeName(r.status.error_code());
  if (r.has_request) {
    line += " queue_s=" + Seconds(r.queue_s) + " decode_s=" + Seconds(r.decode_s) +
            " analysis_s=" + Seconds(r.analysis_s) + " encode_s=" + Seconds(r.encode_s);
  }
  line += " total_s=" + Seconds(r.total_s);
  if (!r.graspable.empty()) {
    line += " graspable=[";
    for (std::size_t i = 0; i < r.graspable.size(); ++i) {
      if (i > 0) line += ",";
      line += std::to_string(r.graspable[i]);
    }
    line += "]";
  }
  if (!r.extra.empty()) line += " " + r.extra;
  if (!r.frame_id.empty()) line += " frame=" + Quote(r.frame_id);
  if (!r.status.error_message().empty()) line += " message=" + Quote(r.status.error_message());
  return line;
}

void LogCallRecord(const CallRecord& record) {
  const grpc::StatusCode c = record.status.error_code();
  const bool server_side = c == grpc::StatusCode::INTERNAL || c == grpc::StatusCode::UNKNOWN ||
                           c == grpc::StatusCode::UNAVAILABLE || c == grpc::StatusCode::DATA_LOSS;
  if (server_side) {
    spdlog::warn("{}", FormatCallRecord(record));
  } else {
    spdlog::info("{}", FormatCallRecord(record));
  }
}

}  // namespace clawplan::service
