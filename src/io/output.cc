#include "rrl/io/output.h"

#include <dirent.h>
#include <fcntl.h>
#include <fnmatch.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "rrl/io/files.h"
#include "rrl/io/provenance.h"

namespace rrl::io {

namespace {

[[noreturn]] void refuse(const std::string& flag, const std::string& path, const std::string& why) {
  throw std::invalid_argument(flag + " " + path + ": " + why);
}

bool matches_any(const std::string& name, const std::vector<std::string>& patterns) {
  return std::any_of(patterns.begin(), patterns.end(), [&](const std::string& p) {
    return ::fnmatch(p.c_str(), name.c_str(), FNM_PERIOD) == 0;
  });
}

std::vector<std::string> entries_of(const std::string& dir) {
  std::vector<std::string> names;
  DIR* d = ::opendir(dir.c_str());
  if (!d) return names;
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name != "." && name != "..") names.push_back(name);
  }
  ::closedir(d);
  std::sort(names.begin(), names.end());
  return names;
}

// The earlier run's record in `dir`, or null if there is none (an unreadable one counts as a
// record of unknown outputs).
nlohmann::json earlier_record(const std::string& dir, bool* present) {
  const std::string path = dir + "/" + RunFolder::kRecordName;
  *present = ::access(path.c_str(), F_OK) == 0;
  if (!*present) return nullptr;
  try {
    const nlohmann::json j = nlohmann::json::parse(read_file(path, 1 << 24));
    return j.is_object() ? j : nlohmann::json(nullptr);
  } catch (const std::exception&) {
    return nullptr;
  }
}

std::vector<std::string> string_list(const nlohmann::json& record, const char* key) {
  std::vector<std::string> out;
  if (record.is_object() && record.contains(key) && record[key].is_array())
    for (const auto& v : record[key])
      if (v.is_string()) out.push_back(v.get<std::string>());
  return out;
}

}  // namespace

void check_folder_writable(const std::string& dir, const std::string& flag) {
#ifdef O_TMPFILE
  const int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0600);
  if (fd >= 0) {
    ::close(fd);  // an unnamed file: gone with its descriptor
    return;
  }
  if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL)
    refuse(flag, dir, std::string("cannot create a file there: ") + std::strerror(errno));
#endif
  const std::string probe = dir + "/.rrl-probe." + std::to_string(::getpid());
  const int named = ::open(probe.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0600);
  if (named < 0)
    refuse(flag, dir, std::string("cannot create a file there: ") + std::strerror(errno));
  ::close(named);
  ::unlink(probe.c_str());
}

void check_result_file(const std::string& path, const std::vector<std::string>& inputs,
                       const std::string& flag) {
  if (path.empty()) throw std::invalid_argument(flag + " must not be empty");
  if (const std::string kind = non_regular_kind(path); !kind.empty())
    refuse(flag, path, "is " + kind + ", not a regular file: refusing to replace it");
  struct stat st;
  if (::lstat(path.c_str(), &st) == 0) {
    for (const std::string& input : inputs) {
      struct stat in;
      if (::stat(input.c_str(), &in) == 0 && in.st_dev == st.st_dev && in.st_ino == st.st_ino)
        refuse(flag, path, "is the input file " + input + " of this run: refusing to overwrite it");
    }
  } else if (errno != ENOENT) {
    refuse(flag, path, std::strerror(errno));
  }
  const std::string dir = folder_of(path);
  struct stat d;
  if (::stat(dir.c_str(), &d) != 0)
    refuse(flag, path, "its folder " + dir + " cannot be used: " + std::strerror(errno));
  if (!S_ISDIR(d.st_mode)) refuse(flag, path, dir + " is not a folder");
  check_folder_writable(dir, flag);
}

RunFolder::RunFolder(const std::string& path, Options options)
    : path_(path), options_(std::move(options)) {
  if (path_.empty()) throw std::invalid_argument(options_.flag + " must not be empty");
  open_or_create();
  try {
    lock();
    check_folder_writable(path_, options_.flag);
    replace_earlier_run();
    record("running");
  } catch (...) {
    if (lock_fd_ >= 0) ::close(lock_fd_);
    remove_created_folders();
    throw;
  }
}

void RunFolder::open_or_create() {
  const std::string& flag = options_.flag;
  struct stat st;
  if (::stat(path_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) refuse(flag, path_, "exists and is not a folder");
  } else if (errno == ENOENT) {
    if (::lstat(path_.c_str(), &st) == 0) refuse(flag, path_, "is a dangling symbolic link");
    // The folders this run creates, leaf first, so that a refused run removes them again.
    for (std::string p = path_; !p.empty() && p != "/" && p != "." && ::lstat(p.c_str(), &st) != 0;
         p = folder_of(p))
      created_.push_back(p);
    try {
      make_directories(path_);
    } catch (const std::exception& e) {
      created_.clear();
      throw std::invalid_argument(flag + ": " + e.what());
    }
  } else {
    refuse(flag, path_, std::strerror(errno));
  }
}

