// The core <-> wire status mapping and its google.rpc details, in process.
#include "api/status_codec.h"

#include <chrono>

#include <gtest/gtest.h>

#include "google/rpc/error_details.pb.h"
#include "grasp/v1/grasp.pb.h"

namespace clawplan::api {
namespace {

using std::chrono::milliseconds;

const RequestTypes kAnalyze = {grasp::v1::AnalyzeRequest::descriptor()};
const RequestTypes kPlan = {grasp::v1::PlanGraspRequest::descriptor()};

google::rpc::Status DetailsOf(const grpc::Status& s) {
  google::rpc::Status details;
  EXPECT_TRUE(details.ParseFromString(s.error_details()));
  return details;
}

TEST(FieldNamedBy, TheLongestLeadingPathOfRequestFields) {
  EXPECT_EQ(FieldNamedBy("cloud: 22500 points, more than the limit of 20000", kAnalyze), "cloud");
  EXPECT_EQ(FieldNamedBy("cloud.xyz_f64: point 5 has a non-finite coordinate", kAnalyze),
            "cloud.xyz_f64");
  EXPECT_EQ(FieldNamedBy("discriminator.hook_radius_m must be finite and > 0 (got -1)", kAnalyze),
            "discriminator.hook_radius_m");
  EXPECT_EQ(FieldNamedBy("discriminator.drag_directions[1] must be finite", kAnalyze),
            "discriminator.drag_directions[1]");
  EXPECT_EQ(FieldNamedBy("cloud.width * cloud.height = 19 * 20 = 380", kAnalyze), "cloud.width");
  // A patch's quoted name is not part of the path; the path may go on.
  EXPECT_EQ(FieldNamedBy("analysis.fine_patches[1] ('b'): points overlap", kPlan),
            "analysis.fine_patches[1]");
  EXPECT_EQ(FieldNamedBy("fine_patches[0] ('nan').cloud.xyz_f64: point 17", kAnalyze),
            "fine_patches[0].cloud.xyz_f64");
  // Stops at the last real field.
  EXPECT_EQ(FieldNamedBy("cloud.nonsense: x", kAnalyze), "cloud");
  // No field: not a field of the type, a word that only starts like one,
  // an index on a field that is not repeated, no type given.
  EXPECT_EQ(FieldNamedBy("patch 3: more than the limit of 10 points", kAnalyze), "");
  EXPECT_EQ(FieldNamedBy("cloudy weather", kAnalyze), "");
  EXPECT_EQ(FieldNamedBy("cloud-like: x", kAnalyze), "");
  EXPECT_EQ(FieldNamedBy("cloud[0]: x", kAnalyze), "");
  EXPECT_EQ(FieldNamedBy("cloud: x", {}), "");
  EXPECT_EQ(FieldNamedBy("", kAnalyze), "");
  // The first type that knows the field.
  const RequestTypes stream = {grasp::v1::PatchChunk::descriptor(),
                               grasp::v1::AnalyzeRequest::descriptor()};
  EXPECT_EQ(FieldNamedBy("xyz_f64: patch 2 chunk 1 sends doubles", stream), "xyz_f64");
  EXPECT_EQ(FieldNamedBy("resample.spacing_m must be finite", stream), "resample.spacing_m");
}

TEST(StatusCodec, BadFieldsAreInvalidArgumentWithAFieldViolation) {
  const grpc::Status s = ToGrpcStatus(
      InvalidArgument("discriminator.tolerance must be in [0, 1e-3] (got 1)"), kAnalyze);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  const google::rpc::Status d = DetailsOf(s);
  EXPECT_EQ(d.code(), static_cast<int>(grpc::StatusCode::INVALID_ARGUMENT));
  EXPECT_EQ(d.message(), s.error_message());
  ASSERT_EQ(d.details_size(), 1);
  EXPECT_EQ(d.details(0).type_url(), "type.googleapis.com/google.rpc.BadRequest");
  google::rpc::BadRequest bad;
  ASSERT_TRUE(d.details(0).UnpackTo(&bad));
  ASSERT_EQ(bad.field_violations_size(), 1);
  EXPECT_EQ(bad.field_violations(0).field(), "discriminator.tolerance");
  EXPECT_EQ(bad.field_violations(0).description(), s.error_message());
  // Round trip: the same core status, no retry advice.
  const Status back = FromGrpcStatus(s);
  EXPECT_EQ(back.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(back.message(), s.error_message());
  EXPECT_FALSE(back.retry_after());
}

TEST(StatusCodec, LimitsAreFailedPreconditionAndBusyIsResourceExhaustedWithRetryInfo) {
  const Status limit = ResourceExhausted("cloud: 22500 points, more than the limit of 20000");
  const grpc::Status wire_limit = ToGrpcStatus(limit, kAnalyze);
  EXPECT_EQ(wire_limit.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  google::rpc::BadRequest bad;
  ASSERT_TRUE(DetailsOf(wire_limit).details(0).UnpackTo(&bad));
  EXPECT_EQ(bad.field_violations(0).field(), "cloud");
  const Status limit_back = FromGrpcStatus(wire_limit);
  EXPECT_EQ(limit_back.code(), StatusCode::kResourceExhausted);  // as a local run says
  EXPECT_FALSE(limit_back.retry_after());

  const Status busy = ResourceExhausted("server busy: ...").WithRetryAfter(milliseconds(1250));
  const grpc::Status wire_busy = ToGrpcStatus(busy, kAnalyze);
  EXPECT_EQ(wire_busy.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  const google::rpc::Status d = DetailsOf(wire_busy);
  ASSERT_EQ(d.details_size(), 1);  // no field: "server" is none
  EXPECT_EQ(d.details(0).type_url(), "type.googleapis.com/google.rpc.RetryInfo");
  google::rpc::RetryInfo retry;
  ASSERT_TRUE(d.details(0).UnpackTo(&retry));
  EXPECT_EQ(retry.retry_delay().seconds(), 1);
  EXPECT_EQ(retry.retry_delay().nanos(), 250'000'000);
  const Status busy_back = FromGrpcStatus(wire_busy);
  EXPECT_EQ(busy_back.code(), StatusCode::kResourceExhausted);
  EXPECT_EQ(busy_back.retry_after(), milliseconds(1250));

  const Status stopping =
      Status(StatusCode::kUnavailable, "server shutting down").WithRetryAfter(milliseconds(200));
  const grpc::Status wire_stopping = ToGrpcStatus(stopping);
  EXPECT_EQ(wire_stopping.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_EQ(FromGrpcStatus(wire_stopping).retry_after(), milliseconds(200));
}

TEST(StatusCodec, StatusesWithoutDetailsMapByCodeAlone) {
  // gRPC's own RESOURCE_EXHAUSTED (a message over the receive limit) says
  // nothing about retrying: a limit.
  const Status own = FromGrpcStatus(grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED, "big"));
  EXPECT_EQ(own.code(), StatusCode::kResourceExhausted);
  EXPECT_FALSE(own.retry_after());
  EXPECT_EQ(FromGrpcStatus(grpc::Status(grpc::StatusCode::ABORTED, "x")).code(),
            StatusCode::kInternal);
  // Details that do not parse, or disagree on the code, are ignored.
  const Status junk =
      FromGrpcStatus(grpc::Status(grpc::StatusCode::UNAVAILABLE, "down", "\xff\xff"));
  EXPECT_EQ(junk.code(), StatusCode::kUnavailable);
  EXPECT_FALSE(junk.retry_after());
  EXPECT_TRUE(FromGrpcStatus(grpc::Status::OK).ok());
  EXPECT_TRUE(ToGrpcStatus(Status::Ok()).ok());
  EXPECT_EQ(ToRpcStatus(Status::Ok()).code(), 0);
  // Other codes carry no details beyond code and message.
  EXPECT_EQ(DetailsOf(ToGrpcStatus(Internal("bug"), kAnalyze)).details_size(), 0);
}

}  // namespace
}  // namespace clawplan::api
