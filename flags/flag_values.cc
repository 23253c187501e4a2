#include "flags/flag_values.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "clawplan/units.h"

namespace clawplan::cli {
namespace {

std::vector<std::string> SplitCommas(const std::string& s) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  std::string part;
  while (std::getline(in, part, ',')) parts.push_back(part);
  return parts;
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
  if (*v < static_cast<double>(min) || *v > static_cast<double>(max) || *v != std::floor(*v)) {
    return InvalidArgument("--" + flag + ": expected a whole number in [" + std::to_string(min) +
                           ", " + std::to_string(max) + "] (got '" + text + "')");
  }
  return static_cast<std::size_t>(*v);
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

}  // namespace clawplan::cli
