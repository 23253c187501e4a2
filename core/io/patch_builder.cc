#include "io/patch_builder.h"

#include <charconv>
#include <cstdlib>
#include <string>
#include <system_error>
#include <type_traits>

#include "clawplan/number_text.h"
#include "clawplan/resample/grid_shape.h"

namespace clawplan {
namespace {

// ParseScanNumber for a token without its leading '+', read as a T (float or
// double) and widened to double.
template <typename T>
bool ParseAs(std::string_view token, double* value) {
  const char* const begin = token.data();
  const char* const end = begin + token.size();
  T t = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, t);
  if (ptr != end) return false;
  if (ec == std::errc()) {
    *value = t;
    return true;
  }
  if (ec != std::errc::result_out_of_range) return false;
  // Overflow or underflow: strtof / strtod give +-HUGE_VAL(F) or the tiny value.
  const std::string copy(token);
  if constexpr (std::is_same_v<T, float>) {
    *value = std::strtof(copy.c_str(), nullptr);
  } else {
    *value = std::strtod(copy.c_str(), nullptr);
  }
  return true;
}

}  // namespace

PatchBuilder::PatchBuilder(const ScanReadOptions& options, std::string_view name)
    : name_(name),
      scale_(MetresPer(options.units)),
      drop_non_finite_(options.drop_non_finite),
      dropped_count_(options.dropped_non_finite_count) {}

Status PatchBuilder::AddNonFinite(double x, double y, double z, std::size_t index,
                                  std::size_t line) {
  if (drop_non_finite_) {
    ++dropped_;
    return Status();
  }
  return InvalidArgument(Where(line) + ": point " + std::to_string(index) +
                         " has a non-finite coordinate (" + NumberText(x) + ", " + NumberText(y) +
                         ", " + NumberText(z) +
                         "); set drop_non_finite to drop such points (PCL marks the missing "
                         "points of organized clouds with NaN)");
}

PointPatch PatchBuilder::Finish(std::size_t width, std::size_t height) && {
  PointPatch patch;
  patch.points = std::move(points_);
  patch.source = std::move(name_);
  if (dropped_count_ != nullptr) *dropped_count_ = dropped_;
  if (dropped_ == 0 && width > 0 && height > 0 && width * height == patch.points.size()) {
    patch.width = width;
    patch.height = height;
  }
  return patch;
}

PointPatch PatchBuilder::FinishInferringGrid() && {
  std::size_t width = 0, height = 0;
  if (dropped_ == 0) {
    if (const std::optional<RegularGrid> grid = InferGridShape(points_)) {
      width = grid->width;
      height = grid->height;
    }
  }
  return std::move(*this).Finish(width, height);
}

std::string PatchBuilder::Where(std::size_t line) const { return ScanLocation(name_, line); }

std::string ScanLocation(std::string_view name, std::size_t line) {
  std::string s(name);
  if (line > 0) {
    s += ':';
    s += std::to_string(line);
  }
  return s;
}

bool ParseScanNumber(std::string_view token, bool as_float, double* value) {
  if (!token.empty() && token.front() == '+') {
    token.remove_prefix(1);
    if (!token.empty() && (token.front() == '+' || token.front() == '-')) {
      return false;
    }
  }
  if (token.empty()) return false;
  return as_float ? ParseAs<float>(token, value) : ParseAs<double>(token, value);
}

std::optional<std::uint64_t> ParseScanUint(std::string_view token) {
  std::uint64_t v = 0;
  if (token.empty()) return std::nullopt;
  for (char c : token) {
    if (c < '0' || c > '9') return std::nullopt;
    const std::uint64_t digit = static_cast<std::uint64_t>(c - '0');
    if (v > (UINT64_MAX - digit) / 10) return std::nullopt;
    v = v * 10 + digit;
  }
  return v;
}

void SplitScanTokens(std::string_view line, std::vector<std::string_view>* tokens) {
  tokens->clear();
  ScanTokenCursor cursor(line);
  std::string_view token;
  while (cursor.Next(&token)) tokens->push_back(token);
}

std::string QuoteForMessage(std::string_view text, std::size_t max_chars) {
  std::string out;
  const bool cut = text.size() > max_chars;
  if (cut) text = text.substr(0, max_chars);
  out.reserve(text.size() + 3);
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    out.push_back(u < 0x20 || u >= 0x7f ? '?' : c);
  }
  if (cut) out += "...";
  return out;
}

}  // namespace clawplan
