#include "clawplan/io/ply_reader.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "io/patch_builder.h"

namespace clawplan {
namespace {

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };
enum class Format { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

std::size_t TypeSize(PlyType t) {
  switch (t) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 1;
}

std::optional<PlyType> ParseType(std::string_view s) {
  if (s == "char" || s == "int8") return PlyType::kInt8;
  if (s == "uchar" || s == "uint8") return PlyType::kUint8;
  if (s == "short" || s == "int16") return PlyType::kInt16;
  if (s == "ushort" || s == "uint16") return PlyType::kUint16;
  if (s == "int" || s == "int32") return PlyType::kInt32;
  if (s == "uint" || s == "uint32") return PlyType::kUint32;
  if (s == "float" || s == "float32") return PlyType::kFloat32;
  if (s == "double" || s == "float64") return PlyType::kFloat64;
  return std::nullopt;
}

struct Property {
  std::string name;
  PlyType type = PlyType::kFloat32;  // the item type for a list
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> props;
  bool has_list = false;
  std::size_t line = 0;
};

constexpr const char* kAxisName[3] = {"x", "y", "z"};
// Longest header line accepted; real ones are short. Keeps a non-PLY file
// from being tokenized into a huge vector.
constexpr std::size_t kMaxHeaderLine = std::size_t{1} << 20;

template <typename U>
U LoadUnsigned(const char* p, bool big_endian) {
  U u;
  std::memcpy(&u, p, sizeof(U));
  const bool swap = big_endian != (std::endian::native == std::endian::big);
  if (swap && sizeof(U) > 1) {
    U r = 0;
    for (std::size_t i = 0; i < sizeof(U); ++i) {
      r = static_cast<U>((r << 8) | ((u >> (8 * i)) & 0xff));
    }
    u = r;
  }
  return u;
}

template <typename T, typename U>
T LoadAs(const char* p, bool big_endian) {
  const U u = LoadUnsigned<U>(p, big_endian);
  T t;
  std::memcpy(&t, &u, sizeof(T));
  return t;
}

// The scalar of type `t` at `p` (TypeSize(t) bytes), converted exactly.
double LoadScalar(const char* p, PlyType t, bool big_endian) {
  switch (t) {
    case PlyType::kInt8:
      return LoadAs<std::int8_t, std::uint8_t>(p, big_endian);
    case PlyType::kUint8:
      return LoadAs<std::uint8_t, std::uint8_t>(p, big_endian);
    case PlyType::kInt16:
      return LoadAs<std::int16_t, std::uint16_t>(p, big_endian);
    case PlyType::kUint16:
      return LoadAs<std::uint16_t, std::uint16_t>(p, big_endian);
    case PlyType::kInt32:
      return LoadAs<std::int32_t, std::uint32_t>(p, big_endian);
    case PlyType::kUint32:
      return LoadAs<std::uint32_t, std::uint32_t>(p, big_endian);
    case PlyType::kFloat32:
      return LoadAs<float, std::uint32_t>(p, big_endian);
    case PlyType::kFloat64:
      return LoadAs<double, std::uint64_t>(p, big_endian);
  }
  return 0;
}

std::string PropertyList(const Element& e) {
  std::string s;
  for (const Property& p : e.props) {
    if (!s.empty()) s += ' ';
    s += p.name;
  }
  return s;
}

// Walks the lines of the ascii body, skipping blank ones.
class LineCursor {
 public:
  LineCursor(std::string_view bytes, std::size_t pos, std::size_t line_no)
      : bytes_(bytes), pos_(pos), line_no_(line_no) {}

  // The next non-blank line, or false at the end of the input.
  bool Next(std::string_view* line) {
    while (pos_ < bytes_.size()) {
      const char* nl =
          static_cast<const char*>(std::memchr(bytes_.data() + pos_, '\n', bytes_.size() - pos_));
      const std::size_t end =
          nl == nullptr ? bytes_.size() : static_cast<std::size_t>(nl - bytes_.data());
      *line = bytes_.substr(pos_, end - pos_);
      pos_ = nl == nullptr ? bytes_.size() : end + 1;
      terminated_ = nl != nullptr;
      ++line_no_;
      for (char c : *line) {
        if (!IsScanBlank(c)) return true;
      }
    }
    return false;
  }
  std::size_t line_no() const { return line_no_; }
  // Whether the last line returned by Next() ended with '\n'.
  bool terminated() const { return terminated_; }

