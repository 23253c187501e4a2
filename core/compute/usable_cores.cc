#include "clawplan/compute/usable_cores.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#if defined(__linux__)
#include <sched.h>
#endif

namespace clawplan {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\n')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\n')) {
    s.remove_suffix(1);
  }
  return s;
}

std::optional<long long> ParseInteger(std::string_view s) {
  s = Trim(s);
  long long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<int> CoresFromQuota(long long quota, long long period) {
  if (quota <= 0 || period <= 0) return std::nullopt;
  const long long cores = (quota + period - 1) / period;
  return static_cast<int>(std::clamp<long long>(cores, 1, 1 << 20));
}

std::optional<std::string> ReadSmallFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void Limit(std::optional<int> cores, int* best) {
  if (cores && *cores < *best) *best = *cores;
}

#if defined(__linux__)
// The process's cgroup directories, its own first, then each parent up to
// the mount point (a parent's quota binds its children too).
void LimitByCgroups(int* best) {
  const std::optional<std::string> self = ReadSmallFile("/proc/self/cgroup");
  if (!self) return;
  std::istringstream lines(*self);
  std::string line;
  while (std::getline(lines, line)) {
    // "ID:CONTROLLERS:PATH"; v2 is "0::PATH", v1's cpu controller "N:cpu,cpuacct:PATH".
    const std::size_t a = line.find(':');
    const std::size_t b = a == std::string::npos ? a : line.find(':', a + 1);
    if (b == std::string::npos) continue;
    const std::string controllers = line.substr(a + 1, b - a - 1);
    std::string path = line.substr(b + 1);
    const bool v2 = controllers.empty();
    bool v1_cpu = false;
    std::istringstream names(controllers);
    for (std::string name; std::getline(names, name, ',');) v1_cpu |= name == "cpu";
    if (!v2 && !v1_cpu) continue;
    const std::string root = v2 ? "/sys/fs/cgroup" : "/sys/fs/cgroup/" + controllers;
    for (;;) {
      const std::string dir = root + (path == "/" ? "" : path);
      if (v2) {
        if (auto text = ReadSmallFile(dir + "/cpu.max")) Limit(CoresFromCpuMax(*text), best);
      } else {
        auto quota = ReadSmallFile(dir + "/cpu.cfs_quota_us");
        auto period = ReadSmallFile(dir + "/cpu.cfs_period_us");
        if (quota && period) Limit(CoresFromCfsQuota(*quota, *period), best);
      }
      if (path.empty() || path == "/") break;
      const std::size_t slash = path.rfind('/');
      path = slash == 0 || slash == std::string::npos ? "/" : path.substr(0, slash);
    }
  }
}
#endif

}  // namespace

std::optional<int> CoresFromCpuMax(std::string_view cpu_max) {
  cpu_max = Trim(cpu_max);
  const std::size_t space = cpu_max.find(' ');
  if (space == std::string_view::npos) return std::nullopt;
  const std::string_view quota = cpu_max.substr(0, space);
  if (quota == "max") return std::nullopt;
  const std::optional<long long> q = ParseInteger(quota);
  const std::optional<long long> p = ParseInteger(cpu_max.substr(space + 1));
  if (!q || !p) return std::nullopt;
  return CoresFromQuota(*q, *p);
}

std::optional<int> CoresFromCfsQuota(std::string_view quota_us, std::string_view period_us) {
  const std::optional<long long> q = ParseInteger(quota_us);
  const std::optional<long long> p = ParseInteger(period_us);
  if (!q || !p) return std::nullopt;
  return CoresFromQuota(*q, *p);
}

int UsableCores() {
  int best = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
#if defined(__linux__)
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    const int in_mask = CPU_COUNT(&set);
    if (in_mask >= 1) best = std::min(best, in_mask);
  }
  LimitByCgroups(&best);
#endif
  return std::max(1, best);
}

}  // namespace clawplan
