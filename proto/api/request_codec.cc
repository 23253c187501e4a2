#include "api/request_codec.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "api/tile_codec.h"
#include "clawplan/finite_points.h"
#include "clawplan/number_text.h"
#include "clawplan/units.h"

namespace clawplan::api {
namespace {

using grasp::v1::AnalyzeRequest;

Eigen::Vector3d ToEigen(const grasp::v1::Vec3& v) { return {v.x(), v.y(), v.z()}; }

void ToProto(const Eigen::Vector3d& v, grasp::v1::Vec3* out) {
  out->set_x(v.x());
  out->set_y(v.y());
  out->set_z(v.z());
}

Status CheckRect(const grasp::v1::Rect& r, const std::string& field) {
  if (!std::isfinite(r.x_min_m()) || !std::isfinite(r.x_max_m()) || !std::isfinite(r.y_min_m()) ||
      !std::isfinite(r.y_max_m())) {
    return InvalidArgument(field + ": bounds must be finite");
  }
  if (!(r.x_min_m() < r.x_max_m()) || !(r.y_min_m() < r.y_max_m())) {
    return InvalidArgument(field + ": need x_min_m < x_max_m and y_min_m < y_max_m");
  }
  return Status::Ok();
}

// `may_drop`: cloud.drop_non_finite is allowed (the analysed cloud only);
// with it set, non-finite points are kept in `patch` for RunAnalysis to
// drop (AnalysisOptions::drop_non_finite), which maps the answer's indices.
Status DecodeCloud(const grasp::v1::PointCloud& cloud, const RequestLimits& limits, bool may_drop,
                   PointPatch& patch) {
  if (cloud.drop_non_finite() && !may_drop) {
    return InvalidArgument(
        "cloud.drop_non_finite: only for the analysed cloud (AnalyzeRequest.cloud); send a "
        "fine patch's finite points");
  }
  const bool drop = cloud.drop_non_finite();
  const bool has_float = cloud.xyz_size() > 0, has_double = cloud.xyz_f64_size() > 0;
  if (!has_float && !has_double) {
    return InvalidArgument("cloud: empty (cloud.xyz and cloud.xyz_f64 hold no points)");
  }
  if (has_float && has_double) {
    return InvalidArgument("cloud: give the points in cloud.xyz or cloud.xyz_f64, not both");
  }
  const char* field = has_float ? "cloud.xyz" : "cloud.xyz_f64";
  const std::size_t length = has_float ? cloud.xyz_size() : cloud.xyz_f64_size();
  if (length % 3 != 0) {
    return InvalidArgument(std::string(field) + ": length " + std::to_string(length) +
                           " is not a multiple of 3 (x, y, z per point)");
  }
  const std::size_t n = length / 3;
  if (n > limits.max_points) {
    return ResourceExhausted("cloud: " + std::to_string(n) + " points, more than the limit of " +
                             std::to_string(limits.max_points));
  }
  if (n < 3) {
    return InvalidArgument("cloud: " + std::to_string(n) +
                           " points; the discriminator needs at least 3");
  }
  if (cloud.width() != 0 || cloud.height() != 0) {
    const std::uint64_t cells = std::uint64_t{cloud.width()} * cloud.height();
    if (cells != n) {
      return InvalidArgument("cloud.width * cloud.height = " + std::to_string(cloud.width()) +
                             " * " + std::to_string(cloud.height()) + " = " +
                             std::to_string(cells) + " does not match " + std::to_string(n) +
                             " points");
    }
  }
  if (!grasp::v1::FrameKind_IsValid(cloud.frame().kind())) {
    return InvalidArgument("cloud.frame.kind: unknown value " +
                           std::to_string(cloud.frame().kind()));
  }
  const Eigen::Vector3d origin = ToEigen(cloud.origin_m());
  if (!origin.allFinite()) return InvalidArgument("cloud.origin_m must be finite");
  patch.origin = origin;
  patch.points.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d p;
    if (has_float) {
      p = {cloud.xyz(3 * i), cloud.xyz(3 * i + 1), cloud.xyz(3 * i + 2)};
    } else {
      p = {cloud.xyz_f64(3 * i), cloud.xyz_f64(3 * i + 1), cloud.xyz_f64(3 * i + 2)};
    }
    if (!p.allFinite() && !drop) {
      return InvalidArgument(std::string(field) + ": point " + std::to_string(i) +
                             " has a non-finite coordinate");
    }
    patch.points[i] = p;
  }
  if (drop) {
    const std::size_t finite = CountFinitePoints(patch.points);
    if (finite < 3) {
      return InvalidArgument("cloud: " + std::to_string(finite) + " finite points of " +
                             std::to_string(n) +
                             " after dropping non-finite ones (cloud.drop_non_finite); the "
                             "discriminator needs at least 3");
    }
  }
  patch.width = cloud.width();
  patch.height = cloud.height();
  patch.source = cloud.frame().frame_id().empty() ? "request" : cloud.frame().frame_id();
  return Status::Ok();
}

void EncodeCloud(const PointPatch& patch, bool use_float, grasp::v1::PointCloud* cloud) {
  ToProto(patch.origin, cloud->mutable_origin_m());
  if (use_float) {
    cloud->mutable_xyz()->Reserve(static_cast<int>(3 * patch.size()));
    for (const Eigen::Vector3d& p : patch.points) {
      cloud->add_xyz(static_cast<float>(p.x()));
      cloud->add_xyz(static_cast<float>(p.y()));
      cloud->add_xyz(static_cast<float>(p.z()));
    }
  } else {
    cloud->mutable_xyz_f64()->Reserve(static_cast<int>(3 * patch.size()));
    for (const Eigen::Vector3d& p : patch.points) {
      cloud->add_xyz_f64(p.x());
      cloud->add_xyz_f64(p.y());
      cloud->add_xyz_f64(p.z());
    }
  }
  if (patch.organized()) {
    cloud->set_width(static_cast<std::uint32_t>(patch.width));
    cloud->set_height(static_cast<std::uint32_t>(patch.height));
  }
}

// request.fine_patches into job.fine_patches; `points` is the running total
// of points against limits.max_points.
Status DecodeFinePatches(const AnalyzeRequest& request, const RequestLimits& limits,
                         std::size_t points, AnalysisJob& job) {
  if (request.fine_patches_size() == 0) return Status::Ok();
  if (request.has_tile()) {
    return InvalidArgument("fine_patches: not with tile (a tile is part of one scan's analysis)");
  }
  const auto kind = [](grasp::v1::FrameKind k) {
    return k == grasp::v1::FRAME_KIND_UNSPECIFIED ? grasp::v1::FRAME_KIND_WALL : k;
  };
  for (int i = 0; i < request.fine_patches_size(); ++i) {
    const grasp::v1::FinePatch& fp = request.fine_patches(i);
    const std::string label = "fine_patches[" + std::to_string(i) + "]" +
                              (fp.name().empty() ? "" : " ('" + fp.name() + "')");
    NamedFinePatch out;
    out.name = fp.name();
    RequestLimits left = limits;
    left.max_points = limits.max_points > points ? limits.max_points - points : 0;
    Status s = DecodeCloud(fp.cloud(), left, /*may_drop=*/false, out.patch);
    if (!s.ok()) {
      if (s.code() == StatusCode::kResourceExhausted) {
        return ResourceExhausted(label + ": the cloud and the fine patches hold more than the "
                                 "limit of " + std::to_string(limits.max_points) + " points");
      }
      return Status(s.code(), label + "." + s.message());
    }
    if (kind(fp.cloud().frame().kind()) != kind(request.cloud().frame().kind())) {
      return InvalidArgument(label + ".cloud.frame.kind: " +
                             grasp::v1::FrameKind_Name(fp.cloud().frame().kind()) +
                             " does not match cloud.frame.kind " +
                             grasp::v1::FrameKind_Name(request.cloud().frame().kind()) +
                             " (a fine patch must be in the cloud's frame)");
    }
    points += out.patch.size();
    out.patch.source = label;
    job.fine_patches.push_back(std::move(out));
  }
  return Status::Ok();
}

Status DecodeDiscriminator(const grasp::v1::DiscriminatorParams& p, DiscriminatorOptions& o) {
  if (p.has_hook_radius_m()) {
    if (!std::isfinite(p.hook_radius_m()) || p.hook_radius_m() <= 0) {
      return InvalidArgument("discriminator.hook_radius_m must be finite and > 0 (got " +
                             NumberText(p.hook_radius_m()) + ")");
    }
    o.hook_radius_m = p.hook_radius_m();
  }
  if (p.has_theta_min_deg()) {
    if (!(p.theta_min_deg() >= 0 && p.theta_min_deg() < 90)) {
      return InvalidArgument("discriminator.theta_min_deg must be in [0, 90) (got " +
                             NumberText(p.theta_min_deg()) + ")");
    }
    o.theta_min_rad = DegToRad(p.theta_min_deg());
  }
  if (p.drag_directions_size() > 0) {
    o.drag_directions.clear();
    for (int i = 0; i < p.drag_directions_size(); ++i) {
      const Eigen::Vector3d d = ToEigen(p.drag_directions(i));
      if (!d.allFinite() || d.squaredNorm() == 0) {
        return InvalidArgument("discriminator.drag_directions[" + std::to_string(i) +
                               "] must be finite and non-zero");
      }
      o.drag_directions.push_back(d);
    }
  }
  if (p.has_include_boundary()) o.include_boundary = p.include_boundary();
  if (p.has_occupancy_cell_m()) {
    if (!(std::isfinite(p.occupancy_cell_m()) && p.occupancy_cell_m() > 0)) {
      return InvalidArgument("discriminator.occupancy_cell_m must be finite and > 0 (got " +
                             NumberText(p.occupancy_cell_m()) + ")");
    }
    o.occupancy_cell_m = p.occupancy_cell_m();
  }
  if (p.has_footprint()) {
    CLAWPLAN_RETURN_IF_ERROR(CheckRect(p.footprint(), "discriminator.footprint"));
    o.footprint = FootprintRect{p.footprint().x_min_m(), p.footprint().x_max_m(),
                                p.footprint().y_min_m(), p.footprint().y_max_m()};
  }
  if (p.has_tolerance()) {
    if (!(p.tolerance() >= 0 && p.tolerance() <= 1e-3)) {
      return InvalidArgument("discriminator.tolerance must be in [0, 1e-3] (got " +
                             NumberText(p.tolerance()) + ")");
    }
    o.tolerance = p.tolerance();
  }
  return Status::Ok();
}

// A tile runs steps 1-6 on the cloud exactly as sent; everything that would
// change the cloud or need the whole scan is refused.
Status DecodeTile(const AnalyzeRequest& request, AnalysisJob& job) {
  const char* clash = request.has_wall_frame() && request.wall_frame().estimate() ? "wall_frame"
                      : request.has_crop()                                        ? "crop"
                      : request.has_resample()                                    ? "resample"
                      : request.has_plan()                                        ? "plan"
                      : request.has_claw()                                        ? "claw"
                      : request.cloud().drop_non_finite() ? "cloud.drop_non_finite"
                                                          : nullptr;
  if (clash != nullptr) {
    return InvalidArgument(std::string("tile: cannot be combined with ") + clash +
                           " (prepare the whole cloud before splitting it into tiles)");
  }
  if (!request.discriminator().has_footprint()) {
    return InvalidArgument("tile: needs discriminator.footprint, the footprint of the whole scan");
  }
  Result<std::vector<bool>> owned = DecodeTileSpec(request.tile(), job.patch.size());
  if (!owned.ok()) return owned.status();
  job.tile = true;
  job.options.compute_roughness = false;
  auto flags = std::make_shared<const std::vector<bool>>(std::move(owned).value());
  job.options.find_contacts = [flags](PointsView points, const DiscriminatorOptions& o) {
    return FindOwnedContacts(points, *flags, o);
  };
  return Status::Ok();
}

}  // namespace