 private:
  std::string_view bytes_;
  std::size_t pos_;
  std::size_t line_no_;
  bool terminated_ = true;
};

class PlyParser {
 public:
  PlyParser(std::string_view bytes, const ScanReadOptions& options, std::string_view name)
      : bytes_(bytes), name_(name), builder_(options, name) {}

  Result<PointPatch> Parse() {
    if (bytes_.empty()) {
      return Error(StatusCode::kInvalidArgument, 0, "file is empty");
    }
    CLAWPLAN_RETURN_IF_ERROR(ParseHeader());
    if (format_ == Format::kAscii) {
      CLAWPLAN_RETURN_IF_ERROR(ReadAscii());
    } else {
      CLAWPLAN_RETURN_IF_ERROR(ReadBinary());
    }
    return std::move(builder_).FinishInferringGrid();
  }

 private:
  Status Error(StatusCode code, std::size_t line, const std::string& message) const {
    return Status(code, ScanLocation(name_, line) + ": " + message);
  }
  // What the header has shown so far.
  struct HeaderState {
    bool seen_format = false, seen_end = false, seen_vertex = false;
  };

  // The header up to end_header: format, elements and their properties, the
  // vertex element's x, y and z; body_offset_ and header_lines_.
  Status ParseHeader();
  // One header line after "ply" (tokens `tok`, not end_header): a comment,
  // format, element or property line; any other keyword is an error.
  Status ParseHeaderLine(const std::vector<std::string_view>& tok, std::string_view line,
                         std::size_t line_no, HeaderState& state);
  // "format ascii|binary_little_endian|binary_big_endian 1.0", once.
  Status ParseFormatLine(const std::vector<std::string_view>& tok, std::string_view line,
                         std::size_t line_no, HeaderState& state);
  // "element NAME COUNT", appended to elements_ ("vertex" at most once).
  Status ParseElementLine(const std::vector<std::string_view>& tok, std::string_view line,
                          std::size_t line_no, HeaderState& state);
  // "property TYPE NAME" or "property list COUNT_TYPE ITEM_TYPE NAME", for
  // the last element.
  Status ParsePropertyLine(const std::vector<std::string_view>& tok, std::string_view line,
                           std::size_t line_no);
  // end_header, a format line and a vertex element were all seen.
  Status CheckHeaderComplete(const HeaderState& state) const;
  // xyz_: the vertex properties x, y and z, each once and scalar.
  Status LocateVertexCoordinates();
  Status ReadAscii();
  Status ReadBinary();
  Status SkipBinaryElement(const Element& e, std::size_t* pos) const;

