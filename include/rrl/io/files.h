#pragma once
/// \file
/// Writing result files so that a reader never sees half of one, even after SIGKILL: on Linux
/// the content is written to an unnamed file in the target's folder (O_TMPFILE) that is linked
/// under its name only once complete and on disk; elsewhere it is written to a hidden temporary
/// name (.NAME.tmp.PID) in the same folder and renamed over the target (atomic on POSIX).

#include <string>

namespace rrl {

/// Writes `content` to `path` atomically; throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& content);

/// Creates the folder `path` (and its parents) if missing; throws std::runtime_error if it
/// cannot, or if `path` exists and is not a folder.
void make_directories(const std::string& path);

/// The whole content of `path`; throws std::invalid_argument naming the path if it cannot be read
/// (a missing or unreadable input file is bad input).
std::string read_file(const std::string& path);

}  // namespace rrl
