#include "clawplan/units.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace clawplan {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

double MetresPer(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMetre:
      return 1.0;
    case LengthUnit::kMillimetre:
      return 1e-3;
    case LengthUnit::kMicrometre:
      return 1e-6;
  }
  return 1.0;
}

double RadToDegRoundTrip(double rad) {
  const double guess = RadToDeg(rad);
  if (!std::isfinite(guess)) return guess;
  // Several doubles near `guess` may convert back to `rad`; the one with the
  // fewest significant digits is what a person typed ("30", never
  // "29.999999999999996"), so reports echo the value as it was given.
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, guess);
    const double shortest = std::strtod(text, nullptr);
    if (DegToRad(shortest) == rad) return shortest;
  }
  double up = guess, down = guess;
  for (int i = 0; i < 8; ++i) {
    up = std::nextafter(up, HUGE_VAL);
    if (DegToRad(up) == rad) return up;
    down = std::nextafter(down, -HUGE_VAL);
    if (DegToRad(down) == rad) return down;
  }
  return guess;
}

Result<LengthUnit> ParseLengthUnit(std::string_view text) {
  text = Trim(text);
  if (text == "m") return LengthUnit::kMetre;
  if (text == "mm") return LengthUnit::kMillimetre;
  if (text == "um" || text == "\xC2\xB5m" || text == "\xCE\xBCm") return LengthUnit::kMicrometre;
  return InvalidArgument("unknown length unit '" + std::string(text) + "' (expected m, mm or um)");
}

Result<double> ParseNumber(std::string_view text, std::string_view what) {
  const std::string s(Trim(text));
  if (s.empty()) return InvalidArgument(std::string(what) + ": empty value");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) {
    return InvalidArgument(std::string(what) + ": '" + s + "' is not a number");
  }
  if (!std::isfinite(v)) {
    return InvalidArgument(std::string(what) + ": '" + s + "' is not finite");
  }
  return v;
}

Result<double> ParseLengthMetres(std::string_view text) {
  const std::string s(Trim(text));
  if (s.empty()) return InvalidArgument("length: empty value");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str()) {
    return InvalidArgument("length: '" + s + "' does not start with a number");
  }
  if (!std::isfinite(v)) return InvalidArgument("length: '" + s + "' is not finite");
  const std::string_view suffix = Trim(std::string_view(end));
  if (suffix.empty()) return v;
  Result<LengthUnit> unit = ParseLengthUnit(suffix);
  if (!unit.ok()) {
    return InvalidArgument("length: '" + s + "' has an unknown unit '" + std::string(suffix) +
                           "' (expected m, mm or um)");
  }
  return v * MetresPer(*unit);
}

}  // namespace clawplan
