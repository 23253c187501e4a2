// Helpers of the grasp_server tests: channels and stubs to a ServerProcess,
// generic calls to the health and reflection services (their .proto files
// are not installed by Debian's gRPC, so the few bytes are written by hand),
// a throwaway PKI made with the openssl command, and the server's CPU time.
#pragma once

#include <grpcpp/grpcpp.h>
#include <sys/types.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "core/pipeline/analysis.h"
#include "core/point_patch.h"
#include "grasp/v1/grasp.grpc.pb.h"

namespace clawplan::testing {

// The grasp_server binary under test (CMake passes its path).
const std::string& ServerBinary();

// A plaintext channel to `address` without message size limits.
std::shared_ptr<grpc::Channel> PlainChannel(const std::string& address);

// A TLS channel trusting `ca_pem`; with `cert_pem`/`key_pem` it presents
// that client certificate.
std::shared_ptr<grpc::Channel> TlsChannel(const std::string& address, const std::string& ca_pem,
                                          const std::string& cert_pem = "",
                                          const std::string& key_pem = "");

std::unique_ptr<grasp::v1::GraspPlanner::Stub> Stub(const std::shared_ptr<grpc::Channel>& c);

// Sets a deadline `timeout` from now on `context`.
void SetTimeout(grpc::ClientContext& context, std::chrono::milliseconds timeout);

// grpc.health.v1.Health/Check for `service` ("" = the whole server): the
// ServingStatus number (1 SERVING, 2 NOT_SERVING) or nullopt when the call
// failed (`status` receives why).
std::optional<int> HealthCheck(const std::shared_ptr<grpc::Channel>& channel,
                               const std::string& service = "", grpc::Status* status = nullptr);

// grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo with one
// list_services request: the raw bytes of the answer ("" on failure), in
// which the service names appear verbatim.
std::string ReflectionListServices(const std::shared_ptr<grpc::Channel>& channel);

// utime + stime of `pid`, seconds (from /proc/PID/stat); negative on error.
double ProcessCpuSeconds(pid_t pid);

// A seeded Gaussian rough wall, nx x ny, 4 µm grid (the paper's scale).
PointPatch RoughWall(std::size_t nx, std::size_t ny, std::uint64_t seed = 7);

// The request the client library would send for `patch` with `options`.
grasp::v1::AnalyzeRequest RequestFor(const PointPatch& patch, const AnalysisOptions& options,
                                     const grasp::v1::ResultDetail& detail = {});

// What the server must answer: RunAnalysis + EncodeAnalyzeResponse in
// process. Empty optional if the analysis fails.
std::optional<grasp::v1::AnalyzeResponse> LocalAnswer(const PointPatch& patch,
                                                      const AnalysisOptions& options,
                                                      const grasp::v1::ResultDetail& detail = {});

// Drops what legitimately differs between two runs: timings, per
// direction grasp_s, the thread count.
void ClearRunDependentFields(grasp::v1::AnalyzeResponse& response);

// A temporary directory removed (with its files) on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

std::string ReadFile(const std::string& path);
void WriteFile(const std::string& path, const std::string& content);

// PEM files of a throwaway CA, a server certificate for 127.0.0.1 and
// localhost (subjectAltName) and a client certificate, both signed by the
// CA, made with the openssl command in `dir`. error() is non-empty when
// openssl is missing or failed.
struct TestPki {
  std::string ca_cert, server_cert, server_key, client_cert, client_key;  // paths
  std::string error;
};
TestPki MakeTestPki(const std::string& dir);

// Runs `command` with /bin/sh; returns the exit code (-1 if it did not
// exit normally) and, in `output`, what it wrote to stdout and stderr.
int RunShell(const std::string& command, std::string* output = nullptr);

}  // namespace clawplan::testing
