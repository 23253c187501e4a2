#include "api/response_codec.h"

#include <limits>

#include "clawplan/finite_points.h"
#include "clawplan/units.h"

namespace clawplan::api {
namespace {

void ToProto(const Eigen::Vector3d& v, grasp::v1::Vec3* out) {
  out->set_x(v.x());
  out->set_y(v.y());
  out->set_z(v.z());
}

}  // namespace

void EncodeAnalyzeResponse(const AnalysisReport& report, const AnalysisOptions& options,
                           const grasp::v1::ResultDetail& detail, grasp::v1::AnalyzeResponse* out) {
  const PointPatch& cloud = report.analysed;
  const DiscriminatorResult& result = report.discrimination;
  // Indices go out numbered as the client sent the points (see
  // AnalysisReport::received_index).
  const std::vector<std::uint32_t>& received = report.received_index;
  out->set_points_received(report.input_points);
  out->set_points_analysed(cloud.size());
  out->set_dropped_non_finite_points(report.dropped_non_finite);
  if (cloud.organized()) {
    out->set_organized_width(static_cast<std::uint32_t>(cloud.width));
    out->set_organized_height(static_cast<std::uint32_t>(cloud.height));
  }
  out->set_contactable_triangle_count(result.summary.contactable_triangles);
  out->set_contact_count(result.summary.contacts);
  out->set_boundary_contact_count(result.summary.contact.boundary_contacts);
  out->set_threads(static_cast<std::uint32_t>(result.summary.contact.threads));
  out->mutable_stats()->set_neighbour_pairs(result.summary.contact.neighbour_pairs);
  out->mutable_stats()->set_surviving_edges(result.summary.contact.surviving_edges);
  out->mutable_stats()->set_candidate_triangles(result.summary.contact.candidate_triangles);

  for (const DirectionResult& dir : result.directions) {
    grasp::v1::DirectionResult* d = out->add_directions();
    ToProto(dir.direction, d->mutable_direction());
    d->set_graspable_point_count(dir.graspable_points.size());
    d->set_graspable_triangle_count(dir.graspable_triangles.size());
    d->mutable_graspable_point_indices()->Reserve(static_cast<int>(dir.graspable_points.size()));
    for (std::uint32_t i : dir.graspable_points) {
      d->add_graspable_point_indices(ToReceivedIndex(received, i));
    }
    if (detail.point_coordinates()) {
      d->mutable_graspable_point_xyz_m()->Reserve(
          static_cast<int>(3 * dir.graspable_points.size()));
      for (std::uint32_t i : dir.graspable_points) {
        const Eigen::Vector3d p = cloud.origin + cloud.points[i];
        d->add_graspable_point_xyz_m(p.x());
        d->add_graspable_point_xyz_m(p.y());
        d->add_graspable_point_xyz_m(p.z());
      }
    }
    if (detail.triangles() || detail.triangle_details()) {
      d->mutable_graspable_triangles()->Reserve(
          static_cast<int>(3 * dir.graspable_triangles.size()));
      for (const GraspableTriangle& t : dir.graspable_triangles) {
        d->add_graspable_triangles(ToReceivedIndex(received, t.triangle[0]));
        d->add_graspable_triangles(ToReceivedIndex(received, t.triangle[1]));
        d->add_graspable_triangles(ToReceivedIndex(received, t.triangle[2]));
      }
    }
    if (detail.triangle_details()) {
      grasp::v1::TriangleDetails* td = d->mutable_triangle_details();
      for (const GraspableTriangle& t : dir.graspable_triangles) {
        const Eigen::Vector3d c = cloud.origin + t.centre;
        td->add_centre_m(c.x());
        td->add_centre_m(c.y());
        td->add_centre_m(c.z());
        td->add_normal(t.normal.x());
        td->add_normal(t.normal.y());
        td->add_normal(t.normal.z());
        td->add_theta_deg(RadToDeg(t.theta_rad));
      }
    }
    d->set_grasp_s(dir.grasp_s);
  }

  if (report.roughness) {
    const RoughnessParameters& p = report.roughness->parameters;
    grasp::v1::Roughness* r = out->mutable_roughness();
    r->set_signal(report.roughness->signal);
    r->set_samples(report.roughness->num_samples);
    r->set_sa_m(p.mean_abs_m);
    r->set_sq_m(p.rms_m);
    r->set_sp_m(p.max_peak_m);
    r->set_sv_m(p.max_valley_m);
    r->set_sz_m(p.max_height_m);
    r->set_ssk(p.skewness);
    r->set_sku(p.kurtosis);
    if (report.prescreen) {
      r->set_rougher_than_test_wall(report.prescreen->rougher_than_test_wall);
      r->set_prescreen_text(report.prescreen->text);
    }
  }
  out->set_roughness_note(report.roughness_note);
  if (report.wall_frame) {
    const WallFrame& f = *report.wall_frame;
    grasp::v1::WallFrame* w = out->mutable_wall_frame();
    ToProto(f.x_axis(), w->mutable_x_axis());
    ToProto(f.y_axis(), w->mutable_y_axis());
    ToProto(f.z_axis(), w->mutable_z_axis());
    ToProto(f.origin, w->mutable_origin_m());
    w->set_rms_residual_m(f.rms_residual_m);
  }
  if (report.resample) {
    const ResampleReport& r = *report.resample;
    grasp::v1::ResampleInfo* info = out->mutable_resample();
    info->set_method(ResampleMethodName(r.method));
    info->set_spacing_m(r.spacing_m);
    info->set_width(static_cast<std::uint32_t>(r.grid_width));
    info->set_height(static_cast<std::uint32_t>(r.grid_height));
    info->set_holes(r.holes);
  }
  if (detail.analysed_cloud()) {
    grasp::v1::PointCloud* c = out->mutable_analysed_cloud();
    ToProto(cloud.origin, c->mutable_origin_m());
    if (received.empty()) {
      c->mutable_xyz_f64()->Reserve(static_cast<int>(3 * cloud.size()));
      for (const Eigen::Vector3d& p : cloud.points) {
        c->add_xyz_f64(p.x());
        c->add_xyz_f64(p.y());
        c->add_xyz_f64(p.z());
      }
    } else {
      // In the numbering of the answer's indices: the points as sent, NaN
      // where one was dropped.
      c->mutable_xyz_f64()->Resize(static_cast<int>(3 * report.input_points),
                                   std::numeric_limits<double>::quiet_NaN());
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        const std::size_t at = 3 * std::size_t{received[i]};
        c->set_xyz_f64(static_cast<int>(at), cloud.points[i].x());
        c->set_xyz_f64(static_cast<int>(at + 1), cloud.points[i].y());
        c->set_xyz_f64(static_cast<int>(at + 2), cloud.points[i].z());
      }
    }
    if (cloud.organized()) {
      c->set_width(static_cast<std::uint32_t>(cloud.width));
      c->set_height(static_cast<std::uint32_t>(cloud.height));
    }
  }