grasp::v1::DiscriminatorParams DefaultDiscriminatorParams() {
  const DiscriminatorOptions d;
  grasp::v1::DiscriminatorParams p;
  p.set_hook_radius_m(d.hook_radius_m);
  p.set_theta_min_deg(RadToDeg(d.theta_min_rad));
  for (const Eigen::Vector3d& v : d.drag_directions) ToProto(v, p.add_drag_directions());
  p.set_include_boundary(d.include_boundary);
  p.set_tolerance(d.tolerance);
  return p;
}

Result<AnalysisJob> DecodeAnalyzeRequest(const AnalyzeRequest& request,
                                         const RequestLimits& limits) {
  AnalysisJob job;
  CLAWPLAN_RETURN_IF_ERROR(DecodeCloud(request.cloud(), limits, /*may_drop=*/true, job.patch));
  AnalysisOptions& o = job.options;
  o.drop_non_finite = request.cloud().drop_non_finite();
  o.max_points = limits.max_points;
  CLAWPLAN_RETURN_IF_ERROR(DecodeDiscriminator(request.discriminator(), o.discriminator));

  if (request.has_wall_frame() && request.wall_frame().estimate()) {
    o.estimate_wall_frame = true;
    if (request.wall_frame().has_up()) {
      const Eigen::Vector3d up = ToEigen(request.wall_frame().up());
      if (!up.allFinite() || up.squaredNorm() == 0) {
        return InvalidArgument("wall_frame.up must be finite and non-zero");
      }
      o.wall_frame.up = up;
    }
  }
  if (request.has_crop()) {
    CLAWPLAN_RETURN_IF_ERROR(CheckRect(request.crop(), "crop"));
    o.crop = Rect{request.crop().x_min_m(), request.crop().x_max_m(), request.crop().y_min_m(),
                  request.crop().y_max_m()};
  }
  if (request.has_resample()) {
    const grasp::v1::ResampleParams& r = request.resample();
    if (!std::isfinite(r.spacing_m()) || r.spacing_m() <= 0) {
      return InvalidArgument("resample.spacing_m must be finite and > 0 (got " +
                             NumberText(r.spacing_m()) + ")");
    }
    ResampleOptions resample;
    resample.spacing_m = r.spacing_m();
    resample.max_points = limits.max_points;
    switch (r.method()) {
      case grasp::v1::RESAMPLE_METHOD_UNSPECIFIED:
      case grasp::v1::RESAMPLE_METHOD_AUTO:
        resample.method = ResampleMethod::kAuto;
        break;
      case grasp::v1::RESAMPLE_METHOD_BICUBIC:
        resample.method = ResampleMethod::kBicubic;
        break;
      case grasp::v1::RESAMPLE_METHOD_SCATTERED:
        resample.method = ResampleMethod::kScattered;
        break;
      default:
        return InvalidArgument("resample.method: unknown value " + std::to_string(r.method()));
    }
    o.resample = resample;
  }
  const grasp::v1::RoughnessParams& rough = request.roughness();
  o.compute_roughness = !rough.disable();
  if (rough.has_gaussian_cutoff_m()) {
    if (!std::isfinite(rough.gaussian_cutoff_m()) || rough.gaussian_cutoff_m() < 0) {
      return InvalidArgument("roughness.gaussian_cutoff_m must be finite and >= 0 (got " +
                             NumberText(rough.gaussian_cutoff_m()) + ")");
    }
    o.roughness.gaussian_cutoff_m = rough.gaussian_cutoff_m();
  }
  job.detail = request.detail();
  if (request.has_tile()) CLAWPLAN_RETURN_IF_ERROR(DecodeTile(request, job));
  CLAWPLAN_RETURN_IF_ERROR(DecodeFinePatches(request, limits, job.patch.size(), job));
  return job;
}

