#include "clawplan/pipeline/fine_patches.h"

#include "clawplan/frame/wall_frame.h"

namespace clawplan {

Status PlaceFinePatches(const AnalysisReport& report, std::vector<NamedFinePatch>& patches) {
  for (std::size_t k = 0; k < patches.size(); ++k) {
    NamedFinePatch& fp = patches[k];
    const std::string label = "fine_patches[" + std::to_string(k) + "]" +
                              (fp.name.empty() ? "" : " ('" + fp.name + "')");
    if (!fp.patch.origin.allFinite()) {
      return InvalidArgument(label + ": origin must be finite");
    }
    for (std::size_t i = 0; i < fp.patch.size(); ++i) {
      if (!fp.patch.points[i].allFinite()) {
        return InvalidArgument(label + ": points[" + std::to_string(i) + "] is not finite");
      }
    }
    if (report.wall_frame) {
      Status s = ApplyWallFrame(*report.wall_frame, fp.patch);
      if (!s.ok()) return Status(s.code(), label + ": " + s.message());
    }
    const Eigen::Vector3d shift = fp.patch.origin - report.analysed.origin;
    for (Eigen::Vector3d& p : fp.patch.points) p += shift;
    fp.patch.origin = report.analysed.origin;
  }
  return Status::Ok();
}

PlanningScene MakePlanningScene(const AnalysisReport& report,
                                const std::vector<NamedFinePatch>& patches, bool reuse_contacts) {
  PlanningScene scene;
  scene.claw_scale = report.analysed.points;
  if (reuse_contacts) scene.claw_scale_contacts = &report.discrimination.contacts;
  for (const NamedFinePatch& fp : patches) scene.fine_patches.push_back({fp.name, fp.patch.points});
  return scene;
}

}  // namespace clawplan
