#include "flags/flag_values.h"

#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace clawplan::flags {
namespace {

using std::chrono::milliseconds;

template <typename T>
std::string Error(const Result<T>& r) {
  return r.ok() ? "(ok)" : r.status().message();
}

// The text every range-checked helper rejects, whatever its range.
const std::vector<std::string> kNeverAWholeNumber = {
    "nan", "-nan", "inf", "-inf", "1.5", "", " 12", "12 ", "+5", "0x10", "1e3", "12abc", "abc"};

// ---------------------------------------------------------------- ParseIntFlag

TEST(ParseIntFlag, AcceptsWholeNumbersInRangeInclusive) {
  EXPECT_EQ(*ParseIntFlag("n", "0", 0, 100), 0);
  EXPECT_EQ(*ParseIntFlag("n", "100", 0, 100), 100);
  EXPECT_EQ(*ParseIntFlag("n", "42", 0, 100), 42);
  EXPECT_EQ(*ParseIntFlag("n", "-3", -5, 5), -3);
  EXPECT_EQ(*ParseIntFlag("n", "007", 0, 100), 7);
  constexpr int kMax = std::numeric_limits<int>::max();
  constexpr int kMin = std::numeric_limits<int>::min();
  EXPECT_EQ(*ParseIntFlag("n", "2147483647", 0, kMax), kMax);
  EXPECT_EQ(*ParseIntFlag("n", "-2147483648", kMin, 0), kMin);
}

TEST(ParseIntFlag, RejectsEverythingElseNamingTheFlag) {
  std::vector<std::string> bad = kNeverAWholeNumber;
  for (const char* t : {"-1", "101", "1e10", "10000000000", "2147483648", "-2147483649",
                        "99999999999999999999999999999"}) {
    bad.push_back(t);
  }
  for (const std::string& text : bad) {
    SCOPED_TRACE("'" + text + "'");
    const Result<int> r = ParseIntFlag("workers", text, 0, 100);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(r.status().message(),
              "--workers: expected a whole number in [0, 100] (got '" + text + "')");
  }
  // Out of range of int itself, with the widest range.
  EXPECT_FALSE(ParseIntFlag("n", "2147483648", std::numeric_limits<int>::min(),
                            std::numeric_limits<int>::max())
                   .ok());
}

// ---------------------------------------------------------------- ParseSizeFlag

TEST(ParseSizeFlag, AcceptsDigitsInRangeUpToSizeMax) {
  EXPECT_EQ(*ParseSizeFlag("n", "3", 3, 10), 3u);
  EXPECT_EQ(*ParseSizeFlag("n", "715827882", 3, 715'827'882), 715'827'882u);
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
  EXPECT_EQ(*ParseSizeFlag("n", "18446744073709551615", 0, kMax), kMax);
}

TEST(ParseSizeFlag, RejectsSignsFractionsAndOverflow) {
  std::vector<std::string> bad = kNeverAWholeNumber;
  for (const char* t : {"-1", "-0", "2", "715827883", "1e10", "18446744073709551616"}) {
    bad.push_back(t);
  }
  for (const std::string& text : bad) {
    SCOPED_TRACE("'" + text + "'");
    const Result<std::size_t> r = ParseSizeFlag("max-points", text, 3, 715'827'882);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(r.status().message(),
              "--max-points: expected a whole number in [3, 715827882] (got '" + text + "')");
  }
  EXPECT_FALSE(
      ParseSizeFlag("n", "18446744073709551616", 0, std::numeric_limits<std::size_t>::max()).ok());
}

// ---------------------------------------------------------------- ParseSecondsFlag

TEST(ParseSecondsFlag, AcceptsFiniteSecondsInRange) {
  EXPECT_EQ(*ParseSecondsFlag("s", "30", 0, 3600), 30.0);
  EXPECT_EQ(*ParseSecondsFlag("s", "0.5", 0, 3600), 0.5);
  EXPECT_EQ(*ParseSecondsFlag("s", "1e-3", 0, 3600), 1e-3);
  EXPECT_EQ(*ParseSecondsFlag("s", "0", 0, 3600), 0.0);
  EXPECT_EQ(*ParseSecondsFlag("s", "3600", 0, 3600), 3600.0);
  const Result<double> minus_zero = ParseSecondsFlag("s", "-0", 0, 3600);
  ASSERT_TRUE(minus_zero.ok());
  EXPECT_FALSE(std::signbit(*minus_zero));
}

TEST(ParseSecondsFlag, RejectsNonFiniteOutOfRangeAndSuffixes) {
  for (const std::string text : {"nan", "-nan", "inf", "-inf", "infinity", "", " 1", "1 ", "+1",
                                 "-1", "-0.001", "3600.5", "1e10", "1e400", "30s", "0x10", "abc"}) {
    SCOPED_TRACE("'" + text + "'");
    const Result<double> r = ParseSecondsFlag("shutdown-grace-s", text, 0, 3600);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(r.status().message(),
              "--shutdown-grace-s: expected a number of seconds in [0, 3600] (got '" + text + "')");
  }
  EXPECT_EQ(Error(ParseSecondsFlag("d", "0.05", 0.1, 1.5)),
            "--d: expected a number of seconds in [0.1, 1.5] (got '0.05')");
}

// ---------------------------------------------------------------- ParseMillisecondsFlag

TEST(ParseMillisecondsFlag, AcceptsWholeMillisecondsInRange) {
  EXPECT_EQ(*ParseMillisecondsFlag("t", "250", milliseconds(1), milliseconds(60'000)),
            milliseconds(250));
  EXPECT_EQ(*ParseMillisecondsFlag("t", "1", milliseconds(1), milliseconds(60'000)),
            milliseconds(1));
  EXPECT_EQ(*ParseMillisecondsFlag("t", "60000", milliseconds(1), milliseconds(60'000)),
            milliseconds(60'000));
}

TEST(ParseMillisecondsFlag, RejectsFractionsSignsSuffixesAndOverflow) {
  std::vector<std::string> bad = kNeverAWholeNumber;
  for (const char* t : {"-1", "-0", "0", "60001", "1e10", "250ms", "99999999999999999999999"}) {
    bad.push_back(t);
  }
  for (const std::string& text : bad) {
    SCOPED_TRACE("'" + text + "'");
    const Result<milliseconds> r =
        ParseMillisecondsFlag("timeout-ms", text, milliseconds(1), milliseconds(60'000));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(
        r.status().message(),
        "--timeout-ms: expected a whole number of milliseconds in [1, 60000] (got '" + text + "')");
  }
}

// ---------------------------------------------------------------- ParseCountFlag

TEST(ParseCountFlag, AcceptsWholeNumbersWrittenAsNumbers) {
  EXPECT_EQ(*ParseCountFlag("top", "12", 1, 100), 12u);
  EXPECT_EQ(*ParseCountFlag("top", "1e2", 1, 100), 100u);
  EXPECT_EQ(*ParseCountFlag("top", " 7 ", 1, 100), 7u);
  EXPECT_EQ(*ParseCountFlag("top", "1", 1, 100), 1u);
}

TEST(ParseCountFlag, RejectsFractionsAndOutOfRangeBeforeConverting) {
  for (const std::string text : {"1.5", "-1", "0", "101", "1e10"}) {
    SCOPED_TRACE("'" + text + "'");
    EXPECT_EQ(Error(ParseCountFlag("top", text, 1, 100)),
              "--top: expected a whole number in [1, 100] (got '" + text + "')");
  }
  for (const std::string text : {"nan", "inf", "-inf", "", "x"}) {
    SCOPED_TRACE("'" + text + "'");
    const Result<std::size_t> r = ParseCountFlag("top", text, 1, 100);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(r.status().message().rfind("--top: ", 0), 0u) << r.status().message();
  }
  // 2^64 is above every size_t, though SIZE_MAX rounds to it as a double.
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
  EXPECT_FALSE(ParseCountFlag("n", "18446744073709551616", 0, kMax).ok());
  EXPECT_FALSE(ParseCountFlag("n", "1e30", 0, kMax).ok());
  EXPECT_EQ(*ParseCountFlag("n", "1e19", 0, kMax), std::size_t{10'000'000'000'000'000'000u});
}

// ---------------------------------------------------------------- numbers, lengths, lists

TEST(ParseNumberFlag, FiniteNumbersOnly) {
  EXPECT_EQ(*ParseNumberFlag("tau", "0.5"), 0.5);
  EXPECT_EQ(*ParseNumberFlag("tau", "-1e3"), -1000.0);
  for (const std::string text : {"nan", "inf", "", "1.5x"}) {
    SCOPED_TRACE("'" + text + "'");
    const Result<double> r = ParseNumberFlag("tau", text);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().message().rfind("--tau: ", 0), 0u) << r.status().message();
  }
}

TEST(ParseLengthFlag, UnitSuffixes) {
  EXPECT_DOUBLE_EQ(*ParseLengthFlag("hook-radius", "10um"), 10e-6);
  EXPECT_DOUBLE_EQ(*ParseLengthFlag("hook-radius", "10µm"), 10e-6);
  EXPECT_DOUBLE_EQ(*ParseLengthFlag("hook-radius", "0.01mm"), 10e-6);
  EXPECT_DOUBLE_EQ(*ParseLengthFlag("hook-radius", "2.5e-2m"), 0.025);
  EXPECT_DOUBLE_EQ(*ParseLengthFlag("hook-radius", "1e-5"), 1e-5);
  for (const std::string text : {"10km", "10 furlongs", "nan", "infum", "", "um"}) {
    SCOPED_TRACE("'" + text + "'");
    const Result<double> r = ParseLengthFlag("hook-radius", text);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(r.status().message().rfind("--hook-radius: ", 0), 0u) << r.status().message();
  }
}

TEST(ParsePairFlag, TwoValuesOfTheirKind) {
  const Result<Eigen::Vector2d> lengths = ParsePairFlag("crop", "10um,2mm", FlagValueKind::kLength);
  ASSERT_TRUE(lengths.ok()) << Error(lengths);
  EXPECT_DOUBLE_EQ(lengths->x(), 10e-6);
  EXPECT_DOUBLE_EQ(lengths->y(), 2e-3);
  EXPECT_EQ(Error(ParsePairFlag("crop", "1", FlagValueKind::kNumber)),
            "--crop: expected two comma-separated values (got '1')");
  EXPECT_EQ(Error(ParsePairFlag("crop", "1,2,3", FlagValueKind::kNumber)),
            "--crop: expected two comma-separated values (got '1,2,3')");
  EXPECT_FALSE(ParsePairFlag("crop", "1,10um", FlagValueKind::kNumber).ok());
}

TEST(ParseVectorFlag, ThreeNumbersNotAllZero) {
  const Result<Eigen::Vector3d> v = ParseVectorFlag("direction", "0,-1,0.5");
  ASSERT_TRUE(v.ok()) << Error(v);
  EXPECT_EQ(*v, Eigen::Vector3d(0, -1, 0.5));
  EXPECT_EQ(Error(ParseVectorFlag("direction", "0,0,0")), "--direction: vector must be non-zero");
  EXPECT_EQ(Error(ParseVectorFlag("direction", "1,2")), "--direction: expected x,y,z (got '1,2')");
  EXPECT_FALSE(ParseVectorFlag("direction", "1,nan,0").ok());
}

}  // namespace
}  // namespace clawplan::flags
