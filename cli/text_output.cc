#include "cli/text_output.h"

#include <cstdio>
#include <fstream>

namespace clawplan::cli {

Status WriteTextOutput(const std::string& path_or_dash, std::string_view text) {
  if (path_or_dash == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return Status::Ok();
  }
  std::ofstream os(path_or_dash, std::ios::binary | std::ios::trunc);
  os << text;
  os.close();
  if (!os) return Status(StatusCode::kUnavailable, "cannot write " + path_or_dash);
  return Status::Ok();
}

}  // namespace clawplan::cli
