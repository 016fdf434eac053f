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

}  // namespace

double memory_budget_bytes() {
  double budget = meminfo_bytes("MemAvailable");
  if (budget < 0)  // no /proc: the physical memory
    budget =
        static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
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
