#pragma once
/// \file
/// A study of work units (run/batch.h) and its life cycle, the same for every study (a learning
/// run, the evaluation grid, the robustness map, the parameter searches, Table 1): the run
/// folder claimed on the root before the work (io/output.h; --resume adopts the units an earlier
/// run kept there, each verified), the units kept as they finish (the journal), the stop
/// handlers, the batch over the study's processes and threads, and the ends that are the same
/// for all: off the root, a shard's run, a stop. A unit file holds no provenance: it is the same
/// bytes whichever run, shard or process made it, so that shards merge
/// (scripts/merge_units.py; docs/CLUSTER.md#resume).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rrl/io/output.h"
#include "rrl/run/batch.h"
#include "rrl/study/progress.h"

namespace rrl::study {

/// The name pattern of unit files, among a run folder's outputs.
inline constexpr const char* kUnitFiles = io::RunFolder::kUnitPattern;

/// How a unit study runs: the threads of each process (0: all cores), --shard K/N (empty: the
/// whole study; one job of a job array, docs/CLUSTER.md#job-arrays) and whether progress is
/// shown.
struct UnitRun {
  int threads = 0;
  std::string shard;
  bool quiet = false;
};

/// Where a study keeps its units and its outputs.
struct UnitFolder {
  std::string path;
  io::RunFolder::Options options;
};

/// The folder RESULT.units of a search's --result `result` (none without one): an earlier run's
/// units there are replaced unless `resume` goes on from them.
std::optional<UnitFolder> search_units_folder(
    const std::string& result, bool resume, const std::string& program,
    const std::vector<std::string>& arguments, const nlohmann::json& study,
    std::function<void(const std::string&, const std::string&)> check_unit);

class UnitStudy {
 public:
  /// `name` names the study in its lines ("evaluate_grid", "robustness_search map"); `folder`
  /// is claimed now on the root (none: nothing is kept, as for a search without --result).
  UnitStudy(std::string name, const UnitRun& run, const std::optional<UnitFolder>& folder);

  /// Runs `batch`, the units the folder kept read rather than computed; a unit another process
  /// finished ticks `progress` `remote_ticks` times; `everywhere`: every process gets the
  /// results (a study that goes on from them), else the root only (run::BatchOptions).
  run::BatchResult run(const run::Batch& batch, Progress* progress, long remote_ticks,
                       bool everywhere);

  /// The exit code when this process is done with the study after run(): off the root (the root
  /// writes; 130 when stopped) or a shard's run not stopped (its units kept, state "partial",
  /// one line on stdout saying so). Nothing when the caller goes on to the outputs.
  std::optional<int> ended_here(const run::BatchResult& r);

  /// Ends a stopped study whose outputs need every unit: the folder's state "interrupted", a
  /// line on stderr saying how many `units` were kept where; exit 130.
  int interrupted(const run::BatchResult& r, const std::string& units);

  /// The journal of the folder, for a study that runs its batches itself (min-gamma's acquisition
  /// tests, search/robustness.h); null when nothing is kept.
  const run::Journal* journal() const { return folder_ ? &journal_ : nullptr; }
  /// The root's folder, or null (off the root, or nothing kept).
  io::RunFolder* folder() { return folder_ ? &*folder_ : nullptr; }
  /// Records the study's end in the folder, if any: "interrupted" or "complete".
  void finish(bool interrupted);

 private:
  std::string name_;
  UnitRun run_;
  run::Shard shard_;
  std::optional<io::RunFolder> folder_;
  run::Journal journal_;
};

}  // namespace rrl::study
