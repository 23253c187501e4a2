// ScanSource: where the adapter's scans come from.
//   FILE   one scan file, sent once;
//   DIR    every scan file of the directory (.pcd .ply .xyz .txt .csv .asc),
//          in name order, replayed at --rate HZ (one scan per 1/HZ s);
//   -      paths pushed by the stdin reader (one path per line: stdin lines
//          that do not start with '{' are scan paths, see PROTOCOL.md),
//          also paced at --rate.
// Next() blocks until the next path is due; nullopt when the source is
// exhausted (FILE / DIR done, stdin closed) or Close() was called.
//
// Fine patches (multi-scale planning, docs/multiscale.md): a scan
// DIR/NAME.EXT is paired with every scan file DIR/NAME.fine*.* beside it
// (e.g. wall042.xyz with wall042.fine-upper.xyz), sent with it as one
// planning unit; such files are never scans of their own in a directory.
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

// Scan files of `dir` in name order, fine patches (NAME.fine*.*) left out.
std::vector<std::string> ListScanFiles(const std::string& dir);

// The fine patches paired with the scan at `path` (see above), in name
// order; none when there are none.
std::vector<std::string> FinePatchFilesOf(const std::string& path);

}  // namespace clawplan::adapter
