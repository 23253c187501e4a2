#include "robot/adapter/scan_source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

namespace clawplan::adapter {
namespace fs = std::filesystem;

namespace {

bool IsScanFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".pcd" || ext == ".ply" || ext == ".xyz" || ext == ".txt" || ext == ".csv" ||
         ext == ".asc";
}

// NAME.fine*.EXT: the stem holds ".fine".
bool IsFinePatchFile(const fs::path& p) {
  return p.stem().string().find(".fine") != std::string::npos;
}

}  // namespace

std::vector<std::string> ListScanFiles(const std::string& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file()) continue;
    if (IsScanFile(e.path()) && !IsFinePatchFile(e.path())) files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> FinePatchFilesOf(const std::string& path) {
  const fs::path scan(path);
  const std::string prefix = scan.stem().string() + ".fine";
  fs::path dir = scan.parent_path();
  if (dir.empty()) dir = ".";
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file() || !IsScanFile(e.path())) continue;
    if (e.path().filename().string().rfind(prefix, 0) == 0) files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Result<std::unique_ptr<ScanSource>> ScanSource::Create(const std::string& spec, double rate_hz) {
  if (!(rate_hz > 0) || rate_hz > 1000) {
    return InvalidArgument("--rate must be in (0, 1000] Hz (got " + std::to_string(rate_hz) + ")");
  }
  std::unique_ptr<ScanSource> source(new ScanSource());
  source->period_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / rate_hz));
  if (spec == "-") {
    source->from_stdin_ = true;
    return source;
  }
  std::error_code ec;
  if (fs::is_directory(spec, ec)) {
    std::vector<std::string> files = ListScanFiles(spec);
    if (files.empty()) {
      return InvalidArgument(spec + ": no scan files (.pcd .ply .xyz .txt .csv .asc)");
    }
    for (auto& f : files) source->queue_.push_back(std::move(f));
  } else if (fs::exists(spec, ec)) {
    source->queue_.push_back(spec);
  } else {
    return NotFound(spec + ": no such file or directory");
  }
  source->ended_ = true;
  return source;
}

void ScanSource::Push(std::string path) {
  std::lock_guard<std::mutex> lock(mu_);
  queue_.push_back(std::move(path));
  cv_.notify_all();
}

void ScanSource::EndOfInput() {
  std::lock_guard<std::mutex> lock(mu_);
  ended_ = true;
  cv_.notify_all();
}

void ScanSource::Close() {
  std::lock_guard<std::mutex> lock(mu_);
  closed_ = true;
  cv_.notify_all();
}

std::optional<std::string> ScanSource::Next() {
  std::unique_lock<std::mutex> lock(mu_);
  cv_.wait(lock, [&] { return closed_ || !queue_.empty() || ended_; });
  if (closed_ || queue_.empty()) return std::nullopt;
  if (last_) {
    const auto due = *last_ + period_;
    if (cv_.wait_until(lock, due, [&] { return closed_; })) return std::nullopt;
  }
  last_ = std::chrono::steady_clock::now();
  std::string path = std::move(queue_.front());
  queue_.pop_front();
  return path;
}

}  // namespace clawplan::adapter
