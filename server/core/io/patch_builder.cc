#include "core/io/patch_builder.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>

namespace clawplan {

std::string FormatCoordinate(double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 17);
  if (ec != std::errc()) return "?";
  return std::string(buf, end);
}

PatchBuilder::PatchBuilder(const ScanReadOptions& options, std::string_view name)
    : name_(name), scale_(MetresPer(options.units)), drop_non_finite_(options.drop_non_finite) {}

Status PatchBuilder::AddNonFinite(double x, double y, double z, std::size_t index,
                                  std::size_t line) {
  if (drop_non_finite_) {
    ++dropped_;
    return Status();
  }
  return InvalidArgument(Where(line) + ": point " + std::to_string(index) +
                         " has a non-finite coordinate (" + FormatCoordinate(x) + ", " +
                         FormatCoordinate(y) + ", " + FormatCoordinate(z) +
                         "); set drop_non_finite to drop such points (PCL marks the missing "
                         "points of organized clouds with NaN)");
}

PointPatch PatchBuilder::Finish(std::size_t width, std::size_t height) && {
  PointPatch patch;
  patch.points = std::move(points_);
  patch.source = std::move(name_);
  if (dropped_ == 0 && width > 0 && height > 0 && width * height == patch.points.size()) {
    patch.width = width;
    patch.height = height;
  }
  return patch;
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
  const char* const begin = token.data();
  const char* const end = begin + token.size();
  if (as_float) {
    float f = 0;
    const auto [ptr, ec] = std::from_chars(begin, end, f);
    if (ptr != end) return false;
    if (ec == std::errc()) {
      *value = f;
      return true;
    }
    if (ec != std::errc::result_out_of_range) return false;
    // Overflow or underflow: strtof gives +-HUGE_VALF or the tiny value.
    const std::string copy(token);
    *value = std::strtof(copy.c_str(), nullptr);
    return true;
  }
  double d = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, d);
  if (ptr != end) return false;
  if (ec == std::errc()) {
    *value = d;
    return true;
  }
  if (ec != std::errc::result_out_of_range) return false;
  const std::string copy(token);
  *value = std::strtod(copy.c_str(), nullptr);
  return true;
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
