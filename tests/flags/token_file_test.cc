#include "flags/token_file.h"

#include <fstream>

#include <gtest/gtest.h>

#include "support/temp_dir.h"

namespace clawplan::flags {
namespace {

TEST(TokenFile, TheTokenAloneSurroundingWhitespaceDropped) {
  const test_support::TempDir dir;
  auto read = [&](const std::string& text) {
    const std::string path = dir.File("t");
    std::ofstream(path, std::ios::binary) << text;
    return ReadTokenFile(path, "--token-file");
  };
  for (const std::string text : {"s3cret", "s3cret\n", "s3cret\r\n", "  s3cret \t\n\n"}) {
    Result<std::string> t = read(text);
    ASSERT_TRUE(t.ok()) << t.status().ToString();
    EXPECT_EQ(*t, "s3cret");
  }
  for (const std::string text : {"", "\n\n", "   "}) {
    Result<std::string> t = read(text);
    ASSERT_FALSE(t.ok());
    EXPECT_EQ(t.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(t.status().message().find("holds no token"), std::string::npos);
  }
  // Two lines or a space inside: refused, not cut at the first line.
  for (const std::string& text :
       std::vector<std::string>{"one\ntwo\n", "one two", std::string("a\0b", 3)}) {
    Result<std::string> t = read(text);
    ASSERT_FALSE(t.ok()) << text;
    EXPECT_NE(t.status().message().find("inside"), std::string::npos) << t.status().message();
  }
  Result<std::string> missing =
      ReadTokenFile(dir.File("none"), "CLAWPLAN_TOKEN_FILE (--token-file)");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(missing.status().message().rfind("CLAWPLAN_TOKEN_FILE (--token-file) ", 0), 0u);
}

}  // namespace
}  // namespace clawplan::flags
