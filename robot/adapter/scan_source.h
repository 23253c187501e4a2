// ScanSource: where the adapter's scans come from.
//   FILE   one scan file, sent once;
//   DIR    every scan file of the directory (.pcd .ply .xyz .txt .csv .asc),
//          in name order, replayed at --rate HZ (one scan per 1/HZ s);
//   -      paths pushed by the stdin reader (one path per line: stdin lines
//          that do not start with '{' are scan paths, see PROTOCOL.md),
//          also paced at --rate.
// Next() blocks until the next path is due; nullopt when the source is
// exhausted (FILE / DIR done, stdin closed) or Close() was called.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "clawplan/status.h"

namespace clawplan::adapter {

class ScanSource {
 public:
  // `spec` is FILE, DIR or "-"; `rate_hz` > 0. NOT_FOUND for a missing path,
  // INVALID_ARGUMENT for an empty directory or a bad rate.
  static Result<std::unique_ptr<ScanSource>> Create(const std::string& spec, double rate_hz);

  bool from_stdin() const { return from_stdin_; }

  // Stdin mode: a path line / the end of stdin.
  void Push(std::string path);
  void EndOfInput();

  std::optional<std::string> Next();
  void Close();

 private:
  ScanSource() = default;
  bool from_stdin_ = false;
  std::chrono::steady_clock::duration period_{};
  std::optional<std::chrono::steady_clock::time_point> last_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::string> queue_;
  bool ended_ = false;
  bool closed_ = false;
};

// Scan files of `dir` in name order.
std::vector<std::string> ListScanFiles(const std::string& dir);

}  // namespace clawplan::adapter