  std::string_view bytes_;
  std::string name_;
  PatchBuilder builder_;
  Format format_ = Format::kAscii;
  std::vector<Element> elements_;
  std::size_t vertex_ = 0;          // index into elements_
  std::size_t xyz_[3] = {0, 0, 0};  // property index of x, y, z
  std::size_t body_offset_ = 0;
  std::size_t header_lines_ = 0;
};

Status PlyParser::ParseHeader() {
  std::size_t pos = 0;
  std::size_t line_no = 0;
  HeaderState state;
  std::vector<std::string_view> tok;
  while (pos < bytes_.size()) {
    const std::size_t nl = bytes_.find('\n', pos);
    const std::size_t end = nl == std::string_view::npos ? bytes_.size() : nl;
    std::string_view line = bytes_.substr(pos, end - pos);
    pos = nl == std::string_view::npos ? bytes_.size() : nl + 1;
    ++line_no;
    if (line.size() > kMaxHeaderLine) {
      return Error(StatusCode::kInvalidArgument, line_no,
                   "header line of " + std::to_string(line.size()) + " bytes is longer than " +
                       std::to_string(kMaxHeaderLine) + (line_no == 1 ? " (not a PLY file)" : ""));
    }
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 1) {
      if (line != "ply") {
        return Error(
            StatusCode::kInvalidArgument, 1,
            "not a PLY file: the first line is '" + QuoteForMessage(line) + "', expected 'ply'");
      }
      continue;
    }
    SplitScanTokens(line, &tok);
    if (tok.empty()) continue;
    if (tok[0] == "end_header") {
      state.seen_end = true;
      break;
    }
    CLAWPLAN_RETURN_IF_ERROR(ParseHeaderLine(tok, line, line_no, state));
  }
  CLAWPLAN_RETURN_IF_ERROR(CheckHeaderComplete(state));
  CLAWPLAN_RETURN_IF_ERROR(LocateVertexCoordinates());
  body_offset_ = pos;
  header_lines_ = line_no;
  return Status();
}

Status PlyParser::ParseHeaderLine(const std::vector<std::string_view>& tok, std::string_view line,
                                  std::size_t line_no, HeaderState& state) {
  const std::string_view key = tok[0];
  if (key == "comment" || key == "obj_info") return Status();
  if (key == "format") return ParseFormatLine(tok, line, line_no, state);
  if (key == "element") return ParseElementLine(tok, line, line_no, state);
  if (key == "property") return ParsePropertyLine(tok, line, line_no);
  return Error(StatusCode::kInvalidArgument, line_no,
               "unknown PLY header keyword '" + QuoteForMessage(key) + "'");
}

Status PlyParser::ParseFormatLine(const std::vector<std::string_view>& tok, std::string_view line,
                                  std::size_t line_no, HeaderState& state) {
  if (state.seen_format) {
    return Error(StatusCode::kInvalidArgument, line_no, "duplicate format line");
  }
  state.seen_format = true;
  if (tok.size() != 3) {
    return Error(StatusCode::kInvalidArgument, line_no,
                 "malformed format line '" + QuoteForMessage(line) + "'");
  }
  if (tok[1] == "ascii") {
    format_ = Format::kAscii;
  } else if (tok[1] == "binary_little_endian") {
    format_ = Format::kBinaryLittleEndian;
  } else if (tok[1] == "binary_big_endian") {
    format_ = Format::kBinaryBigEndian;
  } else {
    return Error(StatusCode::kInvalidArgument, line_no,
                 "unknown PLY format '" + QuoteForMessage(tok[1]) +
                     "' (expected ascii, binary_little_endian or "
                     "binary_big_endian)");
  }
  if (tok[2] != "1.0" && tok[2] != "1") {
    return Error(StatusCode::kInvalidArgument, line_no,
                 "unsupported PLY version '" + QuoteForMessage(tok[2]) + "' (expected 1.0)");
  }
  return Status();
}

Status PlyParser::ParseElementLine(const std::vector<std::string_view>& tok, std::string_view line,
                                   std::size_t line_no, HeaderState& state) {
  if (tok.size() != 3) {
    return Error(StatusCode::kInvalidArgument, line_no,
                 "malformed element line '" + QuoteForMessage(line) +
                     "' (expected 'element <name> <count>')");
  }
  const std::optional<std::uint64_t> count = ParseScanUint(tok[2]);
  if (!count) {
    return Error(StatusCode::kInvalidArgument, line_no,
                 "element '" + QuoteForMessage(tok[1]) + "' has count '" + QuoteForMessage(tok[2]) +
                     "', not a non-negative integer");
  }
  if (tok[1] == "vertex") {
    if (state.seen_vertex) {
      return Error(StatusCode::kInvalidArgument, line_no, "duplicate element 'vertex'");
    }
    state.seen_vertex = true;
    vertex_ = elements_.size();
  }
  Element e;
  e.name = std::string(tok[1]);
  e.count = *count;
  e.line = line_no;
  elements_.push_back(std::move(e));
  return Status();
}

Status PlyParser::ParsePropertyLine(const std::vector<std::string_view>& tok, std::string_view line,
                                    std::size_t line_no) {
  if (elements_.empty()) {
    return Error(StatusCode::kInvalidArgument, line_no, "property line before any element line");
  }
  Property p;
  if (tok.size() >= 2 && tok[1] == "list") {
    if (tok.size() != 5) {
      return Error(StatusCode::kInvalidArgument, line_no,
                   "malformed property line '" + QuoteForMessage(line) +
                       "' (expected 'property list <count type> <item "
                       "type> <name>')");
    }
    const std::optional<PlyType> ct = ParseType(tok[2]);
    const std::optional<PlyType> it = ParseType(tok[3]);
    if (!ct || !it) {
      return Error(StatusCode::kInvalidArgument, line_no,
                   "unknown property type '" + QuoteForMessage(!ct ? tok[2] : tok[3]) + "'");
    }
    if (*ct == PlyType::kFloat32 || *ct == PlyType::kFloat64) {
      return Error(
          StatusCode::kInvalidArgument, line_no,
          "list count type must be an integer type, got '" + QuoteForMessage(tok[2]) + "'");
    }
    p.is_list = true;
    p.count_type = *ct;
    p.type = *it;
    p.name = std::string(tok[4]);
    elements_.back().has_list = true;
  } else {
    if (tok.size() != 3) {
      return Error(StatusCode::kInvalidArgument, line_no,
                   "malformed property line '" + QuoteForMessage(line) +
                       "' (expected 'property <type> <name>')");
    }
    const std::optional<PlyType> t = ParseType(tok[1]);
    if (!t) {
      return Error(StatusCode::kInvalidArgument, line_no,
                   "unknown property type '" + QuoteForMessage(tok[1]) +
                       "' (expected char, uchar, short, ushort, int, uint, "
                       "float, double or int8 ... float64)");
    }
    p.type = *t;
    p.name = std::string(tok[2]);
  }
  elements_.back().props.push_back(std::move(p));
  return Status();
}

Status PlyParser::CheckHeaderComplete(const HeaderState& state) const {
  if (!state.seen_end) {
    return Error(StatusCode::kDataLoss, 0,
                 "the PLY header ends without end_header (truncated file?)");
  }
  if (!state.seen_format) {
    return Error(StatusCode::kInvalidArgument, 0, "the PLY header has no format line");
  }
  if (!state.seen_vertex) {
    return Error(StatusCode::kInvalidArgument, 0, "the PLY header has no 'element vertex'");
  }
  return Status();
}

Status PlyParser::LocateVertexCoordinates() {
  const Element& v = elements_[vertex_];
  for (int axis = 0; axis < 3; ++axis) {
    bool found = false;
    for (std::size_t i = 0; i < v.props.size(); ++i) {
      if (v.props[i].name != kAxisName[axis]) continue;
      if (found) {
        return Error(StatusCode::kInvalidArgument, v.line,
                     std::string("element vertex has two properties '") + kAxisName[axis] + "'");
      }
      if (v.props[i].is_list) {
        return Error(StatusCode::kInvalidArgument, v.line,
                     std::string("vertex property '") + kAxisName[axis] +
                         "' is a list; coordinates must be scalars");
      }
      found = true;
      xyz_[axis] = i;
    }
    if (!found) {
      return Error(StatusCode::kInvalidArgument, v.line,
                   std::string("missing property '") + kAxisName[axis] +
                       "': element vertex needs x, y and z (properties: " + PropertyList(v) + ")");
    }
  }
  return Status();
}

Status PlyParser::ReadAscii() {
  LineCursor lines(bytes_, body_offset_, header_lines_);
  std::string_view line;
  for (std::size_t e = 0; e < vertex_; ++e) {
    const Element& el = elements_[e];
    if (el.props.empty()) continue;
    for (std::uint64_t r = 0; r < el.count; ++r) {
      if (!lines.Next(&line)) {
        return Error(StatusCode::kDataLoss, 0,
                     "the ascii body ends inside element '" + el.name + "' (" + std::to_string(r) +
                         " of " + std::to_string(el.count) + " lines; truncated file?)");
      }
    }
  }
  const Element& v = elements_[vertex_];
  // Every vertex line holds at least one token per property, each followed
  // by a separator or a line break: never reserve more than the body could
  // hold (a short body then fails below as truncated).
  const std::size_t available = bytes_.size() - body_offset_;
  builder_.Reserve(std::min<std::uint64_t>(v.count, (available + 1) / (2 * v.props.size())));
  const std::size_t nprops = v.props.size();
  std::vector<int> axis_of_prop(nprops, -1);
  for (int axis = 0; axis < 3; ++axis) axis_of_prop[xyz_[axis]] = axis;

  for (std::uint64_t index = 0; index < v.count; ++index) {
    if (!lines.Next(&line)) {
      return Error(StatusCode::kDataLoss, 0,
                   "the ascii body ends after " + std::to_string(index) + " of " +
                       std::to_string(v.count) + " vertices (truncated file?)");
    }
    const std::size_t line_no = lines.line_no();
    ScanTokenCursor tokens(line);
    std::string_view token;
    double xyz[3] = {0, 0, 0};
    std::size_t nvalues = 0;
    auto too_few = [&]() {
      if (!lines.terminated()) {
        return Error(StatusCode::kDataLoss, line_no,
                     "vertex " + std::to_string(index) + ": the last line ends after " +
                         std::to_string(nvalues) + " values (truncated file?)");
      }
      return Error(StatusCode::kInvalidArgument, line_no,
                   "vertex " + std::to_string(index) + " has too few values (" +
                       std::to_string(nvalues) + ") for its properties (" + PropertyList(v) + ")");
    };
    for (std::size_t p = 0; p < nprops; ++p) {
      const Property& prop = v.props[p];
      if (!tokens.Next(&token)) return too_few();
      ++nvalues;
      if (prop.is_list) {
        const std::optional<std::uint64_t> n = ParseScanUint(token);
        if (!n) {
          return Error(StatusCode::kInvalidArgument, line_no,
                       "vertex " + std::to_string(index) + ": list length '" +
                           QuoteForMessage(token) + "' of property '" + prop.name +
                           "' is not a non-negative integer");
        }
        for (std::uint64_t k = 0; k < *n; ++k) {
          if (!tokens.Next(&token)) return too_few();
          ++nvalues;
        }
        continue;
      }
      const int axis = axis_of_prop[p];
      if (axis < 0) continue;
      if (!ParseScanNumber(token, prop.type == PlyType::kFloat32, &xyz[axis])) {
        return Error(StatusCode::kInvalidArgument, line_no,
                     "vertex " + std::to_string(index) + ": " + kAxisName[axis] + " value '" +
                         QuoteForMessage(token) + "' is not a number");
      }
    }
    if (tokens.Next(&token)) {
      return Error(StatusCode::kInvalidArgument, line_no,
                   "vertex " + std::to_string(index) + " has more values than its properties (" +
                       PropertyList(v) + ") declare, starting at '" + QuoteForMessage(token) + "'");
    }
    CLAWPLAN_RETURN_IF_ERROR(builder_.Add(xyz[0], xyz[1], xyz[2], index, line_no));
  }
  return Status();
}

Status PlyParser::SkipBinaryElement(const Element& e, std::size_t* pos) const {
  const bool big = format_ == Format::kBinaryBigEndian;
  if (!e.has_list) {
    std::uint64_t row = 0;
    for (const Property& p : e.props) row += TypeSize(p.type);
    std::uint64_t need = 0;
    const bool overflow = __builtin_mul_overflow(row, e.count, &need);
    if (overflow || need > bytes_.size() - *pos) {
      return Error(StatusCode::kDataLoss, 0,
                   "binary body is truncated: element '" + e.name + "' needs " +
                       (overflow ? std::string("more than 2^64") : std::to_string(need)) +
                       " bytes, " + std::to_string(bytes_.size() - *pos) + " remain");
    }
    *pos += need;
    return Status();
  }
  // Every row holds at least one list count, so the loop ends with the input.
  for (std::uint64_t r = 0; r < e.count; ++r) {
    for (const Property& p : e.props) {
      const std::size_t remain = bytes_.size() - *pos;
      if (!p.is_list) {
        if (remain < TypeSize(p.type)) {
          return Error(
              StatusCode::kDataLoss, 0,
              "binary body is truncated inside element '" + e.name + "' row " + std::to_string(r));
        }
        *pos += TypeSize(p.type);
        continue;
      }
      if (remain < TypeSize(p.count_type)) {
        return Error(
            StatusCode::kDataLoss, 0,
            "binary body is truncated inside element '" + e.name + "' row " + std::to_string(r));
      }
      const double n = LoadScalar(bytes_.data() + *pos, p.count_type, big);
      *pos += TypeSize(p.count_type);
      if (n < 0) {
        return Error(StatusCode::kDataLoss, 0,
                     "corrupt binary body: element '" + e.name + "' row " + std::to_string(r) +
                         " has a negative list length");
      }
      const std::uint64_t bytes = static_cast<std::uint64_t>(n) * TypeSize(p.type);
      if (bytes > bytes_.size() - *pos) {
        return Error(StatusCode::kDataLoss, 0,
                     "binary body is truncated inside element '" + e.name + "' row " +
                         std::to_string(r) + " (list '" + p.name + "' of " +
                         std::to_string(static_cast<std::uint64_t>(n)) + " items)");
      }
      *pos += bytes;
    }
  }
  return Status();
}

Status PlyParser::ReadBinary() {
  const bool big = format_ == Format::kBinaryBigEndian;
  std::size_t pos = body_offset_;
  for (std::size_t e = 0; e < vertex_; ++e) {
    CLAWPLAN_RETURN_IF_ERROR(SkipBinaryElement(elements_[e], &pos));
  }
  const Element& v = elements_[vertex_];
  // Smallest row: every scalar plus every list's count.
  std::uint64_t min_row = 0;
  for (const Property& p : v.props) {
    min_row += TypeSize(p.is_list ? p.count_type : p.type);
  }
  const std::size_t available = bytes_.size() - pos;
  std::uint64_t need = 0;
  const bool overflow = __builtin_mul_overflow(min_row, v.count, &need);
  if (overflow || need > available) {
    return Error(StatusCode::kDataLoss, 0,
                 "binary body is truncated: " + std::to_string(v.count) + " vertices of " +
                     std::to_string(min_row) + " bytes need " +
                     (overflow ? std::string("more than 2^64") : std::to_string(need)) +
                     " bytes, " + std::to_string(available) + " remain");
  }
  builder_.Reserve(v.count);
  const Property& px = v.props[xyz_[0]];
  const Property& py = v.props[xyz_[1]];
  const Property& pz = v.props[xyz_[2]];
  if (!v.has_list) {
    std::size_t offset[3] = {0, 0, 0};
    std::size_t at = 0;
    for (std::size_t i = 0; i < v.props.size(); ++i) {
      for (int axis = 0; axis < 3; ++axis) {
        if (i == xyz_[axis]) offset[axis] = at;
      }
      at += TypeSize(v.props[i].type);
    }
    const char* row = bytes_.data() + pos;
    for (std::uint64_t i = 0; i < v.count; ++i, row += min_row) {
      CLAWPLAN_RETURN_IF_ERROR(builder_.Add(LoadScalar(row + offset[0], px.type, big),
                                            LoadScalar(row + offset[1], py.type, big),
                                            LoadScalar(row + offset[2], pz.type, big), i));
    }
    return Status();
  }
  // Rows of varying size: walk every property.
  for (std::uint64_t i = 0; i < v.count; ++i) {
    double xyz[3] = {0, 0, 0};
    for (std::size_t k = 0; k < v.props.size(); ++k) {
      const Property& p = v.props[k];
      const std::size_t remain = bytes_.size() - pos;
      const std::size_t size = TypeSize(p.is_list ? p.count_type : p.type);
      if (remain < size) {
        return Error(StatusCode::kDataLoss, 0,
                     "binary body is truncated inside vertex " + std::to_string(i));
      }
      const double value = LoadScalar(bytes_.data() + pos, p.is_list ? p.count_type : p.type, big);
      pos += size;
      if (!p.is_list) {
        for (int axis = 0; axis < 3; ++axis) {
          if (k == xyz_[axis]) xyz[axis] = value;
        }
        continue;
      }
      if (value < 0) {
        return Error(
            StatusCode::kDataLoss, 0,
            "corrupt binary body: vertex " + std::to_string(i) + " has a negative list length");
      }
      const std::uint64_t bytes = static_cast<std::uint64_t>(value) * TypeSize(p.type);
      if (bytes > bytes_.size() - pos) {
        return Error(StatusCode::kDataLoss, 0,
                     "binary body is truncated inside vertex " + std::to_string(i) + " (list '" +
                         p.name + "')");
      }
      pos += bytes;
    }
    CLAWPLAN_RETURN_IF_ERROR(builder_.Add(xyz[0], xyz[1], xyz[2], i));
  }
  return Status();
}

}  // namespace

Result<PointPatch> ReadPly(std::string_view bytes, const ScanReadOptions& options,
                           std::string_view name) {
  return PlyParser(bytes, options, name).Parse();
}

}  // namespace clawplan
