// TempDir: a fresh directory under the system's temporary directory
// ($TMPDIR, else /tmp) that is removed, with everything in it, when the
// object goes away. ReadFile and WriteFile move whole files as bytes.
//
//   TempDir dir;
//   const std::string scan = dir.Write("wall.xyz", "0 0 0\n1 0 0\n0 1 0\n");
//   ... ReadFile(dir.File("out.json")) ...
#pragma once

#include <string>

namespace clawplan::test_support {

class TempDir {
 public:
  // Creates the directory with a unique name (mkdtemp); aborts the test
  // program when that is impossible, as no test could use it.
  TempDir();
  ~TempDir();

  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // The directory, without a trailing '/'.
  const std::string& path() const { return path_; }

  // path() + "/" + `name`. `name` may name subdirectories; they are not
  // created.
  std::string File(const std::string& name) const;

  // Writes `content` to File(`name`) and returns that path.
  std::string Write(const std::string& name, const std::string& content) const;

 private:
  std::string path_;
};

// The bytes of the file at `path`; "" if it cannot be read.
std::string ReadFile(const std::string& path);

// Writes `content` to `path`, replacing what was there. Failures are not
// reported: a test notices them when it uses the file.
void WriteFile(const std::string& path, const std::string& content);

}  // namespace clawplan::test_support
