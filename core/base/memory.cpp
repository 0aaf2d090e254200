#include "murk/core/base/memory.h"

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <string>

namespace murk::base {

void keep_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest allowed threshold
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

namespace {

// The first number in a file ("max" and unreadable files give none).
bool read_number(const char* path, std::size_t& out) {
  std::ifstream f(path);
  unsigned long long v = 0;
  if (!(f >> v)) return false;
  out = static_cast<std::size_t>(v);
  return true;
}

// A "Key:  N kB" line of /proc/meminfo.
bool meminfo_kib(const std::string& key, std::size_t& out) {
  std::ifstream f("/proc/meminfo");
  std::string name;
  unsigned long long kib = 0;
  std::string unit;
  while (f >> name >> kib >> unit)
    if (name == key + ":") {
      out = static_cast<std::size_t>(kib) * 1024;
      return true;
    }
  return false;
}

}  // namespace

std::size_t available_memory_bytes() {
  std::size_t avail = 0;
  if (!meminfo_kib("MemAvailable", avail)) {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    avail = pages > 0 && page > 0 ? std::size_t(pages) * std::size_t(page) : std::numeric_limits<std::size_t>::max();
  }
  std::size_t limit = 0, used = 0;
  if (read_number("/sys/fs/cgroup/memory.max", limit) && read_number("/sys/fs/cgroup/memory.current", used))
    avail = std::min(avail, limit > used ? limit - used : 0);
  else if (read_number("/sys/fs/cgroup/memory/memory.limit_in_bytes", limit) &&
           read_number("/sys/fs/cgroup/memory/memory.usage_in_bytes", used))
    avail = std::min(avail, limit > used ? limit - used : 0);
  return avail;
}

}  // namespace murk::base
