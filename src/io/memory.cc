#include "rrl/io/memory.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace rrl::io {

namespace {

void lower(MemoryLimit* m, std::uint64_t bytes, const char* source, bool address_space = false) {
  if (bytes > 0 && bytes < m->bytes) *m = {bytes, source, address_space};
}

std::uint64_t rlimit_of(int resource) {
  struct rlimit r;
  if (::getrlimit(resource, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return 0;
  return static_cast<std::uint64_t>(r.rlim_cur);
}

// cgroup v2: the memory.max of this process's cgroup ("max": no limit).
std::uint64_t cgroup_limit() {
  std::ifstream groups("/proc/self/cgroup");
  std::string line, path;
  while (std::getline(groups, line))
    if (line.rfind("0::", 0) == 0) path = line.substr(3);
  if (path.empty()) return 0;
  std::ifstream max("/sys/fs/cgroup" + path + "/memory.max");
  std::uint64_t bytes = 0;
  return (max >> bytes) ? bytes : 0;  // "max" does not parse: no limit
}

}  // namespace

MemoryLimit available_memory() {
  MemoryLimit m{UINT64_MAX, "no known bound"};
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0)
    lower(&m, static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page),
          "physical memory");
  lower(&m, rlimit_of(RLIMIT_AS), "the address-space limit (ulimit -v)", true);
  lower(&m, rlimit_of(RLIMIT_DATA), "the data-size limit (ulimit -d)");
  lower(&m, cgroup_limit(), "the cgroup's memory.max");
  return m;
}

std::string format_bytes(double bytes) {
  const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (bytes >= 1000 && u < 5) bytes /= 1000, ++u;
  char text[32];
  std::snprintf(text, sizeof text, bytes < 10 && u > 0 ? "%.1f %s" : "%.0f %s", bytes, units[u]);
  return text;
}

void check_memory(double needed, const std::string& what, double reserved) {
  const MemoryLimit limit = available_memory();
  if (!limit.address_space) reserved = 0;
  const double budget = (static_cast<double>(limit.bytes) - reserved) / 2.0;
  if (!(needed > budget)) return;
  throw std::invalid_argument(
      what + " would need about " + format_bytes(needed) + ", more than the " +
      format_bytes(std::max(0.0, budget)) + " this run may use (half of the " +
      format_bytes(limit.bytes) + " of " + limit.source +
      (reserved > 0 ? " less the " + format_bytes(reserved) + " its threads reserve" : "") + ")");
}

double thread_reserve_bytes(int threads) {
  struct rlimit r;
  double stack = 32 << 20;  // glibc's thread stack without a stack-size limit (x86-64)
  if (::getrlimit(RLIMIT_STACK, &r) == 0 && r.rlim_cur != RLIM_INFINITY)
    stack = static_cast<double>(r.rlim_cur);
  return std::max(0, threads - 1) * (stack + (64 << 20));
}

double json_memory_bytes(const std::string& text) {
  double commas = 0, colons = 0, containers = 0, strings = 0, characters = 0;
  const char* p = text.data();
  const char* const end = p + text.size();
  while (p < end) {
    switch (*p++) {
      case ',':
        ++commas;
        break;
      case ':':
        ++colons;
        break;
      case '[':
      case '{':
        ++containers;
        break;
      case '"':  // a string or a key: to its closing quote, escapes skipped
        ++strings;
        while (p < end && *p != '"') {
          if (*p == '\\' && p + 1 < end) ++p;
          ++p, ++characters;
        }
        if (p < end) ++p;  // the closing quote
        break;
      default:
        break;
    }
  }
  const double values = commas + containers + 1;
  return 80 * values + 96 * colons + 64 * containers + 48 * strings + 2 * characters;
}

}  // namespace rrl::io
