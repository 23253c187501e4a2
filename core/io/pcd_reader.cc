#include "clawplan/io/pcd_reader.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "io/lzf.h"
#include "io/patch_builder.h"

namespace clawplan {
namespace {

enum class DataKind { kAscii, kBinary, kBinaryCompressed };

struct Field {
  std::string name;
  char type = 'F';         // F, I or U
  std::uint64_t size = 4;  // bytes per value: 1, 2, 4 or 8
  std::uint64_t count = 1;
};

struct Header {
  std::vector<Field> fields;
  std::uint64_t width = 0;
  std::uint64_t height = 0;
  std::uint64_t points = 0;
  DataKind data = DataKind::kAscii;
  std::size_t data_offset = 0;  // first byte after the DATA line
  std::size_t data_line = 0;    // 1-based line number of the DATA line
  int xyz[3] = {-1, -1, -1};    // field index of x, y, z
};

constexpr std::uint64_t kMaxCount = std::uint64_t{1} << 24;
// Longest header line accepted; real ones are a few hundred bytes. Keeps a
// non-PCD file from being tokenized into a huge vector.
constexpr std::size_t kMaxHeaderLine = std::size_t{1} << 20;
constexpr const char* kAxisName[3] = {"x", "y", "z"};

bool EqualsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

template <typename T>
T LoadLittleEndian(const char* p) {
  static_assert(sizeof(T) == 4 || sizeof(T) == 8);
  using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  U u;
  std::memcpy(&u, p, sizeof(U));
  if constexpr (std::endian::native == std::endian::big) {
    U r = 0;
    for (std::size_t i = 0; i < sizeof(U); ++i) {
      r = (r << 8) | ((u >> (8 * i)) & 0xff);
    }
    u = r;
  }
  T t;
  std::memcpy(&t, &u, sizeof(T));
  return t;
}

double LoadCoordinate(const char* p, std::uint64_t size) {
  return size == 4 ? static_cast<double>(LoadLittleEndian<float>(p)) : LoadLittleEndian<double>(p);
}

std::string FieldList(const std::vector<Field>& fields) {
  std::string s;
  for (const Field& f : fields) {
    if (!s.empty()) s += ' ';
    s += f.name;
  }
  return s;
}

class PcdParser {
 public:
  PcdParser(std::string_view bytes, const ScanReadOptions& options, std::string_view name)
      : bytes_(bytes), name_(name), builder_(options, name) {}

  Result<PointPatch> Parse() {
    if (bytes_.empty()) return Error(StatusCode::kInvalidArgument, 0, "file is empty");
    Header h;
    CLAWPLAN_RETURN_IF_ERROR(ParseHeader(&h));
    switch (h.data) {
      case DataKind::kAscii:
        CLAWPLAN_RETURN_IF_ERROR(ReadAscii(h));
        break;
      case DataKind::kBinary:
        CLAWPLAN_RETURN_IF_ERROR(ReadBinary(h));
        break;
      case DataKind::kBinaryCompressed:
        CLAWPLAN_RETURN_IF_ERROR(ReadCompressed(h));
        break;
    }
    const bool organized = h.height > 1;
    return std::move(builder_).Finish(organized ? h.width : 0, organized ? h.height : 0);
  }

 private:
  Status Error(StatusCode code, std::size_t line, const std::string& message) const {
    return Status(code, ScanLocation(name_, line) + ": " + message);
  }

  // The header lines as read, before they are checked against each other.
  struct HeaderLines {
    std::vector<std::string> sizes, types, counts;
    std::size_t size_line = 0, type_line = 0, count_line = 0, fields_line = 0;  // 0: none
    bool seen_version = false, seen_viewpoint = false;
    bool has_width = false, has_height = false, has_points = false;
    bool has_data = false;
  };

