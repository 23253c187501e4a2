// UsableCores: how many cores this process may really compute on.
//
// std::thread::hardware_concurrency() counts the machine's online CPUs. In
// a container (Docker --cpus, a Kubernetes CPU limit) or under `taskset` the
// process gets fewer: a CPU affinity mask, or a cgroup CPU quota whose
// excess is throttled. Sizing thread pools to the machine there runs more
// threads than the quota pays for, and they stall each other. UsableCores()
// is the smaller of the affinity mask's CPUs and the quota rounded up.
#pragma once

#include <optional>
#include <string_view>

namespace clawplan {

// >= 1. Linux: min(CPUs in sched_getaffinity, ceil(cgroup quota / period))
// over the process's cgroup and its parents (cgroup v2 cpu.max, or v1
// cpu.cfs_quota_us / cpu.cfs_period_us); elsewhere hardware_concurrency().
// Reads the files on every call (a few microseconds).
int UsableCores();

// The cores a cgroup v2 `cpu.max` file's text ("QUOTA PERIOD" or
// "max PERIOD") allows, rounded up; nullopt for no limit or text that does
// not parse (then the quota is ignored, never guessed).
std::optional<int> CoresFromCpuMax(std::string_view cpu_max);

// The same for cgroup v1's two files (quota -1 = no limit).
std::optional<int> CoresFromCfsQuota(std::string_view quota_us, std::string_view period_us);

}  // namespace clawplan
