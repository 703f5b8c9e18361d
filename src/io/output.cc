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
#include "rrl/io/unit_file.h"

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

// A pattern a record may name among its outputs: a plain name, or one '*' between a prefix of
// at least two characters and a suffix ("controller-*.json"); never "*" or "*.json", which
// would let a record claim files of any origin.
bool is_output_pattern(const std::string& p) {
  if (p.empty() || p[0] == '.' || p.find_first_of("/?[]\\") != std::string::npos) return false;
  const auto star = p.find('*');
  return star == std::string::npos || (star >= 2 && p.find('*', star + 1) == std::string::npos);
}

bool is_plain_name(const std::string& n) {
  return !n.empty() && n != "." && n != ".." && n.find('/') == std::string::npos;
}

std::vector<std::string> string_list(const nlohmann::json& record, const char* key) {
  std::vector<std::string> out;
  if (record.is_object() && record.contains(key) && record[key].is_array())
    for (const auto& v : record[key])
      if (v.is_string()) out.push_back(v.get<std::string>());
  return out;
}

// The earlier run's record in `dir` (its bytes in *text), verified to be one rrl writes: a
// regular file, JSON, format "rrl-run", a program, outputs that are patterns of rrl's kind and
// files that are plain names among them. Null if there is none; std::invalid_argument otherwise.
nlohmann::json earlier_record(const std::string& dir, const std::string& flag, std::string* text) {
  const std::string path = dir + "/" + RunFolder::kRecordName;
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0) return nullptr;
  auto refuse_record = [&](const std::string& why) {
    refuse(flag, dir,
           std::string(RunFolder::kRecordName) + " " + why +
               ": not a record rrl writes; remove it by hand or choose another folder");
  };
  try {
    *text = read_regular_file(path, std::size_t{1} << 24);
  } catch (const std::invalid_argument& e) {
    refuse(flag, dir, e.what());
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception&) {
    refuse_record("is not JSON");
  }
  if (!j.is_object() || j.value("format", "") != "rrl-run" || !j.contains("program") ||
      !j["program"].is_string() || !j.contains("outputs") || !j["outputs"].is_array())
    refuse_record("lacks its format, program or outputs");
  for (const auto& p : j["outputs"])
    if (!p.is_string() || !is_output_pattern(p.get<std::string>()))
      refuse_record("names the outputs " + p.dump());
  const std::vector<std::string> outputs = string_list(j, "outputs");
  if (j.contains("files") && !j["files"].is_array()) refuse_record("has files that are no list");
  for (const auto& f : j.value("files", nlohmann::json::array()))
    if (!f.is_string() || !is_plain_name(f.get<std::string>()) ||
        !matches_any(f.get<std::string>(), outputs))
      refuse_record("names the file " + f.dump() + " outside its outputs");
  return j;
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
  if (!options_.study.is_null()) digest_ = io::study_digest(options_.program, options_.study);
  open_or_create();
  try {
    lock();
    check_folder_writable(path_, options_.flag);
    plan_earlier_run();  // everything checked; nothing changed yet
    for (const std::string& name : earlier_) set_aside(name);
    record("running");
    options_.check_unit = nullptr;  // used only here: what it refers to may not outlive the claim
  } catch (...) {
    if (!set_aside_.empty()) restore_earlier_run();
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

void RunFolder::plan_earlier_run() {
  const std::string& flag = options_.flag;
  const nlohmann::json earlier = earlier_record(path_, flag, &earlier_record_);
  had_record_ = !earlier.is_null();
  std::vector<std::string> patterns = options_.outputs;
  for (const std::string& p : string_list(earlier, "outputs")) patterns.push_back(p);
  for (const std::string& name : entries_of(path_))
    if (name != kRecordName && matches_any(name, patterns)) earlier_.insert(name);
  if (!had_record_ && earlier_.empty()) return;
  if (options_.resume && had_record_) {
    adopt_units(earlier);
  } else if (!options_.replace) {
    const std::string by = had_record_ ? " of " + earlier["program"].get<std::string>() : "";
    refuse(flag, path_,
           "holds an earlier run" + by + " (" + std::to_string(earlier_.size()) +
               " files); give --replace to replace it, or choose another folder");
  }
  for (const std::string& name : earlier_) check_replaceable(name);
  struct stat st;
  const std::string aside = path_ + "/" + kReplacedName;
  if (::lstat(aside.c_str(), &st) == 0 && !S_ISDIR(st.st_mode))
    refuse(flag, path_, std::string(kReplacedName) + " is not a folder; remove it by hand");
}

void RunFolder::check_replaceable(const std::string& name) const {
  const std::string file = path_ + "/" + name;
  struct stat st;
  if (::lstat(file.c_str(), &st) != 0) return;
  if (S_ISDIR(st.st_mode))
    refuse(options_.flag, path_, "cannot replace the earlier run: " + name + " is a folder");
  for (const std::string& input : options_.inputs) {
    struct stat in;
    if (::stat(input.c_str(), &in) == 0 && in.st_dev == st.st_dev && in.st_ino == st.st_ino)
      refuse(options_.flag, path_,
             "replacing the earlier run would remove " + name + ", an input of this run (" + input +
                 "); choose another folder");
  }
}

void RunFolder::adopt_units(const nlohmann::json& earlier) {
  const std::string& flag = options_.flag;
  if (earlier.value("program", "") != options_.program)
    refuse(flag, path_, "--resume: the folder holds a run of another program");
  if (!earlier.contains("study") || earlier["study"] != options_.study)
    refuse(flag, path_,
           "--resume: the folder holds a run of another study (other flags or settings); give "
           "--replace to start it again, or choose another folder");
  // Every unit file there (among the earlier run's files: unit-*.json is an output of every
  // program that keeps units), listed or not (a run killed between writing a unit and its
  // record leaves one unlisted), each a claim verified before anything is adopted.
  const std::string prefix = "unit-", suffix = ".json";
  const std::set<std::string> files = earlier_;
  for (const std::string& name : files) {
    if (::fnmatch(kUnitPattern, name.c_str(), FNM_PERIOD) != 0) continue;
    const std::string path = path_ + "/" + name;
    const std::string id = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    try {
      const std::string result = verified_unit_result(read_regular_file(path), path, id, digest_);
      if (options_.check_unit) options_.check_unit(id, result);
      adopted_[id] = result;
    } catch (const std::invalid_argument& e) {
      const std::string why = e.what();
      // The reason without the path, which the message names once.
      const bool named = why.compare(0, path.size(), path) == 0 && why.size() > path.size() + 1;
      const std::string reason =
          named ? why.substr(path.size() + (why[path.size()] == ':' ? 2 : 1)) : why;
      refuse(flag, path_, "--resume: refusing " + name + ": " + reason + " (nothing was changed)");
    }
    kept_.insert(name);
    written_.insert(name);  // this run's file now: listed in its record
    earlier_.erase(name);
  }
}

void RunFolder::set_aside(const std::string& name) {
  const std::string file = path_ + "/" + name, aside = path_ + "/" + kReplacedName;
  struct stat st;
  if (::lstat(file.c_str(), &st) != 0) return;  // gone meanwhile: nothing to keep
  if (::mkdir(aside.c_str(), 0700) != 0 && errno != EEXIST)
    throw std::runtime_error("cannot create " + aside + ": " + std::strerror(errno));
  if (std::rename(file.c_str(), (aside + "/" + name).c_str()) != 0)
    throw std::runtime_error("cannot set aside " + file + ": " + std::strerror(errno));
  set_aside_.insert(name);
}

void RunFolder::restore_earlier_run() {
  const std::string aside = path_ + "/" + kReplacedName;
  for (const std::string& name : set_aside_)
    std::rename((aside + "/" + name).c_str(), (path_ + "/" + name).c_str());
  set_aside_.clear();
  ::rmdir(aside.c_str());  // only if empty: a killed run's leftovers stay
  if (!had_record_) return;
  try {
    write_file_atomically(path_ + "/" + kRecordName, earlier_record_);
  } catch (...) {
  }
}

RunFolder::~RunFolder() {
  if (!finished_) {
    const bool earlier_run = had_record_ || !set_aside_.empty();
    // A run that replaces another takes its own units too: they are of another study than the
    // record put back. A resumed run's units are of the earlier run's study: they stay.
    const bool drop_units = earlier_run && !options_.resume;
    for (const std::string& name : written_)
      if (kept_.count(name) == 0 || drop_units) ::unlink((path_ + "/" + name).c_str());
    if (earlier_run && had_record_) {
      restore_earlier_run();
    } else if (!earlier_run && !written_.empty()) {
      written_ = kept_;  // what stays
      try {
        record("failed");  // the folder held part of this run: say so
      } catch (...) {
      }
    } else {
      if (earlier_run) restore_earlier_run();
      ::unlink((path_ + "/" + kRecordName).c_str());  // as if the run never started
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
  // their names (adopt_units), so the record is not rewritten for each.
}

void RunFolder::finish(const std::string& state) {
  // The record first (if it cannot be written, the destructor puts the earlier run back), then
  // the earlier run's files, set aside when this run began, go.
  record(state);
  finished_ = true;
  const std::string aside = path_ + "/" + kReplacedName;
  for (const std::string& name : entries_of(aside)) ::unlink((aside + "/" + name).c_str());
  ::rmdir(aside.c_str());
  set_aside_.clear();
}

void RunFolder::record(const std::string& state) const {
  // Sets, so sorted: units finish in any order over threads and processes, the record does not.
  const std::vector<std::string> files(written_.begin(), written_.end()),
      units(kept_.begin(), kept_.end());
  nlohmann::json j = {{"format", "rrl-run"},
                      {"version", 1},
                      {"program", options_.program},
                      {"arguments", options_.arguments},
                      {"outputs", options_.outputs},
                      {"state", state},
                      {"files", files},
                      {"provenance", provenance(options_.arguments)}};
  if (!options_.settings.is_null()) j["settings"] = options_.settings;
  if (!options_.study.is_null()) j["study"] = options_.study, j["study_digest"] = digest_;
  if (!units.empty()) j["units"] = units;
  write_file_atomically(path_ + "/" + kRecordName, j.dump(1) + "\n");
}

}  // namespace rrl::io
