// PCL clouds to grasp.v1 requests and answers back to pcl::PointIndices.
// Header-only and optional: include it only from code that uses PCL, and
// link PCL's common library yourself (pcl_common); nothing else of
// clawplan includes it, so the clawplan package does not need PCL.
//
//   pcl::PointCloud<pcl::PointXYZ> cloud = ...;           // organized, NaN holes
//   grasp::v1::AnalyzeRequest request = clawplan::client::ToAnalyzeRequest(cloud);
//   request.mutable_discriminator()->set_hook_radius_m(250e-6);
//   auto response = planner->Analyze(request);
//   auto indices = clawplan::client::GraspablePointIndices(*response, cloud);
//   // (*indices)[k]: the graspable points of drag direction k, indices of `cloud`
//
// What maps to what:
//   points           PointT's x, y, z (any PCL point type with them: PointXYZ,
//                    PointXYZI, PointXYZRGB, PointNormal, ...), metres; other
//                    fields are not sent.
//   origin           sensor_origin_ (x, y, z; w ignored) becomes
//                    PointCloud.origin_m and the points are sent relative to
//                    it (absolute = origin_m + point, so every absolute
//                    coordinate of the answer is in the cloud's own frame, as
//                    PCL's points are). The API has no sensor viewpoint:
//                    origin_m is the offset that keeps coordinates short, and
//                    the sensor is a good one (the points are near it).
//                    sensor_orientation_ is not used.
//   frame            header.frame_id becomes PointCloud.frame.frame_id,
//                    options.frame_kind its kind.
//   grid             an organized cloud (height > 1) sends width and height;
//                    an unorganized one (height 1) sends 0, 0.
//   non-finite       PointCloud.drop_non_finite, by default when the cloud
//                    says it may hold NaN/Inf (is_dense false, as PCL marks
//                    organized clouds with holes); see PclCloudOptions.
//   coordinates      xyz_f64 by default: each float minus the origin, in
//                    double, which is exact for any cloud a sensor makes, so
//                    the server analyses PCL's very floats; use_float sends
//                    xyz (float32, half the bytes; the differences rounded to
//                    float, exact when the origin is zero).
//
// Indices of the answer refer to the points as sent, dropped ones counted
// (PointCloud.drop_non_finite), as long as the request has neither crop nor
// resample: GraspablePointIndices checks that before converting.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>

#include "clawplan/status.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::client {

struct PclCloudOptions {
  // Send xyz (float32) instead of xyz_f64 (double). See the header comment.
  bool use_float = false;
  // PointCloud.drop_non_finite. Unset: !cloud.is_dense. true for a cloud
  // that is_dense but has NaN anyway; false to have the server refuse a
  // cloud with a non-finite point (naming it).
  std::optional<bool> drop_non_finite;
  // PointCloud.frame.kind. A PCL cloud is usually in a camera's or
  // scanner's frame; set AnalyzeRequest.wall_frame.estimate to analyse it
  // in the wall frame (it is analysed as given otherwise).
  grasp::v1::FrameKind frame_kind = grasp::v1::FRAME_KIND_SENSOR;
};

// The grasp.v1.PointCloud of `cloud` (see the mapping above).
template <typename PointT>
grasp::v1::PointCloud ToPointCloudMessage(const pcl::PointCloud<PointT>& cloud,
                                          const PclCloudOptions& options = {}) {
  grasp::v1::PointCloud out;
  const double ox = cloud.sensor_origin_.x(), oy = cloud.sensor_origin_.y(),
               oz = cloud.sensor_origin_.z();
  out.mutable_origin_m()->set_x(ox);
  out.mutable_origin_m()->set_y(oy);
  out.mutable_origin_m()->set_z(oz);
  const int values = static_cast<int>(3 * cloud.size());
  if (options.use_float) {
    out.mutable_xyz()->Reserve(values);
    for (const PointT& p : cloud.points) {
      out.add_xyz(static_cast<float>(double{p.x} - ox));
      out.add_xyz(static_cast<float>(double{p.y} - oy));
      out.add_xyz(static_cast<float>(double{p.z} - oz));
    }
  } else {
    out.mutable_xyz_f64()->Reserve(values);
    for (const PointT& p : cloud.points) {
      out.add_xyz_f64(double{p.x} - ox);
      out.add_xyz_f64(double{p.y} - oy);
      out.add_xyz_f64(double{p.z} - oz);
    }
  }
  if (cloud.isOrganized()) {
    out.set_width(cloud.width);
    out.set_height(cloud.height);
  }
  out.set_drop_non_finite(options.drop_non_finite.value_or(!cloud.is_dense));
  out.mutable_frame()->set_kind(options.frame_kind);
  out.mutable_frame()->set_frame_id(cloud.header.frame_id);
  return out;
}

// An AnalyzeRequest with `cloud` as its cloud and every parameter unset
// (the server's defaults): set the discriminator, plan, ... on it.
template <typename PointT>
grasp::v1::AnalyzeRequest ToAnalyzeRequest(const pcl::PointCloud<PointT>& cloud,
                                           const PclCloudOptions& options = {}) {
  grasp::v1::AnalyzeRequest request;
  *request.mutable_cloud() = ToPointCloudMessage(cloud, options);
  return request;
}

// The graspable points of `direction` as indices of the cloud sent (header
// `header`). Does not check them: prefer GraspablePointIndices.
inline pcl::PointIndices ToPointIndices(const grasp::v1::DirectionResult& direction,
                                        const pcl::PCLHeader& header) {
  pcl::PointIndices out;
  out.header = header;
  out.indices.reserve(static_cast<std::size_t>(direction.graspable_point_indices_size()));
  for (std::uint32_t i : direction.graspable_point_indices()) {
    out.indices.push_back(static_cast<pcl::index_t>(i));
  }
  return out;
}

// For each drag direction of `response` (same order), its graspable points
// as indices of `cloud`, the cloud the request was made from (header
// copied). INVALID_ARGUMENT when the answer's indices do not refer to
// `cloud`: a different point count, a resampled or cropped analysis (its
// indices refer to AnalyzeResponse.analysed_cloud instead), or an index
// out of range.
template <typename PointT>
Result<std::vector<pcl::PointIndices>> GraspablePointIndices(
    const grasp::v1::AnalyzeResponse& response, const pcl::PointCloud<PointT>& cloud) {
  if (response.points_received() != cloud.size()) {
    return InvalidArgument("pcl: the answer is for " + std::to_string(response.points_received()) +
                           " points, the cloud has " + std::to_string(cloud.size()));
  }
  if (response.has_resample() ||
      response.points_analysed() + response.dropped_non_finite_points() !=
          response.points_received()) {
    return InvalidArgument(
        "pcl: the analysis was resampled or cropped: its indices refer to "
        "AnalyzeResponse.analysed_cloud, not to the cloud sent");
  }
  std::vector<pcl::PointIndices> out;
  out.reserve(static_cast<std::size_t>(response.directions_size()));
  for (const grasp::v1::DirectionResult& d : response.directions()) {
    for (std::uint32_t i : d.graspable_point_indices()) {
      if (i >= cloud.size()) {
        return InvalidArgument("pcl: graspable point index " + std::to_string(i) +
                               " is out of range for " + std::to_string(cloud.size()) + " points");
      }
    }
    out.push_back(ToPointIndices(d, cloud.header));
  }
  return out;
}

}  // namespace clawplan::client
