// The retry rule of the client library, without a server.
#include "clawplan/client/retry_policy.h"

#include <gtest/gtest.h>

#include "clawplan/client/planner_client.h"

namespace clawplan::client {
namespace {

using std::chrono::milliseconds;

TEST(RetryPolicyTest, OnlyUnavailableAndBusyResourceExhaustedAreRetried) {
  EXPECT_TRUE(IsRetryable(Status(StatusCode::kUnavailable, "")));
  // Busy: the server's RetryInfo says when to come back.
  EXPECT_TRUE(IsRetryable(
      Status(StatusCode::kResourceExhausted, "busy").WithRetryAfter(milliseconds(100))));
  // A limit (FAILED_PRECONDITION on the wire, or gRPC's message size): no.
  EXPECT_FALSE(IsRetryable(Status(StatusCode::kResourceExhausted, "more than max_points")));
  for (StatusCode c :
       {StatusCode::kOk, StatusCode::kCancelled, StatusCode::kInvalidArgument,
        StatusCode::kNotFound, StatusCode::kOutOfRange, StatusCode::kDeadlineExceeded,
        StatusCode::kInternal, StatusCode::kDataLoss}) {
    EXPECT_FALSE(IsRetryable(Status(c, ""))) << StatusCodeName(c);
  }
}

TEST(RetryPolicyTest, BackoffGrowsExponentiallyUpToTheCap) {
  ClientOptions o;
  o.initial_backoff = milliseconds(100);
  o.max_backoff = milliseconds(1000);
  o.backoff_multiplier = 2;
  o.jitter = 0;
  EXPECT_EQ(BackoffDelay(1, o, 0.3), milliseconds(100));
  EXPECT_EQ(BackoffDelay(2, o, 0.3), milliseconds(200));
  EXPECT_EQ(BackoffDelay(3, o, 0.3), milliseconds(400));
  EXPECT_EQ(BackoffDelay(4, o, 0.3), milliseconds(800));
  EXPECT_EQ(BackoffDelay(5, o, 0.3), milliseconds(1000));
  EXPECT_EQ(BackoffDelay(500, o, 0.3), milliseconds(1000));
}

TEST(RetryPolicyTest, JitterStaysWithinItsBand) {
  ClientOptions o;
  o.initial_backoff = milliseconds(1000);
  o.max_backoff = milliseconds(1000);
  o.jitter = 0.2;
  EXPECT_EQ(BackoffDelay(1, o, 0.0), milliseconds(800));
  EXPECT_EQ(BackoffDelay(1, o, 0.5), milliseconds(1000));
  EXPECT_EQ(BackoffDelay(1, o, 0.999999), milliseconds(1200));
}

TEST(RetryPolicyTest, OptionsAreValidated) {
  ClientOptions o;
  EXPECT_EQ(ValidateClientOptions(o).code(), StatusCode::kInvalidArgument);  // no address
  o.address = "127.0.0.1:1";
  EXPECT_TRUE(ValidateClientOptions(o).ok());
  ClientOptions keepalive = o;
  keepalive.keepalive_time = milliseconds(-1);
  EXPECT_NE(ValidateClientOptions(keepalive).message().find("keepalive"), std::string::npos);
  keepalive.keepalive_time = milliseconds(0);  // no pings: fine
  EXPECT_TRUE(ValidateClientOptions(keepalive).ok());
  ClientOptions bad = o;
  bad.max_attempts = 0;
  EXPECT_NE(ValidateClientOptions(bad).message().find("max_attempts"), std::string::npos);
  bad = o;
  bad.tls_client_cert_file = "cert.pem";
  EXPECT_NE(ValidateClientOptions(bad).message().find("tls_client_key_file"), std::string::npos);
  bad = o;
  bad.jitter = 2;
  EXPECT_FALSE(ValidateClientOptions(bad).ok());
}

TEST(RetryPolicyTest, ConnectNamesAMissingTlsFile) {
  ClientOptions o;
  o.address = "127.0.0.1:1";
  o.tls_root_ca_file = "/nonexistent/ca.pem";
  auto client = PlannerClient::Connect(o);
  ASSERT_FALSE(client.ok());
  EXPECT_EQ(client.status().code(), StatusCode::kNotFound);
  EXPECT_NE(client.status().message().find("/nonexistent/ca.pem"), std::string::npos);
}

}  // namespace
}  // namespace clawplan::client