void RunFolder::lock() {
  lock_fd_ = ::open(path_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_fd_ < 0)
    refuse(options_.flag, path_, std::string("cannot open: ") + std::strerror(errno));
  // Released by the kernel when the process ends, however it ends. A file system without
  // locks (ENOLCK) runs unlocked.
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK)
    refuse(options_.flag, path_, "is in use by another run (it holds the folder's lock)");
}

void RunFolder::replace_earlier_run() {
  const std::string& flag = options_.flag;
  bool has_record = false;
  const nlohmann::json earlier = earlier_record(path_, &has_record);
  std::vector<std::string> patterns = options_.outputs;
  for (const std::string& p : string_list(earlier, "outputs")) patterns.push_back(p);
  const std::vector<std::string> listed = string_list(earlier, "files");
  std::vector<std::string> old;
  for (const std::string& name : entries_of(path_))
    if (name != kRecordName && (matches_any(name, patterns) ||
                                std::find(listed.begin(), listed.end(), name) != listed.end()))
      old.push_back(name);
  if (!has_record && old.empty()) return;
  if (options_.resume && has_record && resume_earlier_run(earlier))
    old.erase(std::remove_if(old.begin(), old.end(),
                             [&](const std::string& n) {
                               return kept_.count(n) > 0;
                             }),
              old.end());
  else if (!options_.replace) {
    const std::string by =
        earlier.is_object() && earlier.contains("program") && earlier["program"].is_string()
            ? " of " + earlier["program"].get<std::string>()
            : "";
    refuse(flag, path_,
           "holds an earlier run" + by + " (" + std::to_string(old.size()) +
               " files); give --replace to replace it, or choose another folder");
  }
  for (const std::string& name : old) {
    const std::string file = path_ + "/" + name;
    struct stat st;
    if (::lstat(file.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
      refuse(flag, path_, "cannot replace the earlier run: " + name + " is a folder");
    if (::unlink(file.c_str()) != 0 && errno != ENOENT)
      refuse(flag, path_, "cannot remove the earlier run's " + name + ": " + std::strerror(errno));
  }
}

bool RunFolder::resume_earlier_run(const nlohmann::json& earlier) {
  const std::string& flag = options_.flag;
  if (!earlier.is_object() || earlier.value("program", "") != options_.program)
    refuse(flag, path_, "--resume: the folder holds a run of another program");
  if (!earlier.contains("study") || earlier["study"] != options_.study)
    refuse(flag, path_,
           "--resume: the folder holds a run of another study (other flags or settings); give "
           "--replace to start it again, or choose another folder");
  // Every unit file there, listed or not: a run killed between writing a unit and rewriting
  // the record leaves one unlisted, complete (written atomically) and of this study.
  for (const std::string& name : entries_of(path_))
    if (::fnmatch(kUnitPattern, name.c_str(), FNM_PERIOD) == 0) {
      kept_.insert(name);
      written_.insert(name);  // this run's file now: listed in its record
    }
  return true;
}

RunFolder::~RunFolder() {
  if (!finished_) {
    for (const std::string& name : written_)
      if (kept_.count(name) == 0) ::unlink((path_ + "/" + name).c_str());
    const std::string record_path = path_ + "/" + kRecordName;
    if (!written_.empty()) {
      written_ = kept_;  // what stays
      try {
        record("failed");  // the folder held part of this run: say so
      } catch (...) {
      }
    } else {
      ::unlink(record_path.c_str());  // nothing was written: as if the run never started
      remove_created_folders();
    }
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void RunFolder::remove_created_folders() {
  for (const std::string& dir : created_)
    if (::rmdir(dir.c_str()) != 0) break;  // not empty: someone else's now
  created_.clear();
}

void RunFolder::write(const std::string& name, const std::string& content) {
  if (!matches_any(name, options_.outputs))
    throw std::logic_error(name + " is not among the run's declared outputs");
  written_.insert(name);
  write_file_atomically(path_ + "/" + name, content);
}

void RunFolder::keep(const std::string& name, const std::string& content) {
  if (::fnmatch(kUnitPattern, name.c_str(), FNM_PERIOD) != 0)
    throw std::logic_error(name + " is not the name of a unit file");
  write(name, content);
  kept_.insert(name);
  // The record lists the units at the run's end; a resumed run finds a killed run's units by
  // their names (resume_earlier_run), so the record is not rewritten for each.
}

void RunFolder::finish(const std::string& state) {
  record(state);
  finished_ = true;
}

void RunFolder::record(const std::string& state) const {
  // Sets, so sorted: units finish in any order over threads and processes, the record does not.
  const std::vector<std::string> files(written_.begin(), written_.end()),
      units(kept_.begin(), kept_.end());
  nlohmann::json j = {
      {"format", "rrl-run"},         {"version", 1},
      {"program", options_.program}, {"arguments", options_.arguments},
      {"outputs", options_.outputs}, {"state", state},
      {"files", files},              {"provenance", provenance(options_.arguments)}};
  if (!options_.settings.is_null()) j["settings"] = options_.settings;
  if (!options_.study.is_null()) j["study"] = options_.study;
  if (!units.empty()) j["units"] = units;
  write_file_atomically(path_ + "/" + kRecordName, j.dump(1) + "\n");
}

}  // namespace rrl::io