  // The header up to the DATA line, checked: fields, point count and grid.
  Status ParseHeader(Header* h);
  // One header line (tokens `tok`, not a comment) by its keyword; any other
  // keyword is an error.
  Status ParseHeaderLine(const std::vector<std::string_view>& tok, std::string_view line,
                         std::size_t line_no, HeaderLines& raw, Header* h);
  // INVALID_ARGUMENT "duplicate KEY line".
  Status Duplicate(std::string_view key, std::size_t line_no) const;
  // "KEY N" (WIDTH, HEIGHT, POINTS), once, N a non-negative integer.
  Status ReadSingleUint(const std::vector<std::string_view>& tok, std::size_t line_no,
                        std::uint64_t* out, bool* seen) const;
  // "KEY V..." (SIZE, TYPE, COUNT), once, values kept for ValidateFields.
  Status ReadList(const std::vector<std::string_view>& tok, std::size_t line_no,
                  std::vector<std::string>* out, std::size_t* where) const;
  // "VERSION 0.7" (or 0.6, 0.5), once.
  Status ParseVersion(const std::vector<std::string_view>& tok, std::size_t line_no,
                      HeaderLines& raw) const;
  // "FIELDS NAME..." (or COLUMNS), once: h->fields named.
  Status ParseFieldNames(const std::vector<std::string_view>& tok, std::size_t line_no,
                         HeaderLines& raw, Header* h) const;
  // "VIEWPOINT tx ty tz qw qx qy qz", once (checked, not used).
  Status ParseViewpoint(const std::vector<std::string_view>& tok, std::string_view line,
                        std::size_t line_no, HeaderLines& raw) const;
  // "DATA ascii|binary|binary_compressed": h->data; raw.has_data.
  Status ParseData(const std::vector<std::string_view>& tok, std::size_t line_no, HeaderLines& raw,
                   Header* h) const;
  // h->points, h->width and h->height from POINTS, WIDTH and HEIGHT.
  Status ResolvePointCount(Header* h, const HeaderLines& raw) const;
  // SIZE, TYPE and COUNT against FIELDS, into h->fields; h->xyz located and
  // checked.
  Status ValidateFields(Header* h, const HeaderLines& raw) const;
  // Field i's SIZE, TYPE and COUNT (those given), checked.
  Status ApplyFieldLists(std::size_t i, const HeaderLines& raw, Field* field) const;
  // x, y and z present, each F with COUNT 1.
  Status CheckCoordinateFields(const Header& h) const;
  Status ReadAscii(const Header& h);
  Status ReadBinary(const Header& h);
  Status ReadCompressed(const Header& h);

