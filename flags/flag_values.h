// Values of command-line flags: lengths, whole-number counts and
// comma-separated lists, parsed with errors that start with the flag
// ("--hook-radius: ..."), so that every command reports a bad value alike.
// `flag` is always the flag's name without the leading "--". Every
// function here returns INVALID_ARGUMENT for a bad value, never throws,
// and has defined behaviour for any text (no overflowing conversion).
// FlagParser::Read (flag_parser.h) names a value from an environment
// variable in these errors ("CLAWPLAN_WORKERS (--workers): ...").
#pragma once

#include <chrono>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "clawplan/status.h"

namespace clawplan::flags {

// How a flag reads one value.
enum class FlagValueKind {
  kNumber,  // a plain finite number, as ParseNumber reads it
  kLength,  // a length with an optional unit ("10um"), as ParseLengthMetres
            // reads it; the value is in metres
};

// A plain finite number ("0.5", "1e3"), or INVALID_ARGUMENT "--FLAG: ...".
Result<double> ParseNumberFlag(const std::string& flag, const std::string& text);

// A length with an optional unit: "10um", "0.01mm", "1e-5" (metres).
// Returns the metres, or INVALID_ARGUMENT "--FLAG: " followed by the reason.
Result<double> ParseLengthFlag(const std::string& flag, const std::string& text);

// A whole number in [min, max] (written as a number: "12", "1e3", " 12 ").
// Returns INVALID_ARGUMENT "--FLAG: ..." for text that is not a finite
// number, and "--FLAG: expected a whole number in [MIN, MAX] (got 'TEXT')"
// for a fraction or a value out of range (checked before the conversion).
// For config values read strictly, see ParseSizeFlag below.
Result<std::size_t> ParseCountFlag(const std::string& flag, const std::string& text,
                                   std::size_t min, std::size_t max);

// The range-checked helpers below read text as strictly as a config value
// should be read: no whitespace, no leading '+', no unit suffix. Each has
// one message for every bad value, out of range or not a number at all:
//   "--FLAG: expected <what> in [MIN, MAX] (got 'TEXT')".
// The range is checked on the text's exact value before it is converted
// to the result type, so "nan", "inf", "1e10", "-1", "1.5" or a hundred
// digits are errors, not truncated, wrapped or undefined. Requires
// min <= max.

// A whole number in [min, max], written in decimal digits with an optional
// leading '-' ("12", "-3"; not "1e3", "1.0", "0x10", " 12"). <what> is
// "a whole number".
Result<int> ParseIntFlag(const std::string& flag, const std::string& text, int min, int max);

// As ParseIntFlag, for sizes and counts: digits only (no sign).
Result<std::size_t> ParseSizeFlag(const std::string& flag, const std::string& text, std::size_t min,
                                  std::size_t max);

// A duration in seconds, in [min_s, max_s] with 0 <= min_s: a finite
// decimal number, fractions and exponents allowed ("30", "0.5", "1e-3";
// not "nan", "inf", "30s"). "-0" reads as 0. <what> is "a number of
// seconds".
Result<double> ParseSecondsFlag(const std::string& flag, const std::string& text, double min_s,
                                double max_s);

// A duration in whole milliseconds, in [min, max] with 0 <= min, written
// as ParseSizeFlag reads it ("250"; not "250ms", "0.5"). <what> is "a whole
// number of milliseconds".
Result<std::chrono::milliseconds> ParseMillisecondsFlag(const std::string& flag,
                                                        const std::string& text,
                                                        std::chrono::milliseconds min,
                                                        std::chrono::milliseconds max);

// Exactly values.size() comma-separated values of `kind`, stored in order in
// `values`. A wrong number of values is INVALID_ARGUMENT
// "--FLAG: expected EXPECTED (got 'TEXT')"; a value that does not parse is
// INVALID_ARGUMENT "--FLAG: " followed by the reason. On error `values` may
// be partly written.
Status ParseListFlag(const std::string& flag, const std::string& text, FlagValueKind kind,
                     std::string_view expected, std::span<double> values);

// "X,Y": two comma-separated values of `kind` (see ParseListFlag; EXPECTED
// is "two comma-separated values").
Result<Eigen::Vector2d> ParsePairFlag(const std::string& flag, const std::string& text,
                                      FlagValueKind kind);

// "X,Y,Z": three comma-separated numbers, not all zero (a direction; see
// ParseListFlag, EXPECTED is "x,y,z"). The zero vector is INVALID_ARGUMENT
// "--FLAG: vector must be non-zero".
Result<Eigen::Vector3d> ParseVectorFlag(const std::string& flag, const std::string& text);

}  // namespace clawplan::flags
