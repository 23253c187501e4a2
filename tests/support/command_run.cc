#include "support/command_run.h"

#include <sys/wait.h>

#include <cstdlib>

#include "support/temp_dir.h"

namespace clawplan::test_support {

CommandRun RunCommand(const std::string& command_line) {
  const TempDir dir;
  const std::string out = dir.File("stdout.txt"), err = dir.File("stderr.txt");
  const std::string full = "(" + command_line + ") >'" + out + "' 2>'" + err + "' </dev/null";
  const int status = std::system(full.c_str());
  CommandRun run;
  run.exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = ReadFile(out);
  run.err = ReadFile(err);
  return run;
}

}  // namespace clawplan::test_support
