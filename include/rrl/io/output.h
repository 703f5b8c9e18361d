#pragma once
/// \file
/// The output layer every program writes through, checked before the work starts
/// (docs/RELIABILITY.md):
///   - a result file (check_result_file) replaces only a regular file or nothing, never an
///     input of the same run, in a folder where a file can be created;
///   - a run folder (RunFolder) belongs to one run: created if missing, locked for the run's
///     life, refused when it holds an earlier run unless told to replace it, recorded in
///     `.rrl-run.json`. Everything is checked before anything changes: the earlier record is
///     verified, the exact files to replace are listed (never an input of this run, never a
///     folder), the units to adopt are verified claims (io/unit_file.h). The earlier run's files
///     are removed only when this run finishes; a run that fails or is refused puts the folder
///     back as it was (a run into a folder of its own keeps its finished units for --resume).
/// Every refusal is std::invalid_argument with one line naming the path (bad input, exit 2).

#include <functional>
#include <map>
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
    /// What determines the run's results (recorded with its digest, io/unit_file.h; a resumed
    /// run's must equal the earlier's, and every unit adopted must name it).
    nlohmann::json study;
    /// The files this run reads: never removed or replaced (a refusal instead).
    std::vector<std::string> inputs = {};
    /// Checks the result of a unit to adopt (its identity, the result's JSON text): throws
    /// std::invalid_argument saying what is wrong with its content. May be empty; called only
    /// while the folder is claimed (in the constructor).
    std::function<void(const std::string& id, const std::string& result)> check_unit = {};
  };
  static constexpr const char* kRecordName = ".rrl-run.json";
  /// The names of kept work units (keep()); a resumed run adopts every such file in the folder.
  static constexpr const char* kUnitPattern = "unit-*.json";

  /// Where the earlier run's files this run replaces wait until it finishes (a hidden folder
  /// inside the run folder).
  static constexpr const char* kReplacedName = ".rrl-replaced";

  /// Claims `path` for this run, before the work (see the file comment); throws
  /// std::invalid_argument, having changed nothing, when it cannot.
  RunFolder(const std::string& path, Options options);
  /// Without finish(): removes the files this run wrote and puts back the earlier run's (its
  /// files and its record). In a folder that held no earlier run, the units this run kept stay
  /// under a record "failed"; if it kept none, the folder is removed when this run created it.
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::string& path() const { return path_; }
  /// Writes `name` (one of the outputs) atomically and records it.
  void write(const std::string& name, const std::string& content);
  /// Writes a finished work unit `name` (one of the outputs, matching kUnitPattern) atomically
  /// and records it; unlike write(), it stays when the run fails.
  void keep(const std::string& name, const std::string& content);
  /// The verified results of the units an earlier run of the same study kept (with resume),
  /// by unit identity.
  const std::map<std::string, std::string>& adopted_units() const { return adopted_; }
  /// The digest of the study (io/unit_file.h), which every unit file of this run names.
  const std::string& study_digest() const { return digest_; }
  /// Records the run's end ("complete", "interrupted", "partial"); the files written are kept,
  /// the earlier run's that were not written again are removed.
  void finish(const std::string& state);

 private:
  void open_or_create();    // the folder exists as one, or is created (created_)
  void lock();              // the folder's lock, or the refusal of a concurrent run
  void plan_earlier_run();  // what to replace: checked, not done
  void adopt_units(const nlohmann::json& earlier);        // with resume: verified units
  void check_replaceable(const std::string& name) const;  // not a folder, not an input
  void set_aside(const std::string& name);                // an earlier file into kReplacedName
  void restore_earlier_run();                             // the folder as before this run
  void record(const std::string& state) const;
  void remove_created_folders();
  std::string path_;
  Options options_;
  std::string digest_;
  std::set<std::string> written_;
  std::set<std::string> kept_;  ///< units kept (by this run or the earlier one it resumes)
  std::map<std::string, std::string> adopted_;  ///< resumed units' verified results, by identity
  std::set<std::string> earlier_;               ///< the earlier run's files this run replaces
  std::set<std::string> set_aside_;  ///< those moved into kReplacedName, removed at finish()
  bool had_record_ = false;
  std::string earlier_record_;  ///< its bytes, put back if this run fails
  int lock_fd_ = -1;
  std::vector<std::string> created_;  ///< folders this run created, leaf first
  bool finished_ = false;
};

}  // namespace rrl::io
