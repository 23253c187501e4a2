#include "clawplan/pipeline/analysis.h"

#include <chrono>
#include <string>

#include "clawplan/finite_points.h"

namespace clawplan {
namespace {

class Stopwatch {
 public:
  double Lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

Status NeedThreePoints(const PointPatch& patch, const char* stage) {
  if (patch.size() >= 3) return Status::Ok();
  return InvalidArgument("the cloud " + std::string(stage) + " has " +
                         std::to_string(patch.size()) +
                         " points; the discriminator needs at least 3");
}

}  // namespace

Result<AnalysisReport> RunAnalysis(PointPatch patch, const AnalysisOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  CLAWPLAN_RETURN_IF_ERROR(ValidateDiscriminatorOptions(options.discriminator));
  AnalysisReport report;
  report.input_points = patch.size();
  CLAWPLAN_RETURN_IF_ERROR(NeedThreePoints(patch, "as given"));
  Stopwatch watch;

  if (options.drop_non_finite) {
    Result<FiniteSubset> kept = DropNonFinitePoints(patch);
    if (!kept.ok()) return kept.status();
    report.dropped_non_finite = kept->dropped();
    CLAWPLAN_RETURN_IF_ERROR(NeedThreePoints(patch, "after dropping non-finite points"));
    if (kept->dropped() > 0 && !options.crop && !options.resample) {
      report.received_index = std::move(kept->kept);
    }
  }

  if (options.estimate_wall_frame) {
    Result<WallFrame> frame = EstimateWallFrame(patch, options.wall_frame);
    if (!frame.ok()) return frame.status();
    CLAWPLAN_RETURN_IF_ERROR(ApplyWallFrame(*frame, patch));
    report.wall_frame = *frame;
  }
  report.timings.wall_frame_s = watch.Lap();

  if (options.crop) {
    Result<PointPatch> cropped = CropToRect(patch, *options.crop);
    if (!cropped.ok()) return cropped.status();
    patch = std::move(cropped).value();
    CLAWPLAN_RETURN_IF_ERROR(NeedThreePoints(patch, "after cropping"));
  }
  report.timings.crop_s = watch.Lap();

  if (options.resample) {
    ResampleOptions resample = *options.resample;
    resample.crop.reset();
    ResampleReport resample_report;
    Result<PointPatch> grid = Resample(patch, resample, &resample_report);
    if (!grid.ok()) return grid.status();
    patch = std::move(grid).value();
    report.resample = resample_report;
    CLAWPLAN_RETURN_IF_ERROR(NeedThreePoints(patch, "after resampling"));
  }
  report.timings.resample_s = watch.Lap();

  if (options.max_points > 0 && patch.size() > options.max_points) {
    return ResourceExhausted("the cloud to analyse has " + std::to_string(patch.size()) +
                             " points, more than the limit of " +
                             std::to_string(options.max_points));
  }

  Result<DiscriminatorResult> result =
      options.find_contacts
          ? DiscriminateWith(options.find_contacts, patch.points, options.discriminator)
          : Discriminate(patch.points, options.discriminator);
  if (!result.ok()) return result.status();
  report.discrimination = std::move(result).value();
  report.timings.discriminate_s = watch.Lap();

  if (options.compute_roughness) {
    Result<RoughnessReport> roughness = ComputeArealRoughness(patch, options.roughness);
    if (roughness.ok()) {
      report.prescreen = PrescreenAttachment(*roughness);
      report.roughness = std::move(roughness).value();
    } else {
      report.roughness_note = roughness.status().message();
    }
  } else {
    report.roughness_note = "not computed (disabled)";
  }
  report.timings.roughness_s = watch.Lap();

  report.analysed = std::move(patch);
  report.timings.total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace clawplan
