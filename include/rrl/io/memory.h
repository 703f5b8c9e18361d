#pragma once
/// \file
/// The memory a run may use, so that a run too large for this machine is refused before it
/// starts (docs/RELIABILITY.md) instead of aborting when memory runs out.

#include <cstdint>
#include <string>

namespace rrl::io {

/// The memory available to this process and where the bound comes from: the smallest of the
/// physical memory, the address-space and data-size limits (ulimit -v, -d) and the cgroup's
/// memory.max.
struct MemoryLimit {
  std::uint64_t bytes = 0;
  std::string source;  ///< e.g. "physical memory", "ulimit -v"
};
MemoryLimit available_memory();

/// "1.2 GB", "350 MB", "12 kB" (powers of 1000).
std::string format_bytes(double bytes);

/// Throws std::invalid_argument("<what> would need about X, more than the Y this run may use
/// (half of the Z of <source>)") when `needed` exceeds half of available_memory().
void check_memory(double needed, const std::string& what);

}  // namespace rrl::io
