// Values of command-line flags: lengths, whole-number counts and
// comma-separated lists, parsed with errors that start with the flag
// ("--hook-radius: ..."), so that every command reports a bad value alike.
// `flag` is always the flag's name without the leading "--".
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "clawplan/status.h"

namespace clawplan::cli {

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

// A whole number in [min, max] (written as a number: "12", "1e3"). Returns
// INVALID_ARGUMENT "--FLAG: ..." for text that is not a number, and
// "--FLAG: expected a whole number in [MIN, MAX] (got 'TEXT')" for a
// fraction or a value out of range.
Result<std::size_t> ParseCountFlag(const std::string& flag, const std::string& text,
                                   std::size_t min, std::size_t max);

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

}  // namespace clawplan::cli
