#include "clawplan/io/xyz_reader.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "io/patch_builder.h"

namespace clawplan {
namespace {

constexpr const char* kAxisName[3] = {"x", "y", "z"};

// Yields the fields of one line: separated by runs of blanks, or by one
// `delim` (',' or ';') with optional blanks around it. Two delimiters in a
// row give an empty field.
class FieldCursor {
 public:
  FieldCursor(std::string_view line, char delim) : line_(line), delim_(delim) {}

  bool Next(std::string_view* field) {
    if (done_) return false;
    while (i_ < line_.size() && IsScanBlank(line_[i_])) ++i_;
    const std::size_t start = i_;
    while (i_ < line_.size() && !IsScanBlank(line_[i_]) && line_[i_] != delim_) ++i_;
    *field = line_.substr(start, i_ - start);
    while (i_ < line_.size() && IsScanBlank(line_[i_])) ++i_;
    if (i_ < line_.size() && line_[i_] == delim_) {
      ++i_;
    } else if (i_ == line_.size()) {
      done_ = true;
    }
    if (field->size() >= 2 && field->front() == '"' && field->back() == '"') {
      *field = field->substr(1, field->size() - 2);
    }
    return true;
  }

 private:
  std::string_view line_;
  char delim_;
  std::size_t i_ = 0;
  bool done_ = false;
};

}  // namespace

Result<PointPatch> ReadXyz(std::string_view bytes, const ScanReadOptions& options,
                           std::string_view name) {
  if (bytes.empty()) {
    return InvalidArgument(ScanLocation(name) + ": file is empty");
  }
  PatchBuilder builder(options, name);
  {
    // The shortest data line, "1 2 3\n", has 6 bytes.
    std::size_t lines = 1;
    for (const char *p = bytes.data(), *end = p + bytes.size();
         (p = static_cast<const char*>(std::memchr(p, '\n', end - p))) != nullptr; ++p) {
      ++lines;
    }
    builder.Reserve(std::min(lines, bytes.size() / 6 + 1));
  }
  // A UTF-8 byte order mark, as spreadsheet programs write it.
  std::size_t pos = bytes.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  std::size_t line_no = 0;
  std::size_t index = 0;  // data lines so far
  std::string_view first_header;
  std::size_t header_lines = 0;
  while (pos < bytes.size()) {
    const char* nl =
        static_cast<const char*>(std::memchr(bytes.data() + pos, '\n', bytes.size() - pos));
    const std::size_t end =
        nl == nullptr ? bytes.size() : static_cast<std::size_t>(nl - bytes.data());
    std::string_view line = bytes.substr(pos, end - pos);
    pos = nl == nullptr ? bytes.size() : end + 1;
    ++line_no;
    while (!line.empty() && IsScanBlank(line.front())) line.remove_prefix(1);
    while (!line.empty() && IsScanBlank(line.back())) line.remove_suffix(1);
    if (line.empty() || line.front() == '#' || line.substr(0, 2) == "//") continue;

    const char delim = line.find(';') != std::string_view::npos ? ';' : ',';
    FieldCursor fields(line, delim);
    std::string_view field;
    double xyz[3] = {0, 0, 0};
    int parsed = 0;
    int bad_axis = -1;
    std::string_view bad_field;
    for (int axis = 0; axis < 3; ++axis) {
      if (!fields.Next(&field)) break;
      if (!ParseScanNumber(field, false, &xyz[axis])) {
        bad_axis = axis;
        bad_field = field;
        break;
      }
      ++parsed;
    }
    if (parsed == 3) {
      CLAWPLAN_RETURN_IF_ERROR(builder.Add(xyz[0], xyz[1], xyz[2], index, line_no));
      ++index;
      continue;
    }
    if (index == 0) {  // before the first data line: a header
      if (header_lines++ == 0) first_header = line;
      continue;
    }
    std::string message = ScanLocation(name, line_no) + ": ";
    if (bad_axis < 0) {
      message += "expected x y z but the line has only " + std::to_string(parsed) +
                 (parsed == 1 ? " value" : " values");
    } else if (bad_field.empty()) {
      message += std::string(kAxisName[bad_axis]) + " value is empty";
    } else {
      message += std::string(kAxisName[bad_axis]) + " value '" + QuoteForMessage(bad_field) +
                 "' is not a number";
      if (delim == ';' && bad_field.find(',') != std::string_view::npos) {
        message += " (decimal commas are not supported)";
      }
    }
    message +=
        " in '" + QuoteForMessage(line) + "' (after " + std::to_string(index) + " data lines)";
    return InvalidArgument(std::move(message));
  }
  if (index == 0) {
    std::string message =
        ScanLocation(name) + ": no data line: no line starts with three numbers x y z";
    if (header_lines > 0) {
      message += " (" + std::to_string(header_lines) + " header lines skipped, the first: '" +
                 QuoteForMessage(first_header) + "')";
    }
    return InvalidArgument(std::move(message));
  }
  return std::move(builder).FinishInferringGrid();
}

}  // namespace clawplan
