#include "cli/analyze_outputs.h"

#include <cstdio>
#include <string>
#include <vector>

#include "clawplan/io/scan_reader.h"
#include "clawplan/number_text.h"
#include "clawplan/roughness/roughness.h"
#include "cli/output/graspability_ply.h"
#include "cli/output/graspability_svg.h"
#include "cli/response_json.h"
#include "cli/text_output.h"

namespace clawplan::cli {
namespace {

std::string Micro(double metres) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g µm", metres * 1e6);
  return buf;
}

void PrintSummary(const std::string& file, const std::string& units, std::size_t reader_dropped,
                  const grasp::v1::AnalyzeResponse& r) {
  const grasp::v1::DiscriminatorParams& d = r.effective();
  std::printf("clawplan analyze: %s\n", file.c_str());
  const unsigned long long dropped = reader_dropped + r.dropped_non_finite_points();
  const std::string dropped_text =
      dropped > 0 ? ", " + std::to_string(dropped) + " non-finite dropped" : "";
  std::printf("  points read %llu (units %s)%s, analysed %llu%s%s\n",
              static_cast<unsigned long long>(r.points_received()), units.c_str(),
              dropped_text.c_str(), static_cast<unsigned long long>(r.points_analysed()),
              r.has_wall_frame() ? ", in the fitted wall frame" : "",
              r.has_resample() ? ", after resampling" : "");
  if (r.has_resample()) {
    std::printf("  resampled: %s grid %u x %u at %s, %llu holes\n", r.resample().method().c_str(),
                r.resample().width(), r.resample().height(),
                Micro(r.resample().spacing_m()).c_str(),
                static_cast<unsigned long long>(r.resample().holes()));
  }
  std::printf("  hook radius %s, theta_min %.4g deg\n", Micro(d.hook_radius_m()).c_str(),
              d.theta_min_deg());
  std::printf(
      "  contactable triangles %llu (contacts %llu, boundary contacts %llu excluded)\n",
      static_cast<unsigned long long>(r.contactable_triangle_count()),
      static_cast<unsigned long long>(r.contact_count()),
      static_cast<unsigned long long>(d.include_boundary() ? 0 : r.boundary_contact_count()));
  for (const grasp::v1::DirectionResult& dir : r.directions()) {
    const double share =
        r.points_analysed() == 0 ? 0 : 100.0 * dir.graspable_point_count() / r.points_analysed();
    std::printf("  drag (%+.3g, %+.3g, %+.3g): %llu graspable points (%.2f%%), %llu triangles\n",
                dir.direction().x(), dir.direction().y(), dir.direction().z(),
                static_cast<unsigned long long>(dir.graspable_point_count()), share,
                static_cast<unsigned long long>(dir.graspable_triangle_count()));
  }
  if (r.has_roughness()) {
    const grasp::v1::Roughness& g = r.roughness();
    RoughnessReport report;
    report.kind = RoughnessKind::kAreal;
    report.signal = g.signal();
    report.plane_removed = RoughnessOptions().remove_plane;
    report.num_samples = g.samples();
    report.parameters = {g.sa_m(), g.sq_m(), g.sp_m(), g.sv_m(), g.sz_m(), g.ssk(), g.sku()};
    report.flat = g.sq_m() == 0;
    std::printf("  roughness: %s\n", report.BriefReport().c_str());
    std::printf("  pre-screen: %s\n", g.prescreen_text().c_str());
  } else {
    std::printf("  roughness: %s\n", r.roughness_note().c_str());
  }
  std::printf("  time %.3f s (discriminator %.3f s on %u threads", r.timings().total_s(),
              r.timings().discriminate_s(), r.threads());
  // Only a server queues; an in-process run reports no queue time.
  if (r.timings().queue_s() > 0) std::printf("; server queue %.3f s", r.timings().queue_s());
  std::printf(")\n");
}

}  // namespace

PointPatch AnalysedCloud(const grasp::v1::PointCloud& c, const std::string& file) {
  PointPatch analysed;
  analysed.origin = {c.origin_m().x(), c.origin_m().y(), c.origin_m().z()};
  analysed.points.resize(static_cast<std::size_t>(c.xyz_f64_size()) / 3);
  for (std::size_t i = 0; i < analysed.points.size(); ++i) {
    analysed.points[i] = {c.xyz_f64(3 * i), c.xyz_f64(3 * i + 1), c.xyz_f64(3 * i + 2)};
  }
  analysed.width = c.width();
  analysed.height = c.height();
  analysed.source = file;
  return analysed;
}


void AddAnalyzeOutputFlags(flags::FlagParser& f) {
  f.AddValue("json", "OUT", "write the JSON report to OUT ('-' for standard output)");
  f.AddSwitch("triangle-details",
              "add centre, normal and theta of each graspable triangle to the JSON");
  f.AddValue("dump-points", "OUT.xyz", "write the cloud actually analysed (analysis order) as XYZ");
  f.AddValue("svg", "OUT.svg",
             "top view coloured by height, graspable points marked per direction");
  f.AddValue("ply", "OUT.ply",
             "the analysed cloud with graspable points coloured (CloudCompare, MeshLab)");
  f.AddSwitch("quiet", "print nothing but errors");
}

grasp::v1::ResultDetail DetailForOutputs(const flags::FlagParser& flags) {
  grasp::v1::ResultDetail detail;
  detail.set_triangles(true);  // the JSON lists the graspable triangles
  detail.set_triangle_details(flags.Has("triangle-details"));
  detail.set_analysed_cloud(flags.Has("dump-points") || flags.Has("svg") || flags.Has("ply"));
  return detail;
}

Status EmitAnalyzeOutputs(const flags::FlagParser& flags, const std::string& file,
                          const AnalysisConfig& config,
                          const grasp::v1::AnalyzeResponse& response) {
  if (flags.Has("dump-points") || flags.Has("svg") || flags.Has("ply")) {
    const PointPatch analysed = AnalysedCloud(response.analysed_cloud(), file);
    if (auto out = flags.Get("dump-points")) CLAWPLAN_RETURN_IF_ERROR(WriteXyz(*out, analysed));
    std::vector<DirectionPoints> sets;
    for (const grasp::v1::DirectionResult& d : response.directions()) {
      sets.push_back({{d.direction().x(), d.direction().y(), d.direction().z()},
                      {d.graspable_point_indices().begin(), d.graspable_point_indices().end()}});
    }
    if (auto out = flags.Get("svg")) {
      SvgOptions svg;
      svg.title = "r = " + MicrometreText(response.effective().hook_radius_m()) + ", theta_min " +
                  NumberText(response.effective().theta_min_deg()) + " deg";
      CLAWPLAN_RETURN_IF_ERROR(WriteGraspabilitySvg(*out, analysed, sets, svg));
    }
    if (auto out = flags.Get("ply")) {
      CLAWPLAN_RETURN_IF_ERROR(WriteGraspabilityPly(*out, analysed, sets));
    }
  }
  if (auto out = flags.Get("json")) {
    JsonContext context =
        MakeJsonContext(file, config.units_name, config.analysis, flags.Has("triangle-details"));
    context.reader_dropped_non_finite = config.dropped_non_finite;
    CLAWPLAN_RETURN_IF_ERROR(
        WriteTextOutput(*out, ResponseToJson(response, context).dump(1) + "\n"));
  }
  if (!flags.Has("quiet") && flags.Get("json").value_or("") != "-") {
    PrintSummary(file, config.units_name, config.dropped_non_finite, response);
  }
  return Status::Ok();
}

}  // namespace clawplan::cli
