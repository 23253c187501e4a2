#include "cli/response_json.h"

namespace clawplan::cli {
namespace {

using nlohmann::json;

json Vec(const grasp::v1::Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json Triple(const google::protobuf::RepeatedField<double>& values, int i) {
  return json::array({values.Get(3 * i), values.Get(3 * i + 1), values.Get(3 * i + 2)});
}

json RoughnessJson(const grasp::v1::Roughness& r, const JsonContext& context) {
  return json{{"kind", "areal"},
              {"signal", r.signal()},
              {"plane_removed", context.roughness_plane_removed},
              {"samples", r.samples()},
              {"Sa_m", r.sa_m()},
              {"Sq_m", r.sq_m()},
              {"Sp_m", r.sp_m()},
              {"Sv_m", r.sv_m()},
              {"Sz_m", r.sz_m()},
              {"Ssk", r.ssk()},
              {"Sku", r.sku()}};
}

json DirectionJson(const grasp::v1::DirectionResult& dir, const JsonContext& context) {
  json triangles = json::array();
  const int num_triangles = dir.graspable_triangles_size() / 3;
  for (int t = 0; t < num_triangles; ++t) {
    triangles.push_back(
        json::array({dir.graspable_triangles(3 * t), dir.graspable_triangles(3 * t + 1),
                     dir.graspable_triangles(3 * t + 2)}));
  }
  std::vector<std::uint32_t> indices(dir.graspable_point_indices().begin(),
                                     dir.graspable_point_indices().end());
  json entry = {{"direction", Vec(dir.direction())},
                {"graspable_point_count", dir.graspable_point_count()},
                {"graspable_triangle_count", dir.graspable_triangle_count()},
                {"graspable_point_indices", std::move(indices)},
                {"graspable_triangles", triangles}};
  if (context.triangle_details) {
    const grasp::v1::TriangleDetails& td = dir.triangle_details();
    json details = json::array();
    const int n = std::min(
        {num_triangles, td.centre_m_size() / 3, td.normal_size() / 3, td.theta_deg_size()});
    for (int t = 0; t < n; ++t) {
      details.push_back({{"vertices", triangles[t]},
                         {"centre_m", Triple(td.centre_m(), t)},
                         {"normal", Triple(td.normal(), t)},
                         {"theta_deg", td.theta_deg(t)}});
    }
    entry["graspable_triangle_details"] = std::move(details);
  }
  return entry;
}

}  // namespace

JsonContext MakeJsonContext(const std::string& input_file, const std::string& input_units,
                            const AnalysisOptions& options, bool triangle_details) {
  JsonContext c;
  c.input_file = input_file;
  c.input_units = input_units;
  c.estimate_wall_frame = options.estimate_wall_frame;
  if (options.resample) c.resample_spacing_m = options.resample->spacing_m;
  c.roughness_plane_removed = options.roughness.remove_plane;
  c.triangle_details = triangle_details;
  return c;
}

json ResponseToJson(const grasp::v1::AnalyzeResponse& response, const JsonContext& context) {
  const grasp::v1::DiscriminatorParams& effective = response.effective();
  json doc;
  doc["input"] = {{"file", context.input_file},
                  {"units", context.input_units},
                  {"points_read", response.points_received()},
                  {"dropped_non_finite_points",
                   context.reader_dropped_non_finite + response.dropped_non_finite_points()}};
  doc["points"] = response.points_analysed();
  doc["parameters"] = {
      {"hook_radius_m", effective.hook_radius_m()},
      {"theta_min_deg", effective.theta_min_deg()},
      {"tolerance", effective.tolerance()},
      {"include_boundary", effective.include_boundary()},
      {"wall_frame", context.estimate_wall_frame},
      {"resample_spacing_m",
       context.resample_spacing_m ? json(*context.resample_spacing_m) : json(nullptr)}};
  if (response.has_wall_frame()) {
    const grasp::v1::WallFrame& f = response.wall_frame();
    doc["wall_frame"] = {{"x_axis", Vec(f.x_axis())},
                         {"y_axis", Vec(f.y_axis())},
                         {"z_axis", Vec(f.z_axis())},
                         {"origin_m", Vec(f.origin_m())},
                         {"rms_residual_m", f.rms_residual_m()}};
  } else {
    doc["wall_frame"] = nullptr;
  }
  if (response.has_resample()) {
    const grasp::v1::ResampleInfo& r = response.resample();
    doc["resample"] = {{"method", r.method()},
                       {"spacing_m", r.spacing_m()},
                       {"width", r.width()},
                       {"height", r.height()},
                       {"holes", r.holes()}};
  } else {
    doc["resample"] = nullptr;
  }
  doc["organized"] =
      response.organized_width() > 0 && response.organized_height() > 0
          ? json{{"width", response.organized_width()}, {"height", response.organized_height()}}
          : json(nullptr);
  doc["contactable_triangle_count"] = response.contactable_triangle_count();
  doc["contact_count"] = response.contact_count();
  doc["boundary_contact_count"] = response.boundary_contact_count();

  json directions = json::array();
  for (const grasp::v1::DirectionResult& dir : response.directions()) {
    directions.push_back(DirectionJson(dir, context));
  }
  doc["directions"] = std::move(directions);

  if (response.has_roughness()) {
    doc["roughness"] = RoughnessJson(response.roughness(), context);
    doc["prescreen"] = {{"rougher_than_test_wall", response.roughness().rougher_than_test_wall()},
                        {"text", response.roughness().prescreen_text()}};
  } else {
    doc["roughness"] = nullptr;
    doc["roughness_note"] = response.roughness_note();
  }

  const grasp::v1::Timings& t = response.timings();
  json grasp = json::array();
  for (const grasp::v1::DirectionResult& dir : response.directions())
    grasp.push_back(dir.grasp_s());
  doc["timing_s"] = {{"wall_frame", t.wall_frame_s()},
                     {"crop", t.crop_s()},
                     {"resample", t.resample_s()},
                     {"neighbours", t.neighbours_s()},
                     {"triangles", t.triangles_s()},
                     {"grasp", std::move(grasp)},
                     {"discriminate", t.discriminate_s()},
                     {"roughness", t.roughness_s()},
                     {"total", t.total_s()}};
  doc["stats"] = {{"threads", response.threads()},
                  {"neighbour_pairs", response.stats().neighbour_pairs()},
                  {"surviving_edges", response.stats().surviving_edges()},
                  {"candidate_triangles", response.stats().candidate_triangles()}};
  return doc;
}

}  // namespace clawplan::cli
