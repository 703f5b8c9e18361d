#pragma once
/// \file
/// The output layer every program writes through, checked before the work starts
/// (docs/RELIABILITY.md):
///   - a result file (check_result_file) replaces only a regular file or nothing, never an
///     input of the same run, in a folder where a file can be created;
///   - a run folder (RunFolder) belongs to one run: created if missing, locked for the run's
///     life, refused when it holds an earlier run unless told to replace it, recorded in
///     `.rrl-run.json`; a run that fails removes what it wrote, except the finished work units it
///     kept (RunFolder::keep), which a run of the same study started with --resume goes on from.
/// Every refusal is std::invalid_argument with one line naming the path (bad input, exit 2).

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace rrl::io {

/// Throws std::invalid_argument("<flag> <path>: ...") unless `path` can take a result file:
/// nothing or a regular file is there, it is not one of `inputs` (the same file, also through
/// a hard link or a symlink), and a file can be created in its folder.
void check_result_file(const std::string& path, const std::vector<std::string>& inputs,
                       const std::string& flag);

/// Throws std::invalid_argument unless a file can be created in the existing folder `dir`
/// (read-only file systems, permissions, /proc), by creating an unnamed or hidden file there
/// and removing it.
void check_folder_writable(const std::string& dir, const std::string& flag);

/// A run's output folder. The record `.rrl-run.json` (docs/FORMATS.md#run-record) names the
/// program, its command line, the names it writes (`outputs`, `*` a wildcard:
/// "controller-*.json"), the state (running, complete, interrupted, failed), the files written,
/// the provenance (io/provenance.h) and, for a run that learns, its settings: the record of
/// every file in the folder, the CSV files' included.
class RunFolder {
 public:
  struct Options {
    std::string flag = "--out";          ///< the flag that named the folder, for messages
    std::string program;                 ///< recorded
    std::vector<std::string> arguments;  ///< the command line, recorded
    std::vector<std::string> outputs;    ///< the names this program may write
    bool replace = false;                ///< --replace: an earlier run's files are removed
    nlohmann::json settings;             ///< the run's effective settings; recorded unless null
    /// --resume: an earlier run of the same program and study in the folder is gone on from:
    /// the units it kept stay (kept_units()), its other files are replaced. A folder without an
    /// earlier run is simply claimed.
    bool resume = false;
    /// What determines the run's results (recorded; a resumed run's must equal the earlier's).
    nlohmann::json study;
  };
  static constexpr const char* kRecordName = ".rrl-run.json";
  /// The names of kept work units (keep()); a resumed run adopts every such file in the folder.
  static constexpr const char* kUnitPattern = "unit-*.json";

  /// Claims `path` for this run, before the work (see the file comment); throws
  /// std::invalid_argument when it cannot.
  RunFolder(const std::string& path, Options options);
  /// Without finish(): removes the files this run wrote, records "failed", and removes the
  /// folder if this run created it and nothing else is in it.
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::string& path() const { return path_; }
  /// Writes `name` (one of the outputs) atomically and records it.
  void write(const std::string& name, const std::string& content);
  /// Writes a finished work unit `name` (one of the outputs, matching kUnitPattern) atomically
  /// and records it; unlike write(), it stays when the run fails.
  void keep(const std::string& name, const std::string& content);
  /// The names of the units an earlier run of the same study kept (with resume).
  const std::set<std::string>& kept_units() const { return kept_; }
  /// Records the run's end ("complete" or "interrupted"); the files written are kept.
  void finish(const std::string& state);

 private:
  void open_or_create();       // the folder exists as one, or is created (created_)
  void lock();                 // the folder's lock, or the refusal of a concurrent run
  void replace_earlier_run();  // an earlier run's files removed, with --replace only
  bool resume_earlier_run(const nlohmann::json& earlier);  // with resume: the units adopted
  void record(const std::string& state) const;
  void remove_created_folders();
  std::string path_;
  Options options_;
  std::set<std::string> written_;
  std::set<std::string> kept_;  ///< units kept (by this run or the earlier one it resumes)
  int lock_fd_ = -1;
  std::vector<std::string> created_;  ///< folders this run created, leaf first
  bool finished_ = false;
};

}  // namespace rrl::io