  std::string_view bytes_;
  std::string name_;
  PatchBuilder builder_;
};

Status PcdParser::ParseHeader(Header* h) {
  HeaderLines raw;
  std::vector<std::string_view> tok;
  std::size_t pos = 0;
  std::size_t line_no = 0;
  while (pos < bytes_.size()) {
    const std::size_t nl = bytes_.find('\n', pos);
    const std::size_t end = nl == std::string_view::npos ? bytes_.size() : nl;
    const std::string_view line = bytes_.substr(pos, end - pos);
    pos = nl == std::string_view::npos ? bytes_.size() : nl + 1;
    ++line_no;
    if (line.size() > kMaxHeaderLine) {
      return Error(StatusCode::kInvalidArgument, line_no,
                   "header line of " + std::to_string(line.size()) + " bytes is longer than " +
                       std::to_string(kMaxHeaderLine) + " (is this a PCD file?)");
    }
    SplitScanTokens(line, &tok);
    if (tok.empty() || tok[0].front() == '#') continue;
    CLAWPLAN_RETURN_IF_ERROR(ParseHeaderLine(tok, line, line_no, raw, h));
    if (raw.has_data) {
      h->data_offset = pos;
      h->data_line = line_no;
      break;
    }
  }
  if (!raw.has_data) {
    return Error(StatusCode::kDataLoss, 0,
                 "the PCD header ends without a DATA line (truncated file?)");
  }
  if (raw.fields_line == 0) {
    return Error(StatusCode::kInvalidArgument, 0, "the PCD header has no FIELDS line");
  }
  CLAWPLAN_RETURN_IF_ERROR(ValidateFields(h, raw));
  return ResolvePointCount(h, raw);
}

Status PcdParser::ParseHeaderLine(const std::vector<std::string_view>& tok, std::string_view line,
                                  std::size_t line_no, HeaderLines& raw, Header* h) {
  const std::string_view key = tok[0];
  if (EqualsIgnoreCase(key, "VERSION")) return ParseVersion(tok, line_no, raw);
  if (EqualsIgnoreCase(key, "FIELDS") || EqualsIgnoreCase(key, "COLUMNS")) {
    return ParseFieldNames(tok, line_no, raw, h);
  }
  if (EqualsIgnoreCase(key, "SIZE")) return ReadList(tok, line_no, &raw.sizes, &raw.size_line);
  if (EqualsIgnoreCase(key, "TYPE")) return ReadList(tok, line_no, &raw.types, &raw.type_line);
  if (EqualsIgnoreCase(key, "COUNT")) return ReadList(tok, line_no, &raw.counts, &raw.count_line);
  if (EqualsIgnoreCase(key, "WIDTH"))
    return ReadSingleUint(tok, line_no, &h->width, &raw.has_width);
  if (EqualsIgnoreCase(key, "HEIGHT")) {
    return ReadSingleUint(tok, line_no, &h->height, &raw.has_height);
  }
  if (EqualsIgnoreCase(key, "POINTS")) {
    return ReadSingleUint(tok, line_no, &h->points, &raw.has_points);
  }
  if (EqualsIgnoreCase(key, "VIEWPOINT")) return ParseViewpoint(tok, line, line_no, raw);
  if (EqualsIgnoreCase(key, "DATA")) return ParseData(tok, line_no, raw, h);
  return Error(StatusCode::kInvalidArgument, line_no,
               "unknown PCD header keyword '" + QuoteForMessage(key) + "' (is this a PCD file?)");
}

Status PcdParser::Duplicate(std::string_view key, std::size_t line_no) const {
  return Error(StatusCode::kInvalidArgument, line_no, "duplicate " + std::string(key) + " line");
}

Status PcdParser::ReadSingleUint(const std::vector<std::string_view>& tok, std::size_t line_no,
                                 std::uint64_t* out, bool* seen) const {
  const std::string_view key = tok[0];
  const std::size_t nvalues = tok.size() - 1;
  if (*seen) return Duplicate(key, line_no);
  *seen = true;
  if (nvalues != 1) {
    return Error(StatusCode::kInvalidArgument, line_no,
                 std::string(key) + " needs one value, got " + std::to_string(nvalues));
  }
  const std::optional<std::uint64_t> v = ParseScanUint(tok[1]);
  if (!v) {
    return Error(StatusCode::kInvalidArgument, line_no,
                 std::string(key) + " value '" + QuoteForMessage(tok[1]) +
                     "' is not a non-negative integer");
  }
  *out = *v;
  return Status();
}

Status PcdParser::ReadList(const std::vector<std::string_view>& tok, std::size_t line_no,
                           std::vector<std::string>* out, std::size_t* where) const {
  if (*where != 0) return Duplicate(tok[0], line_no);
  *where = line_no;
  out->assign(tok.begin() + 1, tok.end());
  return Status();
}

Status PcdParser::ParseVersion(const std::vector<std::string_view>& tok, std::size_t line_no,
                               HeaderLines& raw) const {
  if (raw.seen_version) return Duplicate(tok[0], line_no);
  raw.seen_version = true;
  const std::size_t nvalues = tok.size() - 1;
  double v = 0;
  if (nvalues != 1 || !ParseScanNumber(tok[1], false, &v) || v < 0.5 - 1e-9 || v > 0.7 + 1e-9) {
    return Error(StatusCode::kInvalidArgument, line_no,
                 "unsupported PCD VERSION '" + QuoteForMessage(nvalues > 0 ? tok[1] : "") +
                     "' (expected 0.7, or the older 0.6 / 0.5)");
  }
  return Status();
}

Status PcdParser::ParseFieldNames(const std::vector<std::string_view>& tok, std::size_t line_no,
                                  HeaderLines& raw, Header* h) const {
  if (raw.fields_line != 0) return Duplicate(tok[0], line_no);
  raw.fields_line = line_no;
  if (tok.size() == 1) {
    return Error(StatusCode::kInvalidArgument, line_no, "FIELDS names no field");
  }
  h->fields.clear();
  for (std::size_t i = 1; i < tok.size(); ++i) {
    Field f;
    f.name = std::string(tok[i]);
    h->fields.push_back(std::move(f));
  }
  return Status();
}

Status PcdParser::ParseViewpoint(const std::vector<std::string_view>& tok, std::string_view line,
                                 std::size_t line_no, HeaderLines& raw) const {
  if (raw.seen_viewpoint) return Duplicate(tok[0], line_no);
  raw.seen_viewpoint = true;
  bool ok = tok.size() - 1 == 7;
  for (std::size_t i = 1; ok && i < tok.size(); ++i) {
    double v = 0;
    ok = ParseScanNumber(tok[i], false, &v);
  }
  if (!ok) {
    return Error(
        StatusCode::kInvalidArgument, line_no,
        "VIEWPOINT needs 7 numbers (tx ty tz qw qx qy qz), got '" + QuoteForMessage(line) + "'");
  }
  return Status();
}

Status PcdParser::ParseData(const std::vector<std::string_view>& tok, std::size_t line_no,
                            HeaderLines& raw, Header* h) const {
  if (tok.size() - 1 != 1) {
    return Error(StatusCode::kInvalidArgument, line_no,
                 "DATA needs one value (ascii, binary or binary_compressed)");
  }
  if (EqualsIgnoreCase(tok[1], "ascii")) {
    h->data = DataKind::kAscii;
  } else if (EqualsIgnoreCase(tok[1], "binary")) {
    h->data = DataKind::kBinary;
  } else if (EqualsIgnoreCase(tok[1], "binary_compressed")) {
    h->data = DataKind::kBinaryCompressed;
  } else {
    return Error(StatusCode::kInvalidArgument, line_no,
                 "unknown DATA kind '" + QuoteForMessage(tok[1]) +
                     "' (expected ascii, binary or binary_compressed)");
  }
  raw.has_data = true;
  return Status();
}

Status PcdParser::ResolvePointCount(Header* h, const HeaderLines& raw) const {
  if (!raw.has_width && !raw.has_height) {
    if (!raw.has_points) {
      return Error(StatusCode::kInvalidArgument, 0,
                   "the PCD header has neither POINTS nor WIDTH / HEIGHT");
    }
    h->width = h->points;
    h->height = 1;
    return Status();
  }
  if (!raw.has_width) {
    return Error(StatusCode::kInvalidArgument, 0, "the PCD header has HEIGHT but no WIDTH");
  }
  if (!raw.has_height) h->height = 1;
  std::uint64_t wh = 0;
  if (__builtin_mul_overflow(h->width, h->height, &wh)) {
    return Error(StatusCode::kInvalidArgument, 0,
                 "WIDTH x HEIGHT = " + std::to_string(h->width) + " x " +
                     std::to_string(h->height) + " overflows");
  }
  if (!raw.has_points) {
    h->points = wh;
  } else if (h->points != wh) {
    return Error(StatusCode::kInvalidArgument, 0,
                 "POINTS " + std::to_string(h->points) +
                     " differs from WIDTH x HEIGHT = " + std::to_string(h->width) + " x " +
                     std::to_string(h->height) + " = " + std::to_string(wh));
  }
  return Status();
}

Status PcdParser::ValidateFields(Header* h, const HeaderLines& raw) const {
  const std::size_t n = h->fields.size();
  auto check_len = [&](const std::vector<std::string>& v, std::size_t line,
                       const char* what) -> Status {
    if (line != 0 && v.size() != n) {
      return Error(StatusCode::kInvalidArgument, line,
                   std::string(what) + " lists " + std::to_string(v.size()) +
                       " values but FIELDS names " + std::to_string(n) + " fields (" +
                       FieldList(h->fields) + ")");
    }
    return Status();
  };
  CLAWPLAN_RETURN_IF_ERROR(check_len(raw.sizes, raw.size_line, "SIZE"));
  CLAWPLAN_RETURN_IF_ERROR(check_len(raw.types, raw.type_line, "TYPE"));
  CLAWPLAN_RETURN_IF_ERROR(check_len(raw.counts, raw.count_line, "COUNT"));
  for (std::size_t i = 0; i < n; ++i) {
    CLAWPLAN_RETURN_IF_ERROR(ApplyFieldLists(i, raw, &h->fields[i]));
    for (int axis = 0; axis < 3; ++axis) {
      if (h->fields[i].name != kAxisName[axis]) continue;
      if (h->xyz[axis] >= 0) {
        return Error(
            StatusCode::kInvalidArgument, 0,
            "FIELDS names '" + h->fields[i].name + "' twice (" + FieldList(h->fields) + ")");
      }
      h->xyz[axis] = static_cast<int>(i);
    }
  }
  return CheckCoordinateFields(*h);
}

Status PcdParser::ApplyFieldLists(std::size_t i, const HeaderLines& raw, Field* field) const {
  Field& f = *field;
  if (raw.size_line != 0) {
    const std::optional<std::uint64_t> s = ParseScanUint(raw.sizes[i]);
    if (!s || (*s != 1 && *s != 2 && *s != 4 && *s != 8)) {
      return Error(StatusCode::kInvalidArgument, raw.size_line,
                   "field '" + QuoteForMessage(f.name) + "' has SIZE '" +
                       QuoteForMessage(raw.sizes[i]) + "' (expected 1, 2, 4 or 8)");
    }
    f.size = *s;
  }
  if (raw.type_line != 0) {
    const std::string& t = raw.types[i];
    if (t.size() != 1 ||
        (t[0] != 'F' && t[0] != 'I' && t[0] != 'U' && t[0] != 'f' && t[0] != 'i' && t[0] != 'u')) {
      return Error(StatusCode::kInvalidArgument, raw.type_line,
                   "field '" + QuoteForMessage(f.name) + "' has TYPE '" + QuoteForMessage(t) +
                       "' (expected F, I or U)");
    }
    f.type = static_cast<char>(t[0] >= 'a' ? t[0] - 'a' + 'A' : t[0]);
  }
  if (f.type == 'F' && f.size != 4 && f.size != 8) {
    return Error(StatusCode::kInvalidArgument, raw.size_line,
                 "field '" + QuoteForMessage(f.name) + "' has TYPE F with SIZE " +
                     std::to_string(f.size) + " (expected 4 or 8)");
  }
  if (raw.count_line != 0) {
    const std::optional<std::uint64_t> c = ParseScanUint(raw.counts[i]);
    if (!c || *c == 0 || *c > kMaxCount) {
      return Error(StatusCode::kInvalidArgument, raw.count_line,
                   "field '" + QuoteForMessage(f.name) + "' has COUNT '" +
                       QuoteForMessage(raw.counts[i]) + "' (expected 1 to " +
                       std::to_string(kMaxCount) + ")");
    }
    f.count = *c;
  }
  return Status();
}

Status PcdParser::CheckCoordinateFields(const Header& h) const {
  for (int axis = 0; axis < 3; ++axis) {
    if (h.xyz[axis] < 0) {
      return Error(StatusCode::kInvalidArgument, 0,
                   std::string("missing field '") + kAxisName[axis] +
                       "': a scan needs x, y and z (FIELDS " + FieldList(h.fields) + ")");
    }
    const Field& f = h.fields[static_cast<std::size_t>(h.xyz[axis])];
    if (f.type != 'F' || f.count != 1) {
      return Error(StatusCode::kInvalidArgument, 0,
                   std::string("field '") + kAxisName[axis] + "' is " + f.type + " " +
                       std::to_string(f.size) + " with COUNT " + std::to_string(f.count) +
                       "; coordinates must be F 4 or F 8 with COUNT 1");
    }
  }
  return Status();
}

Status PcdParser::ReadAscii(const Header& h) {
  std::size_t values_per_point = 0;
  std::size_t value_index[3] = {0, 0, 0};
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      if (static_cast<int>(i) == h.xyz[axis]) value_index[axis] = values_per_point;
    }
    values_per_point += h.fields[i].count;
  }
  // Each value takes at least one character and one separator or line
  // break: never reserve more than the data could hold, however many points
  // the header declares (a short file then fails below as truncated).
  const std::size_t available = bytes_.size() - h.data_offset;
  builder_.Reserve(std::min<std::uint64_t>(h.points, (available + 1) / (2 * values_per_point)));
  bool as_float[3];
  for (int axis = 0; axis < 3; ++axis) {
    as_float[axis] = h.fields[static_cast<std::size_t>(h.xyz[axis])].size == 4;
  }

