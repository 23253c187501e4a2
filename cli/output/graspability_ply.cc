#include "cli/output/graspability_ply.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace clawplan {
namespace {

// Removes what a failed write left behind, but only a regular file (never,
// say, /dev/full).
void RemovePartialFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) std::filesystem::remove(path, ec);
}

constexpr std::size_t kVertexBytes = 3 * 8 + 4;

void PutDoubleLe(unsigned char* out, double v) {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  for (int i = 0; i < 8; ++i) out[i] = static_cast<unsigned char>(bits >> (8 * i));
}

std::string ColourWords(const Rgb& c) {
  return std::string(c.name) + " (" + std::to_string(c.r) + " " + std::to_string(c.g) + " " +
         std::to_string(c.b) + ")";
}

// A header comment must stay on one line and be plain ASCII.
std::string CommentText(const std::string& s) {
  std::string out = s;
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f) c = u >= 0x80 ? '?' : ' ';
  }
  return out;
}

}  // namespace

Status WriteGraspabilityPly(const std::string& path, const PointPatch& analysed,
                            const std::vector<DirectionPoints>& directions) {
  CLAWPLAN_RETURN_IF_ERROR(ValidateGraspableSets(path, analysed, directions));
  if (directions.size() > kMaxPlyDirections) {
    return InvalidArgument(path + ": a PLY export holds at most " +
                           std::to_string(kMaxPlyDirections) + " directions (graspable_mask is " +
                           "one byte), got " + std::to_string(directions.size()));
  }
  const std::size_t n = analysed.size();
  std::vector<std::uint8_t> mask(n, 0);
  for (std::size_t k = 0; k < directions.size(); ++k) {
    for (std::uint32_t i : directions[k].point_indices) {
      mask[i] |= static_cast<std::uint8_t>(1u << k);
    }
  }
  std::vector<std::size_t> counts(directions.size(), 0);
  for (std::uint8_t m : mask) {
    for (std::size_t k = 0; k < directions.size(); ++k) counts[k] += (m >> k) & 1u;
  }

  std::string header =
      "ply\n"
      "format binary_little_endian 1.0\n"
      "comment clawplan graspability export: absolute x y z in metres\n";
  if (!analysed.source.empty()) header += "comment source " + CommentText(analysed.source) + "\n";
  header +=
      "comment ordinary points: " + ColourWords(kOrdinaryPointColour) + ", graspable_mask 0\n";
  header += "comment a point graspable for several directions has the first one's colour\n";
  for (std::size_t k = 0; k < directions.size(); ++k) {
    header += "comment direction " + std::to_string(k) + " drag " +
              FormatDirection(directions[k].direction) + ": " + ColourWords(DirectionColour(k)) +
              ", graspable_mask bit " + std::to_string(k) + " (" + std::to_string(1u << k) + "), " +
              std::to_string(counts[k]) + " points\n";
  }
  header += "element vertex " + std::to_string(n) +
            "\n"
            "property double x\n"
            "property double y\n"
            "property double z\n"
            "property uchar red\n"
            "property uchar green\n"
            "property uchar blue\n"
            "property uchar graspable_mask\n"
            "end_header\n";

  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    const int err = errno;
    return Status(StatusCode::kUnavailable, path + ": cannot create: " + std::strerror(err));
  }
  int err = 0;  // errno of the first failed write, 0 if none
  if (std::fwrite(header.data(), 1, header.size(), f) != header.size()) err = errno ? errno : EIO;
  constexpr std::size_t kChunkVertices = 1 << 15;
  std::vector<unsigned char> buf(kChunkVertices * kVertexBytes);
  for (std::size_t start = 0; err == 0 && start < n; start += kChunkVertices) {
    const std::size_t end = std::min(n, start + kChunkVertices);
    unsigned char* out = buf.data();
    for (std::size_t i = start; i < end; ++i, out += kVertexBytes) {
      const Eigen::Vector3d a = analysed.origin + analysed.points[i];
      PutDoubleLe(out, a.x());
      PutDoubleLe(out + 8, a.y());
      PutDoubleLe(out + 16, a.z());
      // The lowest set bit is the first direction the point is graspable for.
      const Rgb c = mask[i] == 0
                        ? kOrdinaryPointColour
                        : DirectionColour(static_cast<std::size_t>(std::countr_zero(mask[i])));
      out[24] = c.r;
      out[25] = c.g;
      out[26] = c.b;
      out[27] = mask[i];
    }
    const std::size_t bytes = (end - start) * kVertexBytes;
    if (std::fwrite(buf.data(), 1, bytes, f) != bytes) err = errno ? errno : EIO;
  }
  if (std::fclose(f) != 0 && err == 0) err = errno ? errno : EIO;
  if (err != 0) {
    RemovePartialFile(path);
    return Status(StatusCode::kUnavailable, path + ": write failed: " + std::strerror(err));
  }
  return Status();
}

}  // namespace clawplan
