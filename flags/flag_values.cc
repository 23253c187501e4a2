#include "flags/flag_values.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>
#include <system_error>
#include <vector>

#include "clawplan/number_text.h"
#include "clawplan/units.h"

namespace clawplan::flags {
namespace {

std::vector<std::string> SplitCommas(const std::string& s) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  std::string part;
  while (std::getline(in, part, ',')) parts.push_back(part);
  return parts;
}

// "--FLAG: expected WHAT in [MIN, MAX] (got 'TEXT')", the one message of
// the range-checked helpers.
Status OutOfRangeError(const std::string& flag, const std::string& what, const std::string& min,
                       const std::string& max, const std::string& text) {
  return InvalidArgument("--" + flag + ": expected " + what + " in [" + min + ", " + max +
                         "] (got '" + text + "')");
}

// The whole `text` read by std::from_chars as a T (an integer or a double):
// nullopt for empty text, anything from_chars does not accept, trailing
// characters, or a value T cannot hold. Never converts out of range.
template <typename T>
std::optional<T> FromCharsExactly(const std::string& text) {
  T value{};
  const char* begin = text.data();
  const char* end = begin + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

// A whole number of type T in [min, max], or the range error with `what`.
template <typename T>
Result<T> ParseWholeNumber(const std::string& flag, const std::string& text, T min, T max,
                           const std::string& what) {
  const std::optional<T> v = FromCharsExactly<T>(text);
  if (!v || *v < min || *v > max) {
    return OutOfRangeError(flag, what, std::to_string(min), std::to_string(max), text);
  }
  return *v;
}

}  // namespace

Result<double> ParseNumberFlag(const std::string& flag, const std::string& text) {
  return ParseNumber(text, "--" + flag);
}

Result<double> ParseLengthFlag(const std::string& flag, const std::string& text) {
  Result<double> v = ParseLengthMetres(text);
  if (!v.ok()) return InvalidArgument("--" + flag + ": " + v.status().message());
  return v;
}

Result<std::size_t> ParseCountFlag(const std::string& flag, const std::string& text,
                                   std::size_t min, std::size_t max) {
  Result<double> v = ParseNumber(text, "--" + flag);
  if (!v.ok()) return v.status();
  // 2^64 (exactly representable) bounds what a size_t can hold; a max
  // near SIZE_MAX rounds up to it as a double, so compare against both.
  constexpr double kSizeLimit = 18446744073709551616.0;
  if (*v < static_cast<double>(min) || *v > static_cast<double>(max) || *v != std::floor(*v) ||
      !(*v < kSizeLimit) || static_cast<std::size_t>(*v) > max) {
    return OutOfRangeError(flag, "a whole number", std::to_string(min), std::to_string(max), text);
  }
  return static_cast<std::size_t>(*v);
}

Result<int> ParseIntFlag(const std::string& flag, const std::string& text, int min, int max) {
  return ParseWholeNumber<int>(flag, text, min, max, "a whole number");
}

Result<std::size_t> ParseSizeFlag(const std::string& flag, const std::string& text, std::size_t min,
                                  std::size_t max) {
  return ParseWholeNumber<std::size_t>(flag, text, min, max, "a whole number");
}

Result<double> ParseSecondsFlag(const std::string& flag, const std::string& text, double min_s,
                                double max_s) {
  const std::optional<double> v = FromCharsExactly<double>(text);
  if (!v || !std::isfinite(*v) || *v < min_s || *v > max_s) {
    return OutOfRangeError(flag, "a number of seconds", NumberText(min_s), NumberText(max_s), text);
  }
  return *v + 0.0;  // -0 -> 0
}

Result<std::chrono::milliseconds> ParseMillisecondsFlag(const std::string& flag,
                                                        const std::string& text,
                                                        std::chrono::milliseconds min,
                                                        std::chrono::milliseconds max) {
  using Rep = std::chrono::milliseconds::rep;
  if (!text.empty() && text.front() == '-') {  // only digits, as ParseSizeFlag
    return OutOfRangeError(flag, "a whole number of milliseconds", std::to_string(min.count()),
                           std::to_string(max.count()), text);
  }
  Result<Rep> ms =
      ParseWholeNumber<Rep>(flag, text, min.count(), max.count(), "a whole number of milliseconds");
  if (!ms.ok()) return ms.status();
  return std::chrono::milliseconds(*ms);
}

Status ParseListFlag(const std::string& flag, const std::string& text, FlagValueKind kind,
                     std::string_view expected, std::span<double> values) {
  const std::vector<std::string> parts = SplitCommas(text);
  if (parts.size() != values.size()) {
    return InvalidArgument("--" + flag + ": expected " + std::string(expected) + " (got '" + text +
                           "')");
  }
  for (std::size_t k = 0; k < parts.size(); ++k) {
    Result<double> v = kind == FlagValueKind::kLength ? ParseLengthFlag(flag, parts[k])
                                                      : ParseNumber(parts[k], "--" + flag);
    if (!v.ok()) return v.status();
    values[k] = *v;
  }
  return Status::Ok();
}

Result<Eigen::Vector2d> ParsePairFlag(const std::string& flag, const std::string& text,
                                      FlagValueKind kind) {
  Eigen::Vector2d v;
  CLAWPLAN_RETURN_IF_ERROR(
      ParseListFlag(flag, text, kind, "two comma-separated values", {v.data(), 2}));
  return v;
}

Result<Eigen::Vector3d> ParseVectorFlag(const std::string& flag, const std::string& text) {
  Eigen::Vector3d v;
  CLAWPLAN_RETURN_IF_ERROR(
      ParseListFlag(flag, text, FlagValueKind::kNumber, "x,y,z", {v.data(), 3}));
  if (v.squaredNorm() == 0) return InvalidArgument("--" + flag + ": vector must be non-zero");
  return v;
}

}  // namespace clawplan::flags