  std::size_t pos = h.data_offset;
  std::size_t line_no = h.data_line;
  std::uint64_t index = 0;
  while (index < h.points) {
    if (pos >= bytes_.size()) {
      return Error(StatusCode::kDataLoss, 0,
                   "the ascii data ends after " + std::to_string(index) + " of " +
                       std::to_string(h.points) + " points (truncated file?)");
    }
    const char* nl =
        static_cast<const char*>(std::memchr(bytes_.data() + pos, '\n', bytes_.size() - pos));
    const std::size_t end =
        nl == nullptr ? bytes_.size() : static_cast<std::size_t>(nl - bytes_.data());
    const std::string_view line = bytes_.substr(pos, end - pos);
    pos = nl == nullptr ? bytes_.size() : end + 1;
    ++line_no;

    double xyz[3] = {0, 0, 0};
    std::size_t nvalues = 0;
    ScanTokenCursor tokens(line);
    std::string_view token;
    while (tokens.Next(&token)) {
      for (int axis = 0; axis < 3; ++axis) {
        if (nvalues != value_index[axis]) continue;
        if (!ParseScanNumber(token, as_float[axis], &xyz[axis])) {
          return Error(StatusCode::kInvalidArgument, line_no,
                       "point " + std::to_string(index) + ": " + kAxisName[axis] + " value '" +
                           QuoteForMessage(token) + "' is not a number");
        }
      }
      ++nvalues;
    }
    if (nvalues == 0) continue;  // blank line
    if (nvalues < values_per_point && nl == nullptr) {
      return Error(StatusCode::kDataLoss, line_no,
                   "point " + std::to_string(index) + ": the last line ends after " +
                       std::to_string(nvalues) + " of " + std::to_string(values_per_point) +
                       " values (truncated file?)");
    }
    if (nvalues != values_per_point) {
      return Error(StatusCode::kInvalidArgument, line_no,
                   "point " + std::to_string(index) + " has " + std::to_string(nvalues) +
                       " values, expected " + std::to_string(values_per_point) + " (FIELDS " +
                       FieldList(h.fields) + ")");
    }
    CLAWPLAN_RETURN_IF_ERROR(builder_.Add(xyz[0], xyz[1], xyz[2], index, line_no));
    ++index;
  }
  return Status();
}

