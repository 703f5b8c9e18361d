#pragma once
/// \file
/// Writing result files so that a reader never sees half of one, even after SIGKILL: on Linux
/// the content is written to an unnamed file in the target's folder (O_TMPFILE) that is linked
/// under its name only once complete and on disk; elsewhere it is written to a hidden temporary
/// name (.NAME.tmp.PID) in the same folder and renamed over the target (atomic on POSIX).

#include <cstddef>
#include <string>

namespace rrl::io {

/// Writes `content` to `path` atomically; throws std::runtime_error naming the path on failure,
/// and std::invalid_argument if something other than a regular file is at `path` (a symlink, a
/// device node, a FIFO, a socket, a folder): only a regular file or nothing is replaced.
void write_file_atomically(const std::string& path, const std::string& content);

/// Creates the folder `path` (and its parents) if missing; throws std::runtime_error if it
/// cannot, or if `path` exists and is not a folder.
void make_directories(const std::string& path);

/// The folder of `path`: "." for a bare name, "/" for a name in the root.
std::string folder_of(const std::string& path);

/// What sits at `path` if it is not a regular file ("a symbolic link", "a device", "a FIFO",
/// "a socket", "a folder"), as words for a message; empty for a regular file or nothing.
std::string non_regular_kind(const std::string& path);

/// The most an input file may hold (a controller file of the paper's cart-pole is about 0.5 MB).
inline constexpr std::size_t kMaxInputBytes = std::size_t{256} << 20;

/// The whole content of `path`, a regular file or a pipe of at most `max_bytes`; throws
/// std::invalid_argument naming the path if it cannot be read, is a folder or a device, or is
/// larger (a missing, unreadable or oversized input file is bad input). A regular file's size is
/// checked before reading, a pipe's while reading.
std::string read_file(const std::string& path, std::size_t max_bytes = kMaxInputBytes);

/// The whole content of the regular file `path` (a run layer's own file: a record, a unit) of at
/// most `max_bytes`: opened without blocking (O_NONBLOCK) and checked on its descriptor (fstat),
/// so that a FIFO, a device or a folder in its place is refused at once, never waited on;
/// std::invalid_argument naming the path otherwise.
std::string read_regular_file(const std::string& path, std::size_t max_bytes = kMaxInputBytes);

}  // namespace rrl::io
