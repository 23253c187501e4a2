// LogLine: one structured line of grasp_server's log, as key=value text
// (the default) or as one JSON object (--log-format json), with every
// value that came from a client made safe to print.
//
//   text: 2026-12-17T07:30:00.123Z info rpc=Analyze peer=... status=OK frame="wall 3"
//   json: {"time":"2026-12-17T07:30:00.123Z","level":"info","rpc":"Analyze",...}
//
// Times are UTC with the zone written ("Z"). A quoted value (frame ids,
// messages: anything a client can choose) has its control characters
// escaped (\n, \r, \t, \xHH; terminal escape sequences start with one),
// as well as bytes that are not valid UTF-8 and the C1 controls, and is cut
// after kMaxQuotedBytes bytes with the number of bytes left out, so a 1 MB
// frame_id costs the log one short line.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace clawplan::service {

enum class LogFormat { kText, kJson };

// Bytes of a quoted value kept in a line (the rest is counted, not kept).
inline constexpr std::size_t kMaxQuotedBytes = 512;

class LogLine {
 public:
  // A value written as is: numbers, and words the server chose itself
  // (method and code names, "yes"/"no"). Keys are the server's too.
  LogLine& Plain(const std::string& key, std::string value);
  // A value that may come from a client, written quoted and escaped.
  LogLine& Quoted(const std::string& key, const std::string& value);

  // key=value pairs separated by spaces; quoted values in double quotes.
  std::string Text() const;
  // The members of a JSON object, without its braces: "key":value,...
  // (plain values that are numbers stay numbers; everything else is a
  // JSON string).
  std::string JsonMembers() const;

 private:
  struct Field {
    std::string key, value;
    bool quoted;
  };
  std::vector<Field> fields_;
};

// `value` escaped as LogLine does for a quoted value, without the quotes.
std::string EscapeForLog(const std::string& value);

// Sets up spdlog's default logger on stderr for `format` at `level`
// ("info", ...): UTC times with the zone.
void SetUpServerLogging(LogFormat format, const std::string& level);
LogFormat CurrentLogFormat();

// Writes `line` at info (or warn) level in the current format.
void LogInfo(const LogLine& line);
void LogWarn(const LogLine& line);
void LogDebug(const LogLine& line);
// A free-text message (start-up, signals) as one line: text, or
// {"time":...,"level":...,"message":"..."}.
void LogMessage(bool warn, const std::string& message);

}  // namespace clawplan::service
