// `grasp_client bench --server HOST:PORT --clients N --requests M --points P`:
// load test. Generates a seeded Gaussian rough wall of about P points
// (a square grid at 4 µm, MakeGaussianRoughWall), then N client threads,
// each with its own connection, send M Analyze requests of it one after
// the other. Prints the throughput, latency percentiles (p50/p95/p99 of the
// requests answered OK, nearest rank) and the count of answers per status
// code. Retries are off by default (--attempts 1) so that the counts show
// what the server answered. Exit 0 when at least one request succeeded,
// else the exit code of the first failure.
#pragma once

#include <string>
#include <vector>

namespace clawplan::cli {

int RunBenchCommand(const std::vector<std::string>& args);

}  // namespace clawplan::cli
