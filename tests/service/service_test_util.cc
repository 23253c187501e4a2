#include "service_test_util.h"

#include <grpcpp/generic/generic_stub.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "api/request_codec.h"
#include "api/response_codec.h"
#include "core/synth/synthetic_wall.h"

namespace clawplan::testing {
namespace {

grpc::ByteBuffer BufferOf(const std::string& bytes) {
  grpc::Slice slice(bytes);
  return grpc::ByteBuffer(&slice, 1);
}

std::string StringOf(const grpc::ByteBuffer& buffer) {
  std::vector<grpc::Slice> slices;
  if (!buffer.Dump(&slices).ok()) return "";
  std::string out;
  for (const grpc::Slice& s : slices)
    out.append(reinterpret_cast<const char*>(s.begin()), s.size());
  return out;
}

// Waits for the completion of `tag` on `cq`; false if the operation failed.
bool Await(grpc::CompletionQueue& cq, void* tag) {
  void* got = nullptr;
  bool ok = false;
  if (!cq.Next(&got, &ok)) return false;
  return got == tag && ok;
}

}  // namespace

const std::string& ServerBinary() {
  static const std::string path = CLAWPLAN_GRASP_SERVER;
  return path;
}

std::shared_ptr<grpc::Channel> PlainChannel(const std::string& address) {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(-1);
  args.SetMaxSendMessageSize(-1);
  return grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args);
}

std::shared_ptr<grpc::Channel> TlsChannel(const std::string& address, const std::string& ca_pem,
                                          const std::string& cert_pem, const std::string& key_pem) {
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = ca_pem;
  ssl.pem_cert_chain = cert_pem;
  ssl.pem_private_key = key_pem;
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(-1);
  args.SetMaxSendMessageSize(-1);
  return grpc::CreateCustomChannel(address, grpc::SslCredentials(ssl), args);
}

std::unique_ptr<grasp::v1::GraspPlanner::Stub> Stub(const std::shared_ptr<grpc::Channel>& c) {
  return grasp::v1::GraspPlanner::NewStub(c);
}

void SetTimeout(grpc::ClientContext& context, std::chrono::milliseconds timeout) {
  context.set_deadline(std::chrono::system_clock::now() + timeout);
}

std::optional<int> HealthCheck(const std::shared_ptr<grpc::Channel>& channel,
                               const std::string& service, grpc::Status* status) {
  // HealthCheckRequest { string service = 1; } -> HealthCheckResponse
  // { ServingStatus status = 1; }: tag 0x0a + length + name, and 0x08 + varint.
  std::string request;
  if (!service.empty()) {
    request.push_back('\x0a');
    request.push_back(static_cast<char>(service.size()));  // names < 128 bytes
    request += service;
  }
  grpc::GenericStub stub(channel);
  grpc::CompletionQueue cq;
  grpc::ClientContext context;
  SetTimeout(context, std::chrono::seconds(5));
  grpc::ByteBuffer response;
  grpc::Status call_status;
  auto call =
      stub.PrepareUnaryCall(&context, "/grpc.health.v1.Health/Check", BufferOf(request), &cq);
  call->StartCall();
  call->Finish(&response, &call_status, reinterpret_cast<void*>(1));
  const bool done = Await(cq, reinterpret_cast<void*>(1));
  cq.Shutdown();
  if (status != nullptr) *status = call_status;
  if (!done || !call_status.ok()) return std::nullopt;
  const std::string bytes = StringOf(response);
  if (bytes.empty()) return 0;  // UNKNOWN is the proto3 default
  if (bytes.size() == 2 && bytes[0] == '\x08') return static_cast<unsigned char>(bytes[1]);
  return std::nullopt;
}

std::string ReflectionListServices(const std::shared_ptr<grpc::Channel>& channel) {
  // ServerReflectionRequest { string list_services = 7; }: tag 0x3a, "*".
  const std::string request = std::string("\x3a\x01*", 3);
  grpc::GenericStub stub(channel);
  grpc::CompletionQueue cq;
  grpc::ClientContext context;
  SetTimeout(context, std::chrono::seconds(5));
  void* const tag = reinterpret_cast<void*>(1);
  auto call = stub.PrepareCall(
      &context, "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo", &cq);
  std::string answer;
  call->StartCall(tag);
  if (Await(cq, tag)) {
    call->Write(BufferOf(request), tag);
    if (Await(cq, tag)) {
      grpc::ByteBuffer response;
      call->Read(&response, tag);
      if (Await(cq, tag)) answer = StringOf(response);
      call->WritesDone(tag);
      Await(cq, tag);
    }
  }
  grpc::Status status;
  call->Finish(&status, tag);
  Await(cq, tag);
  cq.Shutdown();
  void* ignored_tag;
  bool ignored_ok;
  while (cq.Next(&ignored_tag, &ignored_ok)) {
  }
  return answer;
}

double ProcessCpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t paren = stat.rfind(')');
  if (paren == std::string::npos) return -1;
  std::istringstream fields(stat.substr(paren + 2));
  // After "pid (comm) ": state is field 3; utime and stime are 14 and 15.
  std::string field;
  long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i == 14) utime = std::stoll(field);
    if (i == 15) stime = std::stoll(field);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

PointPatch RoughWall(std::size_t nx, std::size_t ny, std::uint64_t seed) {
  RoughWallOptions o;
  o.nx = nx;
  o.ny = ny;
  o.seed = seed;
  return MakeGaussianRoughWall(o);
}

grasp::v1::AnalyzeRequest RequestFor(const PointPatch& patch, const AnalysisOptions& options,
                                     const grasp::v1::ResultDetail& detail) {
  return api::EncodeAnalyzeRequest(patch, options, detail);
}

std::optional<grasp::v1::AnalyzeResponse> LocalAnswer(const PointPatch& patch,
                                                      const AnalysisOptions& options,
                                                      const grasp::v1::ResultDetail& detail) {
  Result<AnalysisReport> report = RunAnalysis(patch, options);
  if (!report.ok()) return std::nullopt;
  grasp::v1::AnalyzeResponse response;
  api::EncodeAnalyzeResponse(*report, options, detail, &response);
  return response;
}

void ClearRunDependentFields(grasp::v1::AnalyzeResponse& response) {
  response.clear_timings();
  response.clear_threads();
  for (grasp::v1::DirectionResult& d : *response.mutable_directions()) d.clear_grasp_s();
}

TempDir::TempDir() {
  char name[] = "/tmp/clawplan_service_test_XXXXXX";
  if (mkdtemp(name) != nullptr) path_ = name;
}

TempDir::~TempDir() {
  if (!path_.empty()) {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void WriteFile(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

int RunShell(const std::string& command, std::string* output) {
  char log_name[] = "/tmp/clawplan_shell_XXXXXX";
  const int fd = mkstemp(log_name);
  if (fd < 0) return -1;
  close(fd);
  const std::string full = "(" + command + ") > " + log_name + " 2>&1";
  const int status = std::system(full.c_str());
  if (output != nullptr) *output = ReadFile(log_name);
  unlink(log_name);
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

TestPki MakeTestPki(const std::string& dir) {
  TestPki pki;
  std::string out;
  if (RunShell("openssl version", &out) != 0) {
    pki.error = "the openssl command is missing (Debian package openssl): " + out;
    return pki;
  }
  pki.ca_cert = dir + "/ca.crt";
  pki.server_cert = dir + "/server.crt";
  pki.server_key = dir + "/server.key";
  pki.client_cert = dir + "/client.crt";
  pki.client_key = dir + "/client.key";
  WriteFile(dir + "/server.ext",
            "subjectAltName=IP:127.0.0.1,DNS:localhost\n"
            "extendedKeyUsage=serverAuth\n");
  WriteFile(dir + "/client.ext", "extendedKeyUsage=clientAuth\n");
  const std::string ec = " -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes";
  const std::string d = "'" + dir + "'";
  const std::string script =
      "set -e; cd " + d +
      ";"
      " openssl req -x509" +
      ec +
      " -keyout ca.key -out ca.crt -days 2"
      " -subj /CN=clawplan-test-ca"
      " -addext basicConstraints=critical,CA:TRUE"
      " -addext keyUsage=critical,keyCertSign,cRLSign;"
      " openssl req" +
      ec +
      " -keyout server.key -out server.csr -subj /CN=localhost;"
      " openssl x509 -req -in server.csr -CA ca.crt -CAkey ca.key -CAcreateserial"
      " -out server.crt -days 2 -extfile server.ext;"
      " openssl req" +
      ec +
      " -keyout client.key -out client.csr -subj /CN=clawplan-test-robot;"
      " openssl x509 -req -in client.csr -CA ca.crt -CAkey ca.key -CAcreateserial"
      " -out client.crt -days 2 -extfile client.ext";
  if (RunShell(script, &out) != 0) pki.error = "openssl failed: " + out;
  return pki;
}

}  // namespace clawplan::testing
