// The server's log lines: client strings escaped and bounded, text and JSON.
#include "server/log_line.h"

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/call_log.h"

namespace clawplan::service {
namespace {

TEST(LogLine, ClientStringsAreEscapedAndBounded) {
  EXPECT_EQ(EscapeForLog("wall 3"), "wall 3");
  EXPECT_EQ(EscapeForLog("a\"b\\c"), "a\\\"b\\\\c");
  EXPECT_EQ(EscapeForLog("line\r\nnext\tcol"), "line\\r\\nnext\\tcol");
  // A terminal escape sequence (clear screen, red) and DEL: no raw control byte.
  EXPECT_EQ(EscapeForLog("\x1b[2J\x1b[31mred\x7f"), "\\x1b[2J\\x1b[31mred\\x7f");
  EXPECT_EQ(EscapeForLog(std::string("nul\0byte", 8)), "nul\\x00byte");
  // Valid UTF-8 stays readable; invalid bytes and C1 controls do not pass.
  EXPECT_EQ(EscapeForLog("µm Straße 壁"), "µm Straße 壁");
  EXPECT_EQ(EscapeForLog("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(EscapeForLog("\xc2\x9b"
                         "2J"),
            "\\xc2\\x9b2J");                                   // U+009B, the 8-bit CSI
  EXPECT_EQ(EscapeForLog("\xe2\x82"), "\\xe2\\x82");           // cut sequence
  EXPECT_EQ(EscapeForLog("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate
  // 1 MB: kept to the bound, the rest counted.
  const std::string big(1 << 20, 'x');
  const std::string escaped = EscapeForLog(big);
  EXPECT_EQ(escaped, std::string(kMaxQuotedBytes, 'x') + "...(" +
                         std::to_string((1 << 20) - kMaxQuotedBytes) + " more bytes)");
  // A multi-byte character across the bound is not split.
  const std::string edge = std::string(kMaxQuotedBytes - 1, 'a') + "µ";
  EXPECT_EQ(EscapeForLog(edge), std::string(kMaxQuotedBytes - 1, 'a') + "\\xc2...(1 more bytes)");
}

TEST(LogLine, TextAndJsonCarryTheSameFields) {
  LogLine line;
  line.Plain("rpc", "Analyze").Plain("points", "400").Plain("total_s", "0.001200");
  line.Plain("graspable", "[3,4]").Quoted("frame", "scan \"7\"\n\x1b[31m");
  EXPECT_EQ(line.Text(),
            "rpc=Analyze points=400 total_s=0.001200 graspable=[3,4] "
            "frame=\"scan \\\"7\\\"\\n\\x1b[31m\"");
  const nlohmann::json j = nlohmann::json::parse("{" + line.JsonMembers() + "}");
  EXPECT_EQ(j["rpc"], "Analyze");
  EXPECT_EQ(j["points"], 400);  // numbers stay numbers
  EXPECT_DOUBLE_EQ(j["total_s"].get<double>(), 0.0012);
  EXPECT_EQ(j["graspable"], "[3,4]");
  EXPECT_EQ(j["frame"], "scan \\\"7\\\"\\n\\x1b[31m");  // the text format's escaped form
  EXPECT_EQ(line.JsonMembers().find('\x1b'), std::string::npos);
}

TEST(LogLine, ACallRecordQuotesTheFrameAndTheMessage) {
  CallRecord r;
  r.method = "Analyze";
  r.peer = "ipv4:127.0.0.1:4000";
  r.has_request = true;
  r.frame_id = std::string(100'000, 'f') + "\x1b]0;owned\x07";
  r.status = grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "fine_patches[0] ('\x1b[2J'): bad");
  r.extra = {{"patches", "2"}};
  const std::string text = FormatCallRecord(r);
  EXPECT_EQ(text.find('\x1b'), std::string::npos);
  EXPECT_EQ(text.find('\x07'), std::string::npos);
  EXPECT_LT(text.size(), 2 * kMaxQuotedBytes + 600);
  EXPECT_NE(text.find("rpc=Analyze peer=ipv4:127.0.0.1:4000 points=0"), std::string::npos);
  EXPECT_NE(text.find(" patches=2 frame=\"fff"), std::string::npos) << text;
  EXPECT_NE(text.find("more bytes)\" message=\"fine_patches[0] ('\\x1b[2J'): bad\""),
            std::string::npos)
      << text;
  const nlohmann::json j = nlohmann::json::parse("{" + CallRecordLine(r).JsonMembers() + "}");
  EXPECT_EQ(j["status"], "INVALID_ARGUMENT");
  EXPECT_EQ(j["patches"], 2);
}

}  // namespace
}  // namespace clawplan::service