Status PcdParser::ReadBinary(const Header& h) {
  std::uint64_t step = 0;
  std::uint64_t offset[3] = {0, 0, 0};
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      if (static_cast<int>(i) == h.xyz[axis]) offset[axis] = step;
    }
    step += h.fields[i].size * h.fields[i].count;
  }
  const std::size_t available = bytes_.size() - h.data_offset;
  std::uint64_t needed = 0;
  const bool overflow = __builtin_mul_overflow(h.points, step, &needed);
  if (overflow || needed > available) {
    return Error(StatusCode::kDataLoss, 0,
                 "binary data is truncated: " + std::to_string(h.points) + " points of " +
                     std::to_string(step) + " bytes need " +
                     (overflow ? std::string("more than 2^64") : std::to_string(needed)) +
                     " bytes, the file has " + std::to_string(available) + " after the header");
  }
  builder_.Reserve(h.points);
  const char* row = bytes_.data() + h.data_offset;
  const std::uint64_t sx = h.fields[static_cast<std::size_t>(h.xyz[0])].size;
  const std::uint64_t sy = h.fields[static_cast<std::size_t>(h.xyz[1])].size;
  const std::uint64_t sz = h.fields[static_cast<std::size_t>(h.xyz[2])].size;
  for (std::uint64_t i = 0; i < h.points; ++i, row += step) {
    CLAWPLAN_RETURN_IF_ERROR(builder_.Add(LoadCoordinate(row + offset[0], sx),
                                          LoadCoordinate(row + offset[1], sy),
                                          LoadCoordinate(row + offset[2], sz), i));
  }
  return Status();
}

