// LZF decompressor: hand-made streams for every chunk kind, every corruption
// the decoder must catch, and round trips through a small test compressor.
#include "io/lzf.h"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace clawplan {
namespace {

using ::testing::HasSubstr;

std::string Bytes(std::initializer_list<int> values) {
  std::string s;
  for (int v : values) s.push_back(static_cast<char>(v));
  return s;
}

Result<std::string> Decompress(const std::string& in, std::size_t out_size) {
  std::string out(out_size, '\0');
  Status st = LzfDecompress(in, std::span<char>(out.data(), out.size()));
  if (!st.ok()) return st;
  return out;
}

// A simple greedy LZF compressor (brute-force match search) used only to
// produce valid streams with back-references of every length and distance.
std::string Compress(const std::string& in) {
  std::string out;
  std::string literal;
  auto flush = [&]() {
    for (std::size_t i = 0; i < literal.size(); i += 32) {
      const std::size_t n = std::min<std::size_t>(32, literal.size() - i);
      out.push_back(static_cast<char>(n - 1));
      out.append(literal, i, n);
    }
    literal.clear();
  };
  std::size_t i = 0;
  while (i < in.size()) {
    std::size_t best_len = 0, best_off = 0;
    const std::size_t max_off = std::min<std::size_t>(i, 2048);
    for (std::size_t off = 1; off <= max_off; ++off) {
      std::size_t len = 0;
      while (len < 264 && i + len < in.size() && in[i + len] == in[i - off + len]) ++len;
      if (len > best_len) {
        best_len = len;
        best_off = off;
        if (len == 264) break;
      }
    }
    if (best_len < 3) {
      literal.push_back(in[i++]);
      continue;
    }
    flush();
    const std::size_t len = best_len - 2;  // stored length
    const std::size_t off = best_off - 1;
    if (len < 7) {
      out.push_back(static_cast<char>((len << 5) | (off >> 8)));
    } else {
      out.push_back(static_cast<char>((7 << 5) | (off >> 8)));
      out.push_back(static_cast<char>(len - 7));
    }
    out.push_back(static_cast<char>(off & 0xff));
    i += best_len;
  }
  flush();
  return out;
}

TEST(LzfTest, LiteralRun) {
  Result<std::string> r = Decompress(Bytes({2, 'a', 'b', 'c'}), 3);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(*r, "abc");
}

TEST(LzfTest, LongestLiteralRun) {
  std::string in(1, static_cast<char>(31));
  for (int i = 0; i < 32; ++i) in.push_back(static_cast<char>('A' + i));
  Result<std::string> r = Decompress(in, 32);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(*r, in.substr(1));
}

TEST(LzfTest, OverlappingBackReferenceRepeatsPattern) {
  // "ab", then copy 1+2 = 3 bytes from 2 back -> "ababa".
  Result<std::string> r = Decompress(Bytes({1, 'a', 'b', (1 << 5) | 0, 1}), 5);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(*r, "ababa");
}

TEST(LzfTest, ExtendedLengthBackReference) {
  // "x", then len 7 + 10 + 2 = 19 bytes from 1 back.
  Result<std::string> r = Decompress(Bytes({0, 'x', 7 << 5, 10, 0}), 20);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(*r, std::string(20, 'x'));
}

TEST(LzfTest, FarBackReferenceUsesHighOffsetBits) {
  std::string text;
  for (int i = 0; i < 300; ++i) text.push_back(static_cast<char>(i * 7 + 3));
  std::string in;
  for (std::size_t i = 0; i < text.size(); i += 32) {
    const std::size_t n = std::min<std::size_t>(32, text.size() - i);
    in.push_back(static_cast<char>(n - 1));
    in.append(text, i, n);
  }
  // Copy 3 bytes from 300 back (offset - 1 = 299 = 0x12b).
  in += Bytes({(1 << 5) | 0x01, 0x2b});
  Result<std::string> r = Decompress(in, 303);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->substr(300), text.substr(0, 3));
}

TEST(LzfTest, EmptyStreamToEmptyOutput) {
  Result<std::string> r = Decompress("", 0);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->empty());
}

