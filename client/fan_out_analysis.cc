#include "clawplan/client/fan_out_analysis.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "api/tile_codec.h"
#include "clawplan/tiling/tiled_discriminator.h"

namespace clawplan::client {
namespace {

// The fanned-out contact search: FindContactsFn over the servers.
class TileFanOut {
 public:
  TileFanOut(PlannerClient& client, const Eigen::Vector3d& origin, const FanOutOptions& fan_out,
             FanOutSummary& summary)
      : client_(client), origin_(origin), fan_out_(fan_out), summary_(summary) {}

  Result<ContactSet> operator()(PointsView points, const DiscriminatorOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    TilingOptions tiling;
    tiling.target_tile_points = fan_out_.tile_points;
    Result<TilePlan> planned = PlanTiles(points, options, tiling);
    if (!planned.ok()) return planned.status();
    const TilePlan& plan = *planned;

    const std::vector<int> run = TilesToRun(plan);
    summary_.tiles = static_cast<int>(run.size());
    summary_.halo_m = plan.layout.halo;
    for (int t : run) summary_.tile_points += plan.tiles[t].global.size();

    std::mutex summary_mutex;
    auto work = [&](std::size_t k, int t) -> Result<ContactSet> {
      if (options.should_stop && options.should_stop()) {
        return Cancelled("stopped before tile " + std::to_string(k + 1));
      }
      const grasp::v1::AnalyzeRequest request = api::EncodeTileRequest(points, origin_, plan, t);
      CallInfo info;
      Result<grasp::v1::AnalyzeResponse> response = client_.Analyze(request, &info);
      const std::string which = "tile " + std::to_string(k + 1) + " of " +
                                std::to_string(run.size()) +
                                (info.peer.empty() ? "" : " (" + info.peer + ")") + ": ";
      Result<ContactSet> contacts =
          response.ok()
              ? api::DecodeTileContacts(response->tile_contacts(), plan.tiles[t].global.size())
              : Result<ContactSet>(response.status());
      {
        std::lock_guard<std::mutex> lock(summary_mutex);
        summary_.retries += std::max(0, info.attempts - 1);
        if (response.ok()) ++summary_.tiles_by_server[info.peer];
      }
      if (!contacts.ok()) {
        return Status(contacts.status().code(), which + contacts.status().message());
      }
      return contacts;
    };
    Result<ContactSet> merged = RunTiles(plan, run, fan_out_.max_in_flight, work, points.size());
    if (!merged.ok()) return merged.status();
    summary_.contacts_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return merged;
  }

 private:
  PlannerClient& client_;
  const Eigen::Vector3d origin_;
  const FanOutOptions fan_out_;
  FanOutSummary& summary_;
};

}  // namespace

Result<AnalysisReport> FanOutAnalysis(PlannerClient& client, PointPatch patch,
                                      const AnalysisOptions& options, const FanOutOptions& fan_out,
                                      FanOutSummary* summary) {
  if (fan_out.tile_points < 1000) {
    return InvalidArgument("fan-out: tile_points must be >= 1000, got " +
                           std::to_string(fan_out.tile_points));
  }
  if (fan_out.max_in_flight < 1 || fan_out.max_in_flight > 1024) {
    return InvalidArgument("fan-out: max_in_flight must be in [1, 1024], got " +
                           std::to_string(fan_out.max_in_flight));
  }
  if (options.find_contacts) {
    return InvalidArgument("fan-out: options.find_contacts must be unset");
  }
  FanOutSummary scratch;
  FanOutSummary& s = summary != nullptr ? *summary : scratch;
  s = FanOutSummary{};
  AnalysisOptions fanned = options;
  // The origin after the wall frame / crop / resample is the analysed
  // cloud's; the tiles carry it only for the servers' logs (they compute on
  // relative coordinates, as sent).
  fanned.find_contacts = TileFanOut(client, patch.origin, fan_out, s);
  return RunAnalysis(std::move(patch), fanned);
}

}  // namespace clawplan::client
