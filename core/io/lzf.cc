#include "io/lzf.h"

#include <cstdint>
#include <cstring>
#include <string>

namespace clawplan {
namespace {

Status Corrupt(std::size_t at, const std::string& why) {
  return DataLoss("corrupt LZF data at compressed byte " + std::to_string(at) + ": " + why);
}

}  // namespace

Status LzfDecompress(std::string_view compressed, std::span<char> out) {
  const auto* const in_begin = reinterpret_cast<const std::uint8_t*>(compressed.data());
  const std::uint8_t* const in_end = in_begin + compressed.size();
  const std::uint8_t* ip = in_begin;
  auto* const out_begin = reinterpret_cast<std::uint8_t*>(out.data());
  std::uint8_t* const out_end = out_begin + out.size();
  std::uint8_t* op = out_begin;

  while (ip < in_end) {
    const std::size_t chunk_at = static_cast<std::size_t>(ip - in_begin);
    const unsigned ctrl = *ip++;
    if (ctrl < 32) {  // literal run of ctrl + 1 bytes
      const std::size_t len = ctrl + 1;
      if (static_cast<std::size_t>(in_end - ip) < len) {
        return Corrupt(chunk_at, "a literal run of " + std::to_string(len) +
                                     " bytes runs past the end of the input");
      }
      if (static_cast<std::size_t>(out_end - op) < len) {
        return Corrupt(chunk_at, "the output would exceed the expected " +
                                     std::to_string(out.size()) + " bytes");
      }
      std::memcpy(op, ip, len);
      op += len;
      ip += len;
      continue;
    }
    // Back-reference.
    std::size_t len = ctrl >> 5;
    if (len == 7) {
      if (ip == in_end) {
        return Corrupt(chunk_at, "the input ends inside a back-reference");
      }
      len += *ip++;
    }
    if (ip == in_end) {
      return Corrupt(chunk_at, "the input ends inside a back-reference");
    }
    const std::size_t offset = ((ctrl & 0x1fu) << 8) + *ip++ + 1;
    len += 2;
    const std::size_t produced = static_cast<std::size_t>(op - out_begin);
    if (offset > produced) {
      return Corrupt(chunk_at, "a back-reference reaches " + std::to_string(offset) +
                                   " bytes back but only " + std::to_string(produced) +
                                   " bytes were decoded");
    }
    if (static_cast<std::size_t>(out_end - op) < len) {
      return Corrupt(chunk_at, "the output would exceed the expected " +
                                   std::to_string(out.size()) + " bytes");
    }
    const std::uint8_t* ref = op - offset;
    if (offset >= len) {
      std::memcpy(op, ref, len);
      op += len;
    } else {  // overlapping: repeats the last `offset` bytes
      for (std::size_t i = 0; i < len; ++i) *op++ = *ref++;
    }
  }
  if (op != out_end) {
    return DataLoss("corrupt LZF data: it decodes to " + std::to_string(op - out_begin) +
                    " bytes, expected " + std::to_string(out.size()));
  }
  return Status();
}

}  // namespace clawplan
