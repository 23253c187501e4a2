// TestCertificates and MakeTestCertificates: a throwaway certificate
// authority, a server certificate for 127.0.0.1 and localhost
// (subjectAltName) and a client certificate, both signed by that CA, made
// with the openssl command: EC P-256 keys, valid for two days. A test skips
// when the openssl command is missing and fails when it does not work:
//
//   TempDir dir;
//   const TestCertificates certs = MakeTestCertificates(dir.path());
//   if (certs.openssl_missing) GTEST_SKIP() << certs.error;
//   ASSERT_EQ(certs.error, "");
#pragma once

#include <string>

namespace clawplan::test_support {

// Paths of PEM files, all in the directory given to MakeTestCertificates.
struct TestCertificates {
  std::string ca_cert;      // the CA's certificate: what clients and servers trust
  std::string server_cert;  // CN=localhost, SAN IP:127.0.0.1 and DNS:localhost
  std::string server_key;
  std::string client_cert;  // CN=clawplan-test-robot, extendedKeyUsage clientAuth
  std::string client_key;
  std::string error;             // empty on success, else why not (openssl's output)
  bool openssl_missing = false;  // `error` is because there is no openssl command
};

// Makes the certificates in the existing directory `dir` (which also
// receives the CA's key, the requests and the extension files).
TestCertificates MakeTestCertificates(const std::string& dir);

}  // namespace clawplan::test_support