void AddFinePatches(const std::vector<NamedFinePatch>& patches, bool use_float,
                    grasp::v1::AnalyzeRequest* request) {
  for (const NamedFinePatch& fp : patches) {
    grasp::v1::FinePatch* out = request->add_fine_patches();
    out->set_name(fp.name);
    EncodeCloud(fp.patch, use_float, out->mutable_cloud());
    *out->mutable_cloud()->mutable_frame() = request->cloud().frame();
    out->mutable_cloud()->mutable_frame()->set_frame_id(fp.patch.source);
  }
}

grasp::v1::AnalyzeRequest EncodeAnalyzeRequest(const PointPatch& patch, const AnalysisOptions& o,
                                               const grasp::v1::ResultDetail& detail,
                                               bool use_float) {
  AnalyzeRequest request;
  grasp::v1::PointCloud* cloud = request.mutable_cloud();
  EncodeCloud(patch, use_float, cloud);
  cloud->set_drop_non_finite(o.drop_non_finite);
  cloud->mutable_frame()->set_kind(o.estimate_wall_frame ? grasp::v1::FRAME_KIND_SENSOR
                                                         : grasp::v1::FRAME_KIND_WALL);
  cloud->mutable_frame()->set_frame_id(patch.source);

  const DiscriminatorOptions& d = o.discriminator;
  grasp::v1::DiscriminatorParams* p = request.mutable_discriminator();
  p->set_hook_radius_m(d.hook_radius_m);
  p->set_theta_min_deg(RadToDegRoundTrip(d.theta_min_rad));
  for (const Eigen::Vector3d& v : d.drag_directions) ToProto(v, p->add_drag_directions());
  p->set_include_boundary(d.include_boundary);
  p->set_tolerance(d.tolerance);
  if (d.occupancy_cell_m > 0) p->set_occupancy_cell_m(d.occupancy_cell_m);
  if (d.footprint) {
    grasp::v1::Rect* f = p->mutable_footprint();
    f->set_x_min_m(d.footprint->x_min);
    f->set_x_max_m(d.footprint->x_max);
    f->set_y_min_m(d.footprint->y_min);
    f->set_y_max_m(d.footprint->y_max);
  }
  if (o.estimate_wall_frame) {
    request.mutable_wall_frame()->set_estimate(true);
    ToProto(o.wall_frame.up, request.mutable_wall_frame()->mutable_up());
  }
  if (o.crop) {
    grasp::v1::Rect* c = request.mutable_crop();
    c->set_x_min_m(o.crop->x_min);
    c->set_x_max_m(o.crop->x_max);
    c->set_y_min_m(o.crop->y_min);
    c->set_y_max_m(o.crop->y_max);
  }
  if (o.resample) {
    request.mutable_resample()->set_spacing_m(o.resample->spacing_m);
    switch (o.resample->method) {
      case ResampleMethod::kAuto:
        request.mutable_resample()->set_method(grasp::v1::RESAMPLE_METHOD_AUTO);
        break;
      case ResampleMethod::kBicubic:
        request.mutable_resample()->set_method(grasp::v1::RESAMPLE_METHOD_BICUBIC);
        break;
      case ResampleMethod::kScattered:
        request.mutable_resample()->set_method(grasp::v1::RESAMPLE_METHOD_SCATTERED);
        break;
    }
  }
  request.mutable_roughness()->set_disable(!o.compute_roughness);
  if (o.roughness.gaussian_cutoff_m > 0) {
    request.mutable_roughness()->set_gaussian_cutoff_m(o.roughness.gaussian_cutoff_m);
  }
  *request.mutable_detail() = detail;
  return request;
}

}  // namespace clawplan::api
