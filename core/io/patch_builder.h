// Building blocks shared by the format readers (pcd_reader, ply_reader,
// xyz_reader): point collection with the unit and non-finite policy of
// ScanReadOptions, splitting lines into tokens, number parsing and message
// formatting. Callers of ReadScan do not need them.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "clawplan/io/scan_reader.h"
#include "clawplan/point_patch.h"
#include "clawplan/status.h"

namespace clawplan {

// Collects the points of one file, applying the unit conversion and the
// non-finite policy of ScanReadOptions in one place.
class PatchBuilder {
 public:
  PatchBuilder(const ScanReadOptions& options, std::string_view name);

  // Reserves room for `count` points. The caller must have checked that the
  // input is large enough to hold them.
  void Reserve(std::size_t count) { points_.reserve(count); }

  // Adds point `index` (0-based, counted in the file) given in file units.
  // `line` is its 1-based line for text data, 0 for binary data. Returns
  // INVALID_ARGUMENT for a non-finite coordinate unless those are dropped.
  Status Add(double x, double y, double z, std::size_t index, std::size_t line = 0) {
    if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) [[likely]] {
      points_.emplace_back(x * scale_, y * scale_, z * scale_);
      return Status();
    }
    return AddNonFinite(x, y, z, index, line);
  }

  // Number of points dropped so far for being non-finite.
  std::size_t dropped() const { return dropped_; }

  // The patch. The grid shape (width, height) is kept only if no point was
  // dropped and width * height equals the number of points; otherwise the
  // patch is unorganized (0, 0).
  PointPatch Finish(std::size_t width, std::size_t height) &&;

  // The patch of a format without a grid shape (PLY, XYZ): organized with
  // the shape InferGridShape (clawplan/resample/grid_shape.h, default
  // tolerance) finds in the points' file order, if no point was dropped and
  // it finds one; otherwise unorganized (0, 0).
  PointPatch FinishInferringGrid() &&;

  // "name" when line == 0, else "name:line"; the prefix of every message.
  std::string Where(std::size_t line = 0) const;

 private:
  Status AddNonFinite(double x, double y, double z, std::size_t index, std::size_t line);

  std::string name_;
  double scale_;
  bool drop_non_finite_;
  std::size_t* dropped_count_;  // ScanReadOptions::dropped_non_finite_count
  std::size_t dropped_ = 0;
  std::vector<Eigen::Vector3d> points_;
};

// "name" or "name:line" (line is 1-based; 0 means no line).
std::string ScanLocation(std::string_view name, std::size_t line = 0);

// Parses all of `token` as one decimal number: "1.5", "-2e-3", "+4", ".5",
// "nan", "inf". With `as_float` the text is rounded to the nearest float first
// (the value a float32 field holds) and then widened exactly. Overflow gives
// +-inf, underflow a denormal or zero. Returns false when `token` is not
// exactly one number (empty, trailing characters, "1,5", hex).
bool ParseScanNumber(std::string_view token, bool as_float, double* value);

// Parses all of `token` as a count: one or more decimal digits and nothing
// else (no sign, blank, or hex), at most 2^64 - 1. Returns nullopt for
// anything else, including a value that overflows 64 bits.
std::optional<std::uint64_t> ParseScanUint(std::string_view token);

// True for the bytes that separate tokens on a line of a text format: space,
// tab, CR, VT and FF. ('\n' ends the line and is never inside one.)
inline bool IsScanBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Yields the tokens of one line in order: the maximal runs of bytes that are
// not IsScanBlank. The tokens are views into the line.
class ScanTokenCursor {
 public:
  explicit ScanTokenCursor(std::string_view line) : line_(line) {}

  // Sets *token to the next token and returns true; returns false (leaving
  // *token alone) once the line has no more.
  bool Next(std::string_view* token) {
    while (i_ < line_.size() && IsScanBlank(line_[i_])) ++i_;
    if (i_ == line_.size()) return false;
    const std::size_t start = i_;
    while (i_ < line_.size() && !IsScanBlank(line_[i_])) ++i_;
    *token = line_.substr(start, i_ - start);
    return true;
  }

 private:
  std::string_view line_;
  std::size_t i_ = 0;
};

// Replaces *tokens with all the tokens of `line`, as ScanTokenCursor yields
// them (views into `line`).
void SplitScanTokens(std::string_view line, std::vector<std::string_view>* tokens);

// `text` shortened to at most `max_chars` characters with non-printable bytes
// replaced by '?', for quoting input in messages.
std::string QuoteForMessage(std::string_view text, std::size_t max_chars = 60);

}  // namespace clawplan
