#include "memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

namespace chutecorr {

namespace {

// A field of /proc/meminfo in bytes ("MemAvailable:   123456 kB"), or -1 where there is none.
double meminfo_bytes(const std::string &field) {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kib = 0;
  std::string unit;
  while (in >> key >> kib) {
    std::getline(in, unit);
    if (key == field + ":") return kib * 1024;
  }
  return -1;
}

// This process's virtual size (the first field of /proc/self/statm, in pages), which the
// address-space limit counts.
double own_size_bytes() {
  std::ifstream in("/proc/self/statm");
  double pages = 0;
  if (!(in >> pages)) return 0;
  return pages * static_cast<double>(sysconf(_SC_PAGESIZE));
}

// A number in a file of the memory cgroup ("max", a missing file or no number: -1).
double cgroup_number(const std::string &path) {
  std::ifstream in(path);
  double v = -1;
  if (!(in >> v)) return -1;
  return v;
}

// What this process's memory cgroup leaves (its limit less its usage), or -1 where there is no
// limit: in a container MemAvailable is the host's, and the cgroup's limit is where the OOM
// killer acts. cgroup v2 ("0::PATH" in /proc/self/cgroup: memory.max, memory.current) and v1
// ("N:memory:PATH": memory.limit_in_bytes, memory.usage_in_bytes), in the group's folder under
// the mount, or in the mount itself where a container shows its own group as the root.
struct CgroupFiles {
  const char *mount, *limit, *usage;
  bool v2;
};
constexpr CgroupFiles kCgroupFiles[] = {
    {"/sys/fs/cgroup", "memory.max", "memory.current", true},
    {"/sys/fs/cgroup/unified", "memory.max", "memory.current", true},
    {"/sys/fs/cgroup/memory", "memory.limit_in_bytes", "memory.usage_in_bytes", false}};

double cgroup_room_bytes() {
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find(':'), second = line.find(':', first + 1);
    if (first == std::string::npos || second == std::string::npos) continue;
    const std::string controllers = line.substr(first + 1, second - first - 1);
    const std::string group = line.substr(second + 1);
    for (const CgroupFiles &f : kCgroupFiles) {
      if (f.v2 ? !controllers.empty() : controllers != "memory") continue;
      for (const std::string &dir : {std::string(f.mount) + group, std::string(f.mount)}) {
        const double limit = cgroup_number(dir + "/" + f.limit);
        if (limit < 0 || limit >= 4.0e18) continue;  // none here, or "no limit" (2^63 rounded down)
        return std::max(limit - std::max(cgroup_number(dir + "/" + f.usage), 0.0), 0.0);
      }
    }
  }
  return -1;
}

}  // namespace

double memory_budget_bytes() {
  double budget = meminfo_bytes("MemAvailable");
  if (budget < 0)  // no /proc: the physical memory
    budget =
        static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  const double cgroup = cgroup_room_bytes();
  if (cgroup >= 0) budget = std::min(budget, cgroup);
  for (int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    rlimit limit{};
    if (getrlimit(resource, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
      budget = std::min(budget, static_cast<double>(limit.rlim_cur) - own_size_bytes());
  }
  return std::max(budget, 0.0);
}

std::string show_bytes(double bytes) {
  const double mib = bytes / (1024.0 * 1024.0);
  char buf[32];
  if (mib >= 1024)
    std::snprintf(buf, sizeof buf, "%.1f GiB", mib / 1024);
  else
    std::snprintf(buf, sizeof buf, "%.0f MiB", mib);
  return buf;
}

}  // namespace chutecorr
