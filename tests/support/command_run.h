// CommandRun and RunCommand: runs a command line with /bin/sh, stdin from
// /dev/null, waits for it, and returns its exit code and what it wrote to
// stdout and to stderr. Both streams go to files in a TempDir, so output of
// any size is captured and nothing can block on a full pipe.
//
//   const CommandRun r = RunCommand("'" + binary + "' --help");
//   EXPECT_EQ(r.exit_code, 0) << r.err;
#pragma once

#include <string>

namespace clawplan::test_support {

// How one run of a command line ended.
struct CommandRun {
  int exit_code = -1;  // -1 if it did not exit normally (e.g. killed by a signal)
  std::string out;     // everything it wrote to stdout
  std::string err;     // everything it wrote to stderr
};

// Runs `command_line`, which is shell syntax: quote paths with spaces
// yourself. A simple command followed by " 2>&1" leaves both streams, in
// the order written, in `out`.
CommandRun RunCommand(const std::string& command_line);

}  // namespace clawplan::test_support
