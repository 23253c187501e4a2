#include "support/test_certificates.h"

#include "support/command_run.h"
#include "support/temp_dir.h"

namespace clawplan::test_support {

TestCertificates MakeTestCertificates(const std::string& dir) {
  TestCertificates certs;
  const CommandRun version = RunCommand("openssl version");
  if (version.exit_code != 0) {
    certs.openssl_missing = true;
    certs.error =
        "the openssl command is missing (Debian package openssl): " + version.out + version.err;
    return certs;
  }
  certs.ca_cert = dir + "/ca.crt";
  certs.server_cert = dir + "/server.crt";
  certs.server_key = dir + "/server.key";
  certs.client_cert = dir + "/client.crt";
  certs.client_key = dir + "/client.key";
  WriteFile(dir + "/server.ext",
            "subjectAltName=IP:127.0.0.1,DNS:localhost\n"
            "extendedKeyUsage=serverAuth\n");
  WriteFile(dir + "/client.ext", "extendedKeyUsage=clientAuth\n");
  const std::string ec = " -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes";
  const std::string script =
      "set -e; cd '" + dir +
      "';"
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
  const CommandRun made = RunCommand(script);
  if (made.exit_code != 0) certs.error = "openssl failed: " + made.out + made.err;
  return certs;
}

}  // namespace clawplan::test_support
