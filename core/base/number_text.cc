#include "clawplan/number_text.h"

#include <charconv>
#include <cstdio>
#include <system_error>

namespace clawplan {

std::string NumberText(double v) {
  // The shortest round-trip form of a double is at most 24 characters
  // ("-2.2250738585072014e-308").
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) return "?";  // unreachable: the buffer is large enough
  return std::string(buf, end);
}

std::string NumberTextDigits(double v, int significant_digits) {
  // Sign, up to 40 digits, point and exponent: any precision a message uses.
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant_digits, v);
  return buf;
}

std::string MicrometreText(double metres) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%g \xC2\xB5m", metres * 1e6);
  return buf;
}

}  // namespace clawplan
