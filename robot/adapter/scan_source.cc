#include "robot/adapter/scan_source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

namespace clawplan::adapter {
namespace fs = std::filesystem;

std::vector<std::string> ListScanFiles(const std::string& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".pcd" || ext == ".ply" || ext == ".xyz" || ext == ".txt" || ext == ".csv" ||
        ext == ".asc") {
      files.push_back(e.path().string());
    }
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
