#include "cli/json_report.h"

#include "core/units.h"

namespace clawplan::cli {
namespace {

using nlohmann::json;

json Vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json RoughnessJson(const RoughnessReport& r) {
  const RoughnessParameters& p = r.parameters;
  return json{{"kind", "areal"},
              {"signal", r.signal},
              {"plane_removed", r.plane_removed},
              {"samples", r.num_samples},
              {"Sa_m", p.mean_abs_m},
              {"Sq_m", p.rms_m},
              {"Sp_m", p.max_peak_m},
              {"Sv_m", p.max_valley_m},
              {"Sz_m", p.max_height_m},
              {"Ssk", p.skewness},
              {"Sku", p.kurtosis}};
}

}  // namespace

json AnalysisToJson(const AnalysisReport& report, const AnalysisOptions& options,
                    const JsonReportOptions& json_options) {
  const DiscriminatorOptions& d = options.discriminator;
  const DiscriminatorResult& result = report.discrimination;
  json doc;
  doc["input"] = {{"file", json_options.input_file},
                  {"units", json_options.input_units},
                  {"points_read", report.input_points}};
  doc["points"] = report.analysed.size();
  doc["parameters"] = {{"hook_radius_m", d.hook_radius_m},
                       {"theta_min_deg", RadToDeg(d.theta_min_rad)},
                       {"tolerance", d.tolerance},
                       {"include_boundary", d.include_boundary},
                       {"wall_frame", options.estimate_wall_frame},
                       {"resample_spacing_m",
                        options.resample ? json(options.resample->spacing_m) : json(nullptr)}};
  if (report.wall_frame) {
    const WallFrame& f = *report.wall_frame;
    doc["wall_frame"] = {{"x_axis", Vec(f.x_axis())},
                         {"y_axis", Vec(f.y_axis())},
                         {"z_axis", Vec(f.z_axis())},
                         {"origin_m", Vec(f.origin)},
                         {"rms_residual_m", f.rms_residual_m}};
  } else {
    doc["wall_frame"] = nullptr;
  }
  if (report.resample) {
    const ResampleReport& r = *report.resample;
    doc["resample"] = {{"method", ResampleMethodName(r.method)},
                       {"spacing_m", r.spacing_m},
                       {"width", r.grid_width},
                       {"height", r.grid_height},
                       {"holes", r.holes}};
  } else {
    doc["resample"] = nullptr;
  }
  doc["organized"] = report.analysed.organized()
                         ? json{{"width", report.analysed.width},
                                {"height", report.analysed.height}}
                         : json(nullptr);
  doc["contactable_triangle_count"] = result.summary.contactable_triangles;
  doc["contact_count"] = result.summary.contacts;
  doc["boundary_contact_count"] = result.summary.contact.boundary_contacts;

  json directions = json::array();
  for (const DirectionResult& dir : result.directions) {
    json triangles = json::array();
    for (const GraspableTriangle& t : dir.graspable_triangles) {
      triangles.push_back(json::array({t.triangle[0], t.triangle[1], t.triangle[2]}));
    }
    json entry = {{"direction", Vec(dir.direction)},
                  {"graspable_point_count", dir.graspable_points.size()},
                  {"graspable_triangle_count", dir.graspable_triangles.size()},
                  {"graspable_point_indices", dir.graspable_points},
                  {"graspable_triangles", std::move(triangles)}};
    if (json_options.triangle_details) {
      json details = json::array();
      for (const GraspableTriangle& t : dir.graspable_triangles) {
        details.push_back({{"vertices", json::array({t.triangle[0], t.triangle[1], t.triangle[2]})},
                           {"centre_m", Vec(report.analysed.origin + t.centre)},
                           {"normal", Vec(t.normal)},
                           {"theta_deg", RadToDeg(t.theta_rad)}});
      }
      entry["graspable_triangle_details"] = std::move(details);
    }
    directions.push_back(std::move(entry));
  }
  doc["directions"] = std::move(directions);

  if (report.roughness) {
    doc["roughness"] = RoughnessJson(*report.roughness);
    doc["prescreen"] = {{"rougher_than_test_wall", report.prescreen->rougher_than_test_wall},
                        {"text", report.prescreen->text}};
  } else {
    doc["roughness"] = nullptr;
    doc["roughness_note"] = report.roughness_note;
  }

  const ContactStats& s = result.summary.contact;
  json grasp = json::array();
  for (const DirectionResult& dir : result.directions) grasp.push_back(dir.grasp_s);
  doc["timing_s"] = {{"wall_frame", report.timings.wall_frame_s},
                     {"crop", report.timings.crop_s},
                     {"resample", report.timings.resample_s},
                     {"neighbours", s.neighbours_s},
                     {"triangles", s.triangles_s},
                     {"grasp", std::move(grasp)},
                     {"discriminate", report.timings.discriminate_s},
                     {"roughness", report.timings.roughness_s},
                     {"total", report.timings.total_s}};
  doc["stats"] = {{"threads", s.threads},
                  {"neighbour_pairs", s.neighbour_pairs},
                  {"surviving_edges", s.surviving_edges},
                  {"candidate_triangles", s.candidate_triangles}};
  return doc;
}

}  // namespace clawplan::cli
