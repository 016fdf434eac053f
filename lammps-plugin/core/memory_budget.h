// How many bytes this process can still take, for readers that size their buffers from a file: a
// file's claimed extent is checked against it before anything is allocated, so that a file too
// large to read (or a crafted one: a few MB of compressed zeros can claim gigabytes) is refused by
// name instead of ending in std::bad_alloc, or in the kernel's OOM killer taking this process or
// another one (a running LAMMPS job beside fitcorr).
#pragma once

#include <string>

namespace chutecorr {

// The smallest of: the memory the kernel says it can give without swapping (MemAvailable), what
// the process's memory cgroup leaves below its limit (a container's), and what the address-space
// and data limits (ulimit -v, -d) leave above this process's present size.
double memory_budget_bytes();

// "1.5 GiB", "300 MiB": a byte count for messages.
std::string show_bytes(double bytes);

}  // namespace chutecorr
