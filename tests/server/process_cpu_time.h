// ProcessCpuSeconds: how much CPU time a process has used, to tell whether
// grasp_server still works on a call the client gave up.
#pragma once

#include <sys/types.h>

namespace clawplan::test_support {

// utime + stime of `pid`, seconds (from /proc/PID/stat); negative on error.
double ProcessCpuSeconds(pid_t pid);

}  // namespace clawplan::test_support
