#include "server/log_line.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace clawplan::service {
namespace {

std::atomic<LogFormat> g_format{LogFormat::kText};

// Length of the valid UTF-8 sequence at s[i] encoding a code point that is
// safe on a terminal (not a C1 control), else 0.
std::size_t SafeUtf8At(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  std::size_t n = 0;
  unsigned cp = 0;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
    cp = c & 0x1F;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    cp = c & 0x0F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    cp = c & 0x07;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (b(i + k) & 0x3F);
  }
  const bool overlong = (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
  const bool surrogate = cp >= 0xD800 && cp <= 0xDFFF;
  if (overlong || surrogate || cp > 0x10FFFF || (cp >= 0x80 && cp <= 0x9F)) return 0;
  return n;
}

bool IsNumber(const std::string& v) {
  if (v.empty()) return false;
  char* end = nullptr;
  std::strtod(v.c_str(), &end);
  // JSON has no inf / nan and no leading '+' or hex.
  return end == v.c_str() + v.size() && v.find_first_of("nNiIxX+") == std::string::npos && v != "-";
}

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out.push_back('\\');
      out.push_back(ch);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out.push_back(ch);
    }
  }
  out.push_back('"');
  return out;
}

}  // namespace

std::string EscapeForLog(const std::string& value) {
  std::string out;
  const std::size_t keep = std::min(value.size(), kMaxQuotedBytes);
  std::size_t i = 0;
  while (i < keep) {
    const unsigned char c = static_cast<unsigned char>(value[i]);
    if (c == '"' || c == '\\') {
      out.push_back('\\');
      out.push_back(static_cast<char>(c));
      ++i;
    } else if (c == '\n') {
      out += "\\n";
      ++i;
    } else if (c == '\r') {
      out += "\\r";
      ++i;
    } else if (c == '\t') {
      out += "\\t";
      ++i;
    } else if (c >= 0x20 && c < 0x7F) {
      out.push_back(static_cast<char>(c));
      ++i;
    } else if (const std::size_t n = c >= 0x80 ? SafeUtf8At(value, i) : 0; n > 0 && i + n <= keep) {
      out.append(value, i, n);
      i += n;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
      ++i;
    }
  }
  if (value.size() > keep) {
    out += "...(" + std::to_string(value.size() - keep) + " more bytes)";
  }
  return out;
}

LogLine& LogLine::Plain(const std::string& key, std::string value) {
  fields_.push_back({key, std::move(value), false});
  return *this;
}

LogLine& LogLine::Quoted(const std::string& key, const std::string& value) {
  fields_.push_back({key, EscapeForLog(value), true});
  return *this;
}

std::string LogLine::Text() const {
  std::string out;
  for (const Field& f : fields_) {
    if (!out.empty()) out.push_back(' ');
    out += f.key + "=" + (f.quoted ? "\"" + f.value + "\"" : f.value);
  }
  return out;
}

std::string LogLine::JsonMembers() const {
  std::string out;
  for (const Field& f : fields_) {
    if (!out.empty()) out.push_back(',');
    // A quoted value is the text format's escaped text (free of control
    // characters), as a JSON string of its own.
    out +=
        JsonString(f.key) + ":" + (!f.quoted && IsNumber(f.value) ? f.value : JsonString(f.value));
  }
  return out;
}

void SetUpServerLogging(LogFormat format, const std::string& level) {
  g_format.store(format);
  auto logger = spdlog::stderr_logger_mt("grasp_server");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern(format == LogFormat::kJson
                          ? "{\"time\":\"%Y-%m-%dT%H:%M:%S.%eZ\",\"level\":\"%l\",%v}"
                          : "%Y-%m-%dT%H:%M:%S.%eZ %^%l%$ %v",
                      spdlog::pattern_time_type::utc);
  spdlog::set_level(spdlog::level::from_str(level));
}

LogFormat CurrentLogFormat() { return g_format.load(); }

namespace {
std::string Body(const LogLine& line) {
  return CurrentLogFormat() == LogFormat::kJson ? line.JsonMembers() : line.Text();
}
}  // namespace

void LogInfo(const LogLine& line) { spdlog::info("{}", Body(line)); }
void LogWarn(const LogLine& line) { spdlog::warn("{}", Body(line)); }
void LogDebug(const LogLine& line) {
  if (spdlog::should_log(spdlog::level::debug)) spdlog::debug("{}", Body(line));
}

void LogMessage(bool warn, const std::string& message) {
  const std::string body =
      CurrentLogFormat() == LogFormat::kJson ? "\"message\":" + JsonString(message) : message;
  if (warn) {
    spdlog::warn("{}", body);
  } else {
    spdlog::info("{}", body);
  }
}

}  // namespace clawplan::service
