// Helpers of the client tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/pipeline/analysis.h"
#include "core/point_patch.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::testing {

// "127.0.0.1:PORT" of a loopback port nothing listens on (bound, then
// released).
std::string UnusedLoopbackAddress();

// A seeded Gaussian rough wall, nx x ny at 4 µm.
PointPatch Wall(std::size_t nx, std::size_t ny, std::uint64_t seed = 3);

// The request for `patch` with default options (+ `detail`).
grasp::v1::AnalyzeRequest WallRequest(const PointPatch& patch,
                                      const grasp::v1::ResultDetail& detail = {});

// A throwaway certificate authority, a server certificate for 127.0.0.1 /
// localhost and a client certificate, made with the openssl command in
// `dir`. `error` is empty on success.
struct TestCertificates {
  std::string ca_cert, server_cert, server_key, client_cert, client_key;
  std::string error;
};
TestCertificates MakeTestCertificates(const std::string& dir);

// `response` without its timings (Timings and each direction's grasp_s),
// for comparing two answers to the same request.
grasp::v1::AnalyzeResponse WithoutTimings(grasp::v1::AnalyzeResponse response);

}  // namespace clawplan::testing