  const AnalysisTimings& t = report.timings;
  grasp::v1::Timings* tp = out->mutable_timings();
  tp->set_wall_frame_s(t.wall_frame_s);
  tp->set_crop_s(t.crop_s);
  tp->set_resample_s(t.resample_s);
  tp->set_neighbours_s(result.summary.contact.neighbours_s);
  tp->set_triangles_s(result.summary.contact.triangles_s);
  tp->set_discriminate_s(t.discriminate_s);
  tp->set_roughness_s(t.roughness_s);
  tp->set_total_s(t.total_s);

  const DiscriminatorOptions& d = options.discriminator;
  grasp::v1::DiscriminatorParams* e = out->mutable_effective();
  e->set_hook_radius_m(d.hook_radius_m);
  e->set_theta_min_deg(RadToDegRoundTrip(d.theta_min_rad));
  for (const Eigen::Vector3d& v : d.drag_directions) ToProto(v, e->add_drag_directions());
  e->set_include_boundary(d.include_boundary);
  if (d.occupancy_cell_m > 0) e->set_occupancy_cell_m(d.occupancy_cell_m);
  e->set_tolerance(d.tolerance);
  if (d.footprint) {
    e->mutable_footprint()->set_x_min_m(d.footprint->x_min);
    e->mutable_footprint()->set_x_max_m(d.footprint->x_max);
    e->mutable_footprint()->set_y_min_m(d.footprint->y_min);
    e->mutable_footprint()->set_y_max_m(d.footprint->y_max);
  }
}

}  // namespace clawplan::api
