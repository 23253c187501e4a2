#include "flags/token_file.h"

#include <fstream>
#include <sstream>

namespace clawplan::flags {
namespace {

bool IsSpaceOrControl(unsigned char c) { return c <= 0x20 || c == 0x7f; }

}  // namespace

Result<std::string> ReadTokenFile(const std::string& path, const std::string& origin) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return NotFound(origin + " " + path + ": cannot be read");
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  std::size_t begin = 0, end = text.size();
  while (begin < end && IsSpaceOrControl(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && IsSpaceOrControl(static_cast<unsigned char>(text[end - 1]))) --end;
  if (begin == end) return InvalidArgument(origin + " " + path + ": holds no token");
  for (std::size_t i = begin; i < end; ++i) {
    if (IsSpaceOrControl(static_cast<unsigned char>(text[i]))) {
      return InvalidArgument(origin + " " + path +
                             ": the token has whitespace or a control character inside (byte " +
                             std::to_string(i) + "); the file must hold the token alone");
    }
  }
  return text.substr(begin, end - begin);
}

}  // namespace clawplan::flags
