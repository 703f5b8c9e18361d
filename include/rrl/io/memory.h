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
  std::string source;          ///< e.g. "physical memory", "ulimit -v"
  bool address_space = false;  ///< the bound is the address-space limit (ulimit -v)
};
MemoryLimit available_memory();

/// "1.2 GB", "350 MB", "12 kB" (powers of 1000).
std::string format_bytes(double bytes);

/// Throws std::invalid_argument("<what> would need about X, more than the Y this run may use
/// (half of the Z of <source>)") when `needed` exceeds half of available_memory(). `reserved`
/// is address space the run maps whether it uses it or not (thread_reserve_bytes): under an
/// address-space limit it is taken from the limit before it is halved ("... less the R its
/// threads reserve"); otherwise it takes no memory and is not counted.
void check_memory(double needed, const std::string& what, double reserved = 0);

/// The address space that `threads` compute threads (the main thread one of them) reserve
/// beyond one thread's: a stack each (the stack-size limit, usually 8 MiB) and a malloc arena
/// each (64 MiB in glibc), mapped when a thread starts, used or not.
double thread_reserve_bytes(int threads);

/// An upper bound on the memory that parsing `text` into nlohmann::json takes beside the text,
/// from one pass over it that counts values, members, containers and strings (no allocation):
/// per value 80 bytes (its place in a vector at up to twice its size, and the stack of 16-byte
/// values that json's destructor fills), per object member 96 (a std::map node), per array or
/// object 64, per string 48 and twice its characters. A controller file of numbers needs about
/// 4 bytes per byte of text; 100 MB of "0,0,..." about 40 (measured: 17 in resident memory, 23
/// to 26 in address space; docs/RELIABILITY.md#memory).
double json_memory_bytes(const std::string& text);

}  // namespace rrl::io
