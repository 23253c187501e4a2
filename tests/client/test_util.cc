#include "test_util.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "api/request_codec.h"
#include "core/synth/synthetic_wall.h"

namespace clawplan::testing {

std::string UnusedLoopbackAddress() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t len = sizeof addr;
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  const int port = ntohs(addr.sin_port);
  close(fd);
  return "127.0.0.1:" + std::to_string(port);
}

PointPatch Wall(std::size_t nx, std::size_t ny, std::uint64_t seed) {
  RoughWallOptions o;
  o.nx = nx;
  o.ny = ny;
  o.seed = seed;
  return MakeGaussianRoughWall(o);
}

grasp::v1::AnalyzeRequest WallRequest(const PointPatch& patch,
                                      const grasp::v1::ResultDetail& detail) {
  return api::EncodeAnalyzeRequest(patch, AnalysisOptions(), detail);
}

TestCertificates MakeTestCertificates(const std::string& dir) {
  TestCertificates t;
  t.ca_cert = dir + "/ca.pem";
  t.server_cert = dir + "/server.pem";
  t.server_key = dir + "/server.key";
  t.client_cert = dir + "/client.pem";
  t.client_key = dir + "/client.key";
  std::ofstream(dir + "/server.cnf") << "subjectAltName=IP:127.0.0.1,DNS:localhost\n"
                                        "extendedKeyUsage=serverAuth\n";
  std::ofstream(dir + "/client.cnf") << "extendedKeyUsage=clientAuth\n";
  const std::string key = " -newkey ec -pkeyopt ec_paramgen_curve:P-256 -nodes";
  const std::string script =
      "cd '" + dir + "' && "
      "openssl req -x509" + key + " -keyout ca.key -out ca.pem -days 1 -subj /CN=client-test-ca"
      " -addext basicConstraints=critical,CA:TRUE -addext keyUsage=critical,keyCertSign && "
      "openssl req" + key + " -keyout server.key -out server.csr -subj /CN=localhost && "
      "openssl x509 -req -in server.csr -CA ca.pem -CAkey ca.key -CAcreateserial -days 1"
      " -out server.pem -extfile server.cnf && "
      "openssl req" + key + " -keyout client.key -out client.csr -subj /CN=client-test-robot && "
      "openssl x509 -req -in client.csr -CA ca.pem -CAkey ca.key -CAcreateserial -days 1"
      " -out client.pem -extfile client.cnf";
  const std::string command = "(" + script + ") >'" + dir + "/openssl.log' 2>&1";
  if (std::system(command.c_str()) != 0) {
    std::ifstream log(dir + "/openssl.log");
    std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    t.error = "openssl failed: " + text;
  }
  return t;
}

grasp::v1::AnalyzeResponse WithoutTimings(grasp::v1::AnalyzeResponse response) {
  response.clear_timings();
  for (grasp::v1::DirectionResult& d : *response.mutable_directions()) d.clear_grasp_s();
  return response;
}

}  // namespace clawplan::testing
