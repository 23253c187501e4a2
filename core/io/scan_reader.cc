#include "clawplan/io/scan_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>

#include "clawplan/io/pcd_reader.h"
#include "clawplan/io/ply_reader.h"
#include "clawplan/io/xyz_reader.h"
#include "io/patch_builder.h"

namespace clawplan {
namespace {

constexpr const char* kAcceptedExtensions = ".pcd, .ply, .xyz, .txt, .csv, .asc";

// Reads the whole file. NOT_FOUND when it does not exist, INVALID_ARGUMENT
// for a directory, UNAVAILABLE for other failures.
Result<std::string> ReadFileBytes(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    if (err == ENOENT || err == ENOTDIR) {
      return NotFound(path + ": no such file");
    }
    return Status(StatusCode::kUnavailable, path + ": cannot open: " + std::strerror(err));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    return Status(StatusCode::kUnavailable, path + ": cannot stat: " + std::strerror(err));
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    return InvalidArgument(path + ": is a directory, not a scan file");
  }
  // One byte more than the size, so that a regular file is read with one
  // read() plus the one that sees the end; other files grow the buffer.
  std::string bytes;
  bytes.resize(S_ISREG(st.st_mode) && st.st_size > 0 ? static_cast<std::size_t>(st.st_size) + 1
                                                     : std::size_t{1} << 16);
  std::size_t total = 0;
  for (;;) {
    if (total == bytes.size()) bytes.resize(bytes.size() * 2);
    const ssize_t n = ::read(fd, bytes.data() + total, bytes.size() - total);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      return Status(StatusCode::kUnavailable, path + ": read error: " + std::strerror(err));
    }
    if (n == 0) break;
    total += static_cast<std::size_t>(n);
  }
  ::close(fd);
  bytes.resize(total);
  return bytes;
}

}  // namespace

const char* ScanFormatName(ScanFormat format) {
  switch (format) {
    case ScanFormat::kPcd:
      return "PCD";
    case ScanFormat::kPly:
      return "PLY";
    case ScanFormat::kXyz:
      return "XYZ";
  }
  return "unknown";
}

Result<ScanFormat> ScanFormatFromPath(std::string_view path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string_view base = slash == std::string_view::npos ? path : path.substr(slash + 1);
  const std::size_t dot = base.find_last_of('.');
  if (dot == std::string_view::npos || dot == 0) {
    return InvalidArgument(std::string(path) +
                           ": the file name has no extension; accepted: " + kAcceptedExtensions);
  }
  std::string ext(base.substr(dot));
  for (char& c : ext) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  if (ext == ".pcd") return ScanFormat::kPcd;
  if (ext == ".ply") return ScanFormat::kPly;
  if (ext == ".xyz" || ext == ".txt" || ext == ".csv" || ext == ".asc") {
    return ScanFormat::kXyz;
  }
  return InvalidArgument(std::string(path) + ": unknown scan file extension '" +
                         QuoteForMessage(base.substr(dot)) + "'; accepted: " + kAcceptedExtensions);
}

Result<PointPatch> ReadScan(const std::string& path, const ScanReadOptions& options) {
  Result<ScanFormat> format = ScanFormatFromPath(path);
  if (!format.ok()) return format.status();
  Result<std::string> bytes = ReadFileBytes(path);
  if (!bytes.ok()) return bytes.status();
  return ReadScanFromBuffer(*bytes, *format, options, path);
}

Result<PointPatch> ReadScanFromBuffer(std::string_view bytes, ScanFormat format,
                                      const ScanReadOptions& options, std::string_view name) {
  switch (format) {
    case ScanFormat::kPcd:
      return ReadPcd(bytes, options, name);
    case ScanFormat::kPly:
      return ReadPly(bytes, options, name);
    case ScanFormat::kXyz:
      return ReadXyz(bytes, options, name);
  }
  return InvalidArgument(std::string(name) + ": unknown scan format");
}

Status WriteXyz(const std::string& path, const PointPatch& patch) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    const int err = errno;
    if (err == ENOENT || err == ENOTDIR) {
      return NotFound(path + ": cannot create: " + std::strerror(err));
    }
    return Status(StatusCode::kUnavailable, path + ": cannot create: " + std::strerror(err));
  }
  std::string source = patch.source;
  for (char& c : source) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::string buf;
  buf.reserve(1 << 20);
  buf += "# clawplan XYZ export: " + std::to_string(patch.size()) +
         " points, absolute x y z in metres\n";
  if (!source.empty()) buf += "# source: " + source + "\n";
  int err = 0;  // errno of the first failed write, 0 if none
  char num[64];
  for (const Eigen::Vector3d& p : patch.points) {
    const Eigen::Vector3d a = patch.origin + p;
    for (int k = 0; k < 3; ++k) {
      // 64 bytes always hold a 17-digit double, so to_chars cannot fail.
      const auto result =
          std::to_chars(num, num + sizeof(num), a[k], std::chars_format::general, 17);
      buf.append(num, result.ptr);
      buf.push_back(k < 2 ? ' ' : '\n');
    }
    if (buf.size() >= (1 << 20) - 256) {
      if (std::fwrite(buf.data(), 1, buf.size(), f) != buf.size()) {
        err = errno ? errno : EIO;
        break;
      }
      buf.clear();
    }
  }
  if (err == 0 && !buf.empty() && std::fwrite(buf.data(), 1, buf.size(), f) != buf.size()) {
    err = errno ? errno : EIO;
  }
  if (std::fclose(f) != 0 && err == 0) err = errno ? errno : EIO;
  if (err != 0) {
    return Status(StatusCode::kUnavailable, path + ": write failed: " + std::strerror(err));
  }
  return Status();
}

}  // namespace clawplan
