#include "health_reflection_calls.h"

#include <chrono>
#include <vector>

#include <grpcpp/generic/generic_stub.h>

#include "grpc_channels.h"

namespace clawplan::test_support {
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

}  // namespace clawplan::test_support
