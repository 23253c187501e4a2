// FanOutAnalysis: one large scan analysed by several grasp_servers at once,
// with exactly the answer one server gives for the whole scan.
//
//   ClientOptions co;
//   co.address = "ipv4:10.0.0.5:50051,10.0.0.6:50051,10.0.0.7:50051";
//   // or "dns:///grasp-planner-headless.lab.svc:50051" (Kubernetes)
//   co.load_balancing = "round_robin";
//   auto client = PlannerClient::Connect(co);
//   FanOutSummary summary;
//   Result<AnalysisReport> report =
//       FanOutAnalysis(**client, std::move(patch), analysis_options, {}, &summary);
//   api::EncodeAnalyzeResponse(*report, analysis_options, detail, &response);
//
// How: the pipeline (RunAnalysis) runs here, and only its heavy step, the
// contact search (spec steps 1-6), is spread: the analysed cloud is split
// into exact tiles (PlanTiles: halo >= 2r(1+tol), one owner per triangle),
// each tile goes to a server as an Analyze call with TileSpec, the servers
// answer their owned contacts, and MergeOwnedContacts joins them. Wall
// frame, crop, resample, the grasp test per direction and roughness are the
// same code as on a server, on the same numbers (coordinates travel as
// doubles), so the report equals RunAnalysis on one machine apart from
// timings and the work counters (sums over tiles, halos included).
//
// Failures: each tile call has the client's deadline and retries
// (UNAVAILABLE, a busy server's RESOURCE_EXHAUSTED; see client_options.h); with
// round_robin a retry goes to another server that is up, so killing one
// server mid-run costs its tiles one retry. A tile that still fails fails
// the whole analysis with its status, prefixed "tile K of N: " (no partial
// answer is ever returned); a malformed server answer is DATA_LOSS.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "clawplan/client/planner_client.h"
#include "clawplan/pipeline/analysis.h"
#include "clawplan/point_patch.h"
#include "clawplan/status.h"

namespace clawplan::client {

struct FanOutOptions {
  // Points per tile, about (TilingOptions::target_tile_points, >= 1000).
  // Clouds of at most this many points go to one server as one tile.
  std::size_t tile_points = 100'000;
  // Tile calls in flight at once (>= 1); a few per server keeps them busy.
  int max_in_flight = 6;
};

struct FanOutSummary {
  int tiles = 0;                // tiles sent (those with core points)
  std::size_t tile_points = 0;  // points sent, halos included
  double halo_m = 0;
  std::uint64_t retries = 0;  // tile attempts beyond the first
  // Tiles answered per server (CallInfo::peer).
  std::map<std::string, int> tiles_by_server;
  double contacts_s = 0;  // wall time of the fanned-out step
};

// RunAnalysis(patch, options) with the contact search fanned out over the
// servers behind `client` (see above). options.find_contacts must be unset.
// Errors: RunAnalysis's (INVALID_ARGUMENT for bad options, naming the
// field, ...), INVALID_ARGUMENT for bad fan-out options, and a tile call's
// error as described above.
Result<AnalysisReport> FanOutAnalysis(PlannerClient& client, PointPatch patch,
                                      const AnalysisOptions& options, const FanOutOptions& fan_out,
                                      FanOutSummary* summary = nullptr);

}  // namespace clawplan::client