void ExpectCorrupt(const std::string& in, std::size_t out_size, const char* reason) {
  Result<std::string> r = Decompress(in, out_size);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kDataLoss);
  EXPECT_THAT(r.status().message(), HasSubstr("corrupt LZF"));
  EXPECT_THAT(r.status().message(), HasSubstr(reason));
}

TEST(LzfTest, LiteralPastEndOfInput) {
  ExpectCorrupt(Bytes({5, 'a', 'b'}), 6, "past the end of the input");
}

TEST(LzfTest, LiteralPastEndOfOutput) {
  ExpectCorrupt(Bytes({3, 'a', 'b', 'c', 'd'}), 2, "output would exceed");
}

TEST(LzfTest, BackReferenceBeforeStartOfOutput) {
  ExpectCorrupt(Bytes({0, 'a', (1 << 5) | 0, 5}), 4, "only 1 bytes were decoded");
  ExpectCorrupt(Bytes({(1 << 5) | 0, 0}), 3, "back-reference reaches");
}

TEST(LzfTest, BackReferencePastEndOfOutput) {
  ExpectCorrupt(Bytes({0, 'a', 7 << 5, 200, 0}), 10, "output would exceed");
}

TEST(LzfTest, InputEndsInsideBackReference) {
  ExpectCorrupt(Bytes({0, 'a', 1 << 5}), 4, "ends inside a back-reference");
  ExpectCorrupt(Bytes({0, 'a', 7 << 5}), 20, "ends inside a back-reference");
  ExpectCorrupt(Bytes({0, 'a', 7 << 5, 3}), 20, "ends inside a back-reference");
}

TEST(LzfTest, ShortOutputIsAnError) {
  ExpectCorrupt(Bytes({1, 'a', 'b'}), 3, "decodes to 2 bytes, expected 3");
  ExpectCorrupt("", 1, "decodes to 0 bytes, expected 1");
}

TEST(LzfTest, RoundTripsTestCompressor) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    std::string text;
    const int n = 1 + static_cast<int>(rng() % 3000);
    // Mix of runs, repeats and noise, so every chunk kind appears.
    while (static_cast<int>(text.size()) < n) {
      switch (rng() % 3) {
        case 0:
          text.append(1 + rng() % 300, static_cast<char>(rng()));
          break;
        case 1:
          if (!text.empty()) {
            const std::size_t from = rng() % text.size();
            text += text.substr(from, 1 + rng() % 100);
          }
          break;
        default:
          for (int k = 0; k < 20; ++k) text.push_back(static_cast<char>(rng()));
      }
    }
    const std::string packed = Compress(text);
    Result<std::string> r = Decompress(packed, text.size());
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    EXPECT_EQ(*r, text);
    // One byte less or more of expected output is corruption, never UB.
    EXPECT_FALSE(Decompress(packed, text.size() - 1).ok());
    EXPECT_FALSE(Decompress(packed, text.size() + 1).ok());
  }
}

TEST(LzfTest, RandomCorruptionNeverReadsOrWritesOutOfBounds) {
  std::mt19937 rng(11);
  std::string text;
  for (int i = 0; i < 2000; ++i) text.push_back(static_cast<char>("abcab"[rng() % 5]));
  const std::string packed = Compress(text);
  int failures = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::string bad = packed;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < flips; ++k) bad[rng() % bad.size()] = static_cast<char>(rng());
    if (rng() % 4 == 0) bad.resize(rng() % bad.size());
    // Exact size in a tight buffer: ASan/valgrind catch any overrun.
    std::vector<char> out(text.size());
    if (!LzfDecompress(bad, out).ok()) ++failures;
  }
  EXPECT_GT(failures, 0);
}

TEST(LzfTest, MaxDecompressedSizeBoundsRealStreams) {
  const std::string zeros(100000, '\0');
  const std::string packed = Compress(zeros);
  EXPECT_LE(zeros.size(), LzfMaxDecompressedSize(packed.size()));
  EXPECT_LE(LzfMaxDecompressedSize(10), 88u * 10 + 264);
}

}  // namespace
}  // namespace clawplan
