#include "cli/output/svg_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace clawplan::svg {

std::string Hex(const Rgb& c) {
  char buf[8];
  std::snprintf(buf, sizeof(buf), "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

// Appends v rounded to 0.1 ("12.3", "12", "-0.5").
void AppendTenths(std::string& out, double v) {
  long long t = std::llround(v * 10.0);
  if (t < 0) {
    out.push_back('-');
    t = -t;
  }
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof(buf), t / 10);
  out.append(buf, r.ptr);
  if (t % 10 != 0) {
    out.push_back('.');
    out.push_back(static_cast<char>('0' + t % 10));
  }
}

std::string Tenths(double v) {
  std::string s;
  AppendTenths(s, v);
  return s;
}

// Fixed-point with `digits` decimals, locale-independent.
std::string Fixed(double v, int digits) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::fixed, digits);
  return std::string(buf, r.ptr);
}

std::string Short(double v) {  // like %g
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 6);
  return std::string(buf, r.ptr);
}

// Escapes text for XML content and attribute values. Control characters
// (not allowed in XML 1.0) become spaces; bytes that are not valid UTF-8 and
// the non-characters U+FFFE / U+FFFF become '?', so that any title or file
// name yields a well-formed document.
std::string XmlText(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      switch (c) {
        case '&':
          out += "&amp;";
          break;
        case '<':
          out += "&lt;";
          break;
        case '>':
          out += "&gt;";
          break;
        case '"':
          out += "&quot;";
          break;
        case '\'':
          out += "&apos;";
          break;
        default:
          out.push_back(c < 0x20 ? ' ' : static_cast<char>(c));
      }
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;  // no overlong forms
      if (c == 0xED) hi = 0x9F;  // no surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;  // <= U+10FFFF
    }
    bool valid = len > 0 && i + len <= s.size();
    for (std::size_t j = 1; valid && j < len; ++j) {
      const auto b = static_cast<unsigned char>(s[i + j]);
      valid = j == 1 ? (b >= lo && b <= hi) : (b >= 0x80 && b <= 0xBF);
    }
    if (valid && len == 3 && c == 0xEF && static_cast<unsigned char>(s[i + 1]) == 0xBF &&
        static_cast<unsigned char>(s[i + 2]) >= 0xBE) {
      valid = false;  // U+FFFE, U+FFFF
    }
    if (valid) {
      out.append(s.substr(i, len));
      i += len;
    } else {
      out.push_back('?');
      ++i;
    }
  }
  return out;
}

std::string Ordinal(std::size_t k) {
  const std::size_t m100 = k % 100, m10 = k % 10;
  const char* suffix = "th";
  if (m100 < 11 || m100 > 13) {
    if (m10 == 1) suffix = "st";
    if (m10 == 2) suffix = "nd";
    if (m10 == 3) suffix = "rd";
  }
  return std::to_string(k) + suffix;
}

// A length of about `target` metres rounded down to 1, 2 or 5 x 10^n.
double NiceLength(double target) {
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  const double m = target / p;
  return (m >= 5 ? 5 : m >= 2 ? 2 : 1) * p;
}

std::string LengthLabel(double metres) {
  if (metres >= 1) return Short(metres) + " m";
  if (metres >= 1e-3) return Short(metres * 1e3) + " mm";
  return Short(metres * 1e6) + " \u00b5m";
}

std::string Micrometres(double metres) { return Fixed(metres * 1e6, 1) + " \u00b5m"; }

}  // namespace clawplan::svg
