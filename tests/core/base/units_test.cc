#include "clawplan/units.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace clawplan {
namespace {

using ::testing::HasSubstr;

TEST(Units, LengthsInEveryNotation) {
  EXPECT_DOUBLE_EQ(*ParseLengthMetres("10um"), 1e-5);
  EXPECT_DOUBLE_EQ(*ParseLengthMetres("10\xC2\xB5m"), 1e-5);
  EXPECT_DOUBLE_EQ(*ParseLengthMetres("0.01mm"), 1e-5);
  EXPECT_DOUBLE_EQ(*ParseLengthMetres("1e-5"), 1e-5);
  EXPECT_DOUBLE_EQ(*ParseLengthMetres(" 2.5e-2m "), 2.5e-2);
  EXPECT_THAT(ParseLengthMetres("10parsec").status().message(), HasSubstr("unknown unit"));
  EXPECT_THAT(ParseLengthMetres("").status().message(), HasSubstr("empty"));
  EXPECT_THAT(ParseLengthMetres("nan").status().message(), HasSubstr("not finite"));
  EXPECT_THAT(ParseLengthMetres("mm").status().message(),
              HasSubstr("does not start with a number"));
  EXPECT_EQ(ParseLengthUnit("furlong").status().code(), StatusCode::kInvalidArgument);
}

// theta_min travels as degrees in the API; the server must get back the
// very radians the client had (RadToDeg(DegToRad(x)) is not always x).
TEST(Units, DegreesRoundTripExactly) {
  int needed_search = 0;
  for (int tenths = 0; tenths < 900; ++tenths) {
    const double rad = DegToRad(tenths / 10.0);
    EXPECT_EQ(DegToRad(RadToDegRoundTrip(rad)), rad) << tenths / 10.0;
    needed_search += DegToRad(RadToDeg(rad)) != rad;
  }
  EXPECT_GT(needed_search, 0);  // the plain conversion alone would fail
}

// An angle a person typed comes back as typed, not as the nearest double
// of RadToDeg (30 -> 29.999999999999996).
TEST(Units, DegreesComeBackAsTyped) {
  EXPECT_EQ(RadToDegRoundTrip(DegToRad(30.0)), 30.0);
  EXPECT_NE(RadToDeg(DegToRad(30.0)), 30.0);  // why the shortest form matters
  for (int tenths = 0; tenths < 900; ++tenths) {
    EXPECT_EQ(RadToDegRoundTrip(DegToRad(tenths / 10.0)), tenths / 10.0) << tenths / 10.0;
  }
  EXPECT_EQ(RadToDegRoundTrip(-DegToRad(12.5)), -12.5);
}

}  // namespace
}  // namespace clawplan