Status PcdParser::ReadCompressed(const Header& h) {
  const std::size_t available = bytes_.size() - h.data_offset;
  if (available < 8) {
    return Error(StatusCode::kDataLoss, 0,
                 "binary_compressed data is truncated: the 8-byte size header "
                 "has only " +
                     std::to_string(available) + " bytes");
  }
  const char* p = bytes_.data() + h.data_offset;
  const std::uint32_t compressed_size = LoadLittleEndian<std::uint32_t>(p);
  const std::uint32_t uncompressed_size = LoadLittleEndian<std::uint32_t>(p + 4);
  std::uint64_t step = 0;
  for (const Field& f : h.fields) step += f.size * f.count;
  std::uint64_t expected = 0;
  const bool overflow = __builtin_mul_overflow(h.points, step, &expected);
  if (overflow || expected != uncompressed_size) {
    return Error(StatusCode::kDataLoss, 0,
                 "binary_compressed data declares " + std::to_string(uncompressed_size) +
                     " uncompressed bytes but " + std::to_string(h.points) + " points of " +
                     std::to_string(step) + " bytes need " +
                     (overflow ? std::string("more than 2^64") : std::to_string(expected)));
  }
  if (compressed_size > available - 8) {
    return Error(StatusCode::kDataLoss, 0,
                 "binary_compressed data is truncated: " + std::to_string(compressed_size) +
                     " compressed bytes declared, " + std::to_string(available - 8) + " present");
  }
  if (uncompressed_size > LzfMaxDecompressedSize(compressed_size)) {
    return Error(StatusCode::kDataLoss, 0,
                 "corrupt binary_compressed data: " + std::to_string(compressed_size) +
                     " compressed bytes cannot expand to " + std::to_string(uncompressed_size));
  }
  std::vector<char> soa(uncompressed_size);
  const Status st = LzfDecompress(std::string_view(p + 8, compressed_size), soa);
  if (!st.ok()) return Error(StatusCode::kDataLoss, 0, st.message());

  // Fields are stored one after the other, each as an array over all points.
  std::uint64_t base[3] = {0, 0, 0};
  std::uint64_t plane = 0;
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      if (static_cast<int>(i) == h.xyz[axis]) base[axis] = plane;
    }
    plane += h.fields[i].size * h.fields[i].count * h.points;
  }
  builder_.Reserve(h.points);
  const std::uint64_t sx = h.fields[static_cast<std::size_t>(h.xyz[0])].size;
  const std::uint64_t sy = h.fields[static_cast<std::size_t>(h.xyz[1])].size;
  const std::uint64_t sz = h.fields[static_cast<std::size_t>(h.xyz[2])].size;
  const char* xs = soa.data() + base[0];
  const char* ys = soa.data() + base[1];
  const char* zs = soa.data() + base[2];
  for (std::uint64_t i = 0; i < h.points; ++i) {
    CLAWPLAN_RETURN_IF_ERROR(builder_.Add(LoadCoordinate(xs + i * sx, sx),
                                          LoadCoordinate(ys + i * sy, sy),
                                          LoadCoordinate(zs + i * sz, sz), i));
  }
  return Status();
}

}  // namespace

Result<PointPatch> ReadPcd(std::string_view bytes, const ScanReadOptions& options,
                           std::string_view name) {
  return PcdParser(bytes, options, name).Parse();
}

}  // namespace clawplan
