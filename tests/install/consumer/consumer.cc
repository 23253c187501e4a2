// Uses the installed public headers only: a synthetic wall analysed by the
// core in process, and a client of the planner (no server: Connect only
// validates its options).
#include <cstdio>

#include "clawplan/client/planner_client.h"
#include "clawplan/pipeline/analysis.h"
#include "clawplan/synth/synthetic_wall.h"
#include "clawplan/units.h"

int main() {
  using namespace clawplan;
  RoughWallOptions wall;
  wall.nx = 30;
  wall.ny = 30;
  wall.seed = 7;
  const PointPatch patch = MakeGaussianRoughWall(wall);
  AnalysisOptions options;
  options.discriminator.hook_radius_m = 10e-6;
  options.discriminator.theta_min_rad = DegToRad(40);
  Result<AnalysisReport> result = RunAnalysis(patch, options);
  if (!result.ok()) {
    std::fprintf(stderr, "analysis: %s\n", result.status().ToString().c_str());
    return 1;
  }
  client::ClientOptions client_options;
  client_options.address = "127.0.0.1:1";
  Result<std::unique_ptr<client::PlannerClient>> client =
      client::PlannerClient::Connect(client_options);
  if (!client.ok()) {
    std::fprintf(stderr, "client: %s\n", client.status().ToString().c_str());
    return 1;
  }
  std::printf("consumer: %zu points, %zu contactable triangles, %zu graspable points\n",
              patch.size(), result->discrimination.summary.contactable_triangles,
              result->discrimination.directions.front().graspable_points.size());
  return result->discrimination.summary.contactable_triangles > 0 ? 0 : 1;
}
