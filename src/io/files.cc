#include "rrl/io/files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rrl {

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

// The folder of `path` ("." for a bare name) and a hidden temporary name beside it.
std::string folder_of(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}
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

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read " + path);  // bad input: a missing file
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw std::invalid_argument("cannot read " + path);
  return s.str();
}

}  // namespace rrl
