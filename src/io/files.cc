#include "rrl/io/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace rrl::io {

namespace {

// Writes all of `content` to `fd` and flushes it to disk; false (errno set) on failure.
bool write_all(int fd, const std::string& content) {
  const char* p = content.data();
  size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    left -= static_cast<size_t>(n);
  }
  return ::fsync(fd) == 0;
}

[[noreturn]] void cannot_write(const std::string& path, int error) {
  throw std::runtime_error("cannot write " + path + ": " + std::strerror(error));
}

// A hidden temporary name beside `path`.
std::string temporary_name(const std::string& path) {
  const auto slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  return dir + "." + base + ".tmp." + std::to_string(::getpid());
}

// Linux: the content goes into an unnamed file (O_TMPFILE) that gets a name only once it is
// complete and on disk, so not even SIGKILL can leave a partial file behind. Returns false
// (nothing written) where O_TMPFILE or /proc/self/fd is not available.
bool write_via_unnamed_file(const std::string& path, const std::string& content) {
#ifdef O_TMPFILE
  const int fd = ::open(folder_of(path).c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (fd < 0) return false;  // e.g. EOPNOTSUPP: the file system has no unnamed files
  if (!write_all(fd, content)) {
    const int error = errno;
    ::close(fd);
    cannot_write(path, error);
  }
  const std::string self = "/proc/self/fd/" + std::to_string(fd);
  // A fresh name is linked directly; an existing file is replaced by a rename, through a
  // complete temporary (all that can be left behind, if the process dies in between).
  bool linked = ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, path.c_str(), AT_SYMLINK_FOLLOW) == 0;
  int error = errno;
  if (!linked && error == EEXIST) {
    const std::string tmp = temporary_name(path);
    ::unlink(tmp.c_str());
    if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, tmp.c_str(), AT_SYMLINK_FOLLOW) == 0) {
      linked = std::rename(tmp.c_str(), path.c_str()) == 0;
      error = errno;
      if (!linked) ::unlink(tmp.c_str());
    } else {
      error = errno;
    }
  }
  ::close(fd);
  if (linked) return true;
  if (error == ENOENT && ::access("/proc/self/fd", F_OK) != 0) return false;  // no /proc
  cannot_write(path, error);
#else
  (void)path;
  (void)content;
  return false;
#endif
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& content) {
  // Only a regular file or nothing is replaced: a rename over a symlink, a device node or a FIFO
  // would destroy what the path points at (rrl/io/output.h checks this before the work too).
  if (const std::string kind = non_regular_kind(path); !kind.empty())
    throw std::invalid_argument(path + " is " + kind +
                                ", not a regular file: refusing to replace it");
  if (write_via_unnamed_file(path, content)) return;
  // Elsewhere: a hidden temporary name in the same folder, renamed over the target once complete.
  const std::string tmp = temporary_name(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) cannot_write(path, errno);
  bool ok = write_all(fd, content);
  int error = ok ? 0 : errno;
  if (::close(fd) != 0 && ok) ok = false, error = errno;
  if (ok && std::rename(tmp.c_str(), path.c_str()) != 0) ok = false, error = errno;
  if (!ok) {
    ::unlink(tmp.c_str());
    cannot_write(path, error);
  }
}

void make_directories(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    if (!std::filesystem::is_directory(path, ec))
      throw std::runtime_error(path + " exists and is not a folder");
    return;
  }
  std::filesystem::create_directories(path, ec);
  if (ec) throw std::runtime_error("cannot create folder " + path + ": " + ec.message());
}

std::string folder_of(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string non_regular_kind(const std::string& path) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0) return "";  // nothing there (or unreachable: said later)
  switch (st.st_mode & S_IFMT) {
    case S_IFREG:
      return "";
    case S_IFLNK:
      return "a symbolic link";
    case S_IFDIR:
      return "a folder";
    case S_IFIFO:
      return "a FIFO";
    case S_IFCHR:
    case S_IFBLK:
      return "a device";
    case S_IFSOCK:
      return "a socket";
    default:
      return "not a regular file";
  }
}

namespace {

// The rest of `fd` (at most max_bytes; `path` names it in errors).
std::string read_all(int fd, const std::string& path, std::size_t max_bytes) {
  auto too_large = [&] {
    throw std::invalid_argument(path + " is larger than " + std::to_string(max_bytes >> 20) +
                                " MiB, the most rrl reads from an input file");
  };
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::invalid_argument("cannot read " + path + ": " + std::strerror(errno));
    if (n == 0) break;
    if (text.size() + static_cast<size_t>(n) > max_bytes) too_large();
    text.append(buffer, static_cast<size_t>(n));
  }
  return text;
}

struct Closer {
  int fd;
  ~Closer() { ::close(fd); }
};

}  // namespace

std::string read_regular_file(const std::string& path, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO returns at once instead of waiting for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw std::invalid_argument("cannot read " + path + ": " + std::strerror(errno));
  Closer closer{fd};
  struct stat st;
  if (::fstat(fd, &st) != 0)
    throw std::invalid_argument("cannot read " + path + ": " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) {
    const char* kind = S_ISDIR(st.st_mode)    ? "a folder"
                       : S_ISFIFO(st.st_mode) ? "a FIFO"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "a device";
    throw std::invalid_argument(path + " is " + kind + ", not a regular file");
  }
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes)
    throw std::invalid_argument(path + " is larger than " + std::to_string(max_bytes >> 20) +
                                " MiB, the most rrl reads from such a file");
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return read_all(fd, path, max_bytes);
}

std::string read_file(const std::string& path, std::size_t max_bytes) {
  // What the path is, before opening it: opening a device can block or have effects.
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw std::invalid_argument("cannot read " + path + ": " + std::strerror(errno));
  const auto type = st.st_mode & S_IFMT;
  if (type == S_IFDIR) throw std::invalid_argument(path + " is a folder, not a file");
  if (type != S_IFREG && type != S_IFIFO)
    throw std::invalid_argument(path + " is " + (type == S_IFSOCK ? "a socket" : "a device") +
                                ", not a regular file");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);  // a pipe: waits for its writer
  if (fd < 0) throw std::invalid_argument("cannot read " + path + ": " + std::strerror(errno));
  Closer closer{fd};
  if (type == S_IFREG && static_cast<std::uint64_t>(st.st_size) > max_bytes)
    throw std::invalid_argument(path + " is larger than " + std::to_string(max_bytes >> 20) +
                                " MiB, the most rrl reads from an input file");
  return read_all(fd, path, max_bytes);  // a pipe is read as it comes, never more than max_bytes
}

}  // namespace rrl::io
