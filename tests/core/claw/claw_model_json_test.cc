// Claw model files (claw_model_json.h): round trip, defaults, strictness.
#include "clawplan/claw/claw_model_json.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clawplan/units.h"

namespace clawplan {
namespace {

using ::testing::HasSubstr;

void ExpectEqualModels(const ClawModel& a, const ClawModel& b) {
  for (int i = 0; i < kSecondaryClawCount; ++i) {
    SCOPED_TRACE(SecondaryClawName(i));
    EXPECT_EQ(a.claws[i].arm_offset_m, b.claws[i].arm_offset_m);
    EXPECT_EQ(a.claws[i].drag_direction, b.claws[i].drag_direction);
    EXPECT_EQ(a.claws[i].hook_count, b.claws[i].hook_count);
    EXPECT_EQ(a.claws[i].hook_spacing_m, b.claws[i].hook_spacing_m);
  }
  EXPECT_EQ(a.hook_tip_radius_m, b.hook_tip_radius_m);
  EXPECT_EQ(a.stroke_m, b.stroke_m);
  EXPECT_EQ(a.driving_force_n, b.driving_force_n);
  EXPECT_EQ(a.mass_kg, b.mass_kg);
  EXPECT_EQ(a.friction_coefficient, b.friction_coefficient);
  EXPECT_EQ(a.theta_min_rad, b.theta_min_rad);
  EXPECT_EQ(a.grasp_force_angle_rad, b.grasp_force_angle_rad);
}

std::string Error(std::string_view text) {
  Result<ClawModel> m = ParseClawModelJson(text, "claw.json");
  EXPECT_FALSE(m.ok()) << text;
  if (m.ok()) return "";
  EXPECT_EQ(m.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(m.status().message(), HasSubstr("claw.json: "));
  return m.status().message();
}

TEST(ClawModelJson, RoundTripOfTheDefaultModel) {
  const ClawModel m;
  Result<ClawModel> back = ParseClawModelJson(ClawModelToJson(m), "default");
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  ExpectEqualModels(m, *back);
}

TEST(ClawModelJson, RoundTripOfAnOddModel) {
  ClawModel m;
  m.claws[0].arm_offset_m = {1.0 / 3, 0.1};
  m.claws[1].drag_direction = {0.3, 0.7};
  m.claws[2].hook_count = 1;
  m.claws[2].hook_spacing_m = 0;
  m.claws[3].hook_count = 17;
  m.claws[3].hook_spacing_m = 1.2345678901234567e-5;
  m.hook_tip_radius_m = 2e-5;
  m.stroke_m = 0.1 + 0.2;
  m.driving_force_n = 3.3;
  m.mass_kg = 1e-3;
  m.friction_coefficient = 0;
  m.theta_min_rad = 0.123456789;
  m.grasp_force_angle_rad = 1.0;
  ASSERT_TRUE(ValidateClawModel(m).ok());
  Result<ClawModel> back = ParseClawModelJson(ClawModelToJson(m), "odd");
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  ExpectEqualModels(m, *back);
}

TEST(ClawModelJson, EveryKeyIsOptional) {
  Result<ClawModel> empty = ParseClawModelJson("{}", "empty");
  ASSERT_TRUE(empty.ok());
  ExpectEqualModels(ClawModel(), *empty);

  Result<ClawModel> part = ParseClawModelJson(
      R"({"stroke_m": 4e-5, "theta_min_deg": 30,
          "arms": {"lower": {"hook_count": 3}}})",
      "part");
  ASSERT_TRUE(part.ok()) << part.status().ToString();
  ClawModel expected;
  expected.stroke_m = 4e-5;
  expected.theta_min_rad = DegToRad(30);
  expected.claws[1].hook_count = 3;
  ExpectEqualModels(expected, *part);
}

TEST(ClawModelJson, MalformedJson) {
  EXPECT_THAT(Error(R"({"stroke_m": 1e-3,)"), HasSubstr("not valid JSON"));
  EXPECT_THAT(Error(""), HasSubstr("not valid JSON"));
  EXPECT_THAT(Error("[1, 2]"), HasSubstr("expected a JSON object"));
}

TEST(ClawModelJson, UnknownKeysAreNamed) {
  EXPECT_THAT(Error(R"({"strok_m": 1e-3})"), HasSubstr("unknown key 'strok_m'"));
  EXPECT_THAT(Error(R"({"arms": {"top": {}}})"), HasSubstr("unknown key 'arms.top'"));
  EXPECT_THAT(Error(R"({"arms": {"upper": {"hooks": 3}}})"),
              HasSubstr("unknown key 'arms.upper.hooks'"));
}

// Every key must mean something: there is no comment key.
TEST(ClawModelJson, CommentKeyIsRefused) {
  EXPECT_THAT(Error(R"({"$comment": "the paper's claw", "stroke_m": 1e-3})"),
              HasSubstr("unknown key '$comment'"));
  EXPECT_THAT(Error(R"({"arms": {"left": {"$comment": "x", "hook_count": 2}}})"),
              HasSubstr("unknown key 'arms.left.$comment'"));
  EXPECT_THAT(Error(R"({"arms": {"$comment": {}}})"), HasSubstr("unknown key 'arms.$comment'"));
}

// The claw files bundled with the demo (deploy/sample) parse as they are.
TEST(ClawModelJson, BundledClawFilesParse) {
  for (const char* file : {"rock_demo_claw.json", "paper_scale_claw.json"}) {
    const std::string path = std::string(CLAWPLAN_SAMPLE_DIR) + "/" + file;
    Result<ClawModel> m = ReadClawModelFile(path);
    EXPECT_TRUE(m.ok()) << m.status().ToString();
  }
}

TEST(ClawModelJson, WrongTypesNameTheKeyPath) {
  EXPECT_THAT(Error(R"({"stroke_m": "17.5mm"})"), HasSubstr("stroke_m: expected a number"));
  EXPECT_THAT(Error(R"({"arms": []})"), HasSubstr("arms: expected an object"));
  EXPECT_THAT(Error(R"({"arms": {"left": 3}})"), HasSubstr("arms.left: expected an object"));
  EXPECT_THAT(Error(R"({"arms": {"left": {"offset_m": [1, 2, 3]}}})"),
              HasSubstr("arms.left.offset_m: expected [u, v]"));
  EXPECT_THAT(Error(R"({"arms": {"right": {"hook_count": 2.5}}})"),
              HasSubstr("arms.right.hook_count: expected a whole number"));
}

TEST(ClawModelJson, BadValuesNameTheKeyPath) {
  EXPECT_THAT(Error(R"({"stroke_m": 0})"), HasSubstr("stroke_m: must be > 0"));
  EXPECT_THAT(Error(R"({"mass_kg": -1})"), HasSubstr("mass_kg: must be > 0"));
  EXPECT_THAT(Error(R"({"friction_coefficient": -0.1})"),
              HasSubstr("friction_coefficient: must be >= 0"));
  EXPECT_THAT(Error(R"({"theta_min_deg": 90})"), HasSubstr("theta_min_deg: must be in [0, 90)"));
  EXPECT_THAT(Error(R"({"grasp_force_angle_deg": 91})"), HasSubstr("grasp_force_angle_deg"));
  EXPECT_THAT(Error(R"({"arms": {"lower": {"hook_count": 0}}})"),
              HasSubstr("arms.lower.hook_count"));
  EXPECT_THAT(Error(R"({"arms": {"lower": {"hook_spacing_m": 0}}})"),
              HasSubstr("arms.lower.hook_spacing_m"));
  EXPECT_THAT(Error(R"({"arms": {"upper": {"drag_direction": [0, 0]}}})"),
              HasSubstr("arms.upper.drag_direction: must be non-zero"));
}

TEST(ClawModelJson, ReadClawModelFileReportsAMissingFile) {
  Result<ClawModel> m = ReadClawModelFile("/nonexistent/claw.json");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().code(), StatusCode::kNotFound);
  EXPECT_THAT(m.status().message(), HasSubstr("/nonexistent/claw.json"));
}

}  // namespace
}  // namespace clawplan
