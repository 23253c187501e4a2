// LZF decompression (the format of Marc Lehmann's liblzf), as used by the
// DATA binary_compressed flavour of PCD files.
//
// The stream is a sequence of chunks, each starting with a control byte c:
//   c < 32   a literal run: the next c + 1 input bytes are copied to the
//            output.
//   c >= 32  a back-reference: len = c >> 5; if len == 7 the next input byte
//            is added to len. The next input byte b gives the distance
//            offset = ((c & 0x1f) << 8) + b + 1 back from the current end of
//            the output, and len + 2 bytes are copied from there (the source
//            may overlap the bytes being written, which repeats a pattern).
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "clawplan/status.h"

namespace clawplan {

// Decompresses `compressed` into `out`. Succeeds only if the stream is valid
// and decodes to exactly out.size() bytes. Any corruption (a literal run or a
// back-reference running past the end of the input, a back-reference before
// the start of the output, more or fewer output bytes than out.size()) is
// DATA_LOSS with a message giving the input offset and the reason; the
// function never reads outside `compressed` nor writes outside `out`. On
// error the content of `out` is unspecified.
Status LzfDecompress(std::string_view compressed, std::span<char> out);

// Upper bound of the decompressed size of `compressed_size` bytes of LZF
// (the best case is a 3-byte back-reference producing 264 bytes), used to
// reject absurd declared sizes before allocating.
constexpr std::size_t LzfMaxDecompressedSize(std::size_t compressed_size) {
  return compressed_size / 3 * 264 + 264;
}

}  // namespace clawplan
