#pragma once
/// \file
/// A batch of work units (docs/CLUSTER.md): independent pieces of a study, each with a stable
/// identity, computed over the threads of every process of the study (run/cluster.h) with
/// dynamic scheduling, since units differ in cost. A unit's result is text (JSON) that depends
/// on its identity only, so the results, and the outputs made from them, are the same for any
/// number of processes and threads. Finished units can be kept in a journal as they finish, so
/// that a run killed part-way and started again with --resume computes only what was missing.
///
/// run_batch is collective: every process of the study calls it with the same units, in the
/// same order of calls (the programs run the same deterministic steps on every rank).

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rrl::run {

/// What a unit left: its result text, or nothing when it did not finish (stopped or cancelled).
using Result = std::optional<std::string>;

/// A unit identity made of `parts` joined with "-" (e.g. {"gamma", "0.5", "seed", "3"} ->
/// "gamma-0.5-seed-3"); each part may hold only letters, digits, '.', '_', '+', '=' and '-' so that
/// the identity is a file name. Throws std::invalid_argument for another character or an empty
/// part.
std::string unit_id(const std::vector<std::string>& parts);

/// `v` as a part of a unit identity: the shortest text that reads back as the same double
/// ("0.525", "1e-05", "inf").
std::string number_part(double v);

struct Batch {
  /// The units' identities, in the order of the outputs; distinct.
  std::vector<std::string> ids;
  /// Computes unit `index`: its result text, or nullopt when it stopped early because `cancel`
  /// (the batch is decided or stopped) or the study's stop flag became true. It must depend on
  /// the unit's identity only. Called from any thread of any process; an exception fails the
  /// batch (rethrown on every process as the same kind, the message naming the unit).
  std::function<Result(int index, const std::atomic<bool>& cancel)> compute;
  /// Optional: whether the results so far (in index order, nullopt where a unit is pending)
  /// decide the batch, so that no further unit is handed out and those running are cancelled
  /// (the acquisition test of the γ search). Called on the root only.
  std::function<bool(const std::vector<Result>&)> decided;
};

/// Where finished units are kept (the root only): read(id) is a unit kept by an earlier run of
/// the same study (--resume) or nothing; keep(id, text) keeps a unit as it finishes, atomically.
struct Journal {
  std::function<Result(const std::string& id)> read;
  std::function<void(const std::string& id, const std::string& text)> keep;
};

/// A part of a batch: the units i with i % count == index.
struct Shard {
  int index = 0, count = 1;
  bool whole() const { return count == 1; }
  bool holds(int unit) const { return unit % count == index; }
};

/// Parses --shard K/N (0 <= K < N); std::invalid_argument naming the flag otherwise.
Shard parse_shard(const std::string& text);

struct BatchOptions {
  int threads = 1;                   ///< threads of each process
  const Journal* journal = nullptr;  ///< may be null: nothing kept
  /// The study's stop flag (study/stop.h), may be null. The root hands out no unit once it is
  /// set; after the batch every process's flag is set to the agreed "the batch was stopped".
  std::atomic<bool>* stop = nullptr;
  /// Whether every process gets the results (a study that goes on from them: Table 1's rows, the
  /// γ search's next step) or the root only (a learning run's controllers, written by the root).
  bool everywhere = true;
  /// Called on the root, under the batch's lock, for each unit finished by another process
  /// (progress lines count a remote unit at once).
  std::function<void(int index)> on_remote_result;
  /// --shard K/N: only the units whose index is K modulo N are computed (one job of a job
  /// array); the others stay without a result, and the shards' journals are merged afterwards
  /// (scripts/merge_units.py, docs/CLUSTER.md#job-arrays).
  Shard shard;
};

/// What the root did in a batch (for docs/PERFORMANCE.md; RRL_RUN_STATS=1 prints it): over
/// several processes, the time its coordinator waited for messages and handled them (receiving
/// results, keeping them in the journal), and how long its compute threads sat idle at the end
/// while other ranks finished; units per process.
struct BatchStats {
  double wait_seconds = 0, handle_seconds = 0, total_seconds = 0, idle_seconds = 0;
  int from_journal = 0;
  std::vector<int> units_by_rank;
};

struct BatchResult {
  std::vector<Result> results;  ///< by index; empty on the other processes unless everywhere
  bool stopped = false;         ///< the stop flag cut the batch short (agreed by all processes)
  bool partial = false;         ///< a shard of the batch: the other shards' units are missing
  bool decided = false;         ///< batch.decided said so before every unit finished
  BatchStats stats;             ///< the root's
};

/// Runs the batch over the study's processes and options.threads threads each. On the root,
/// units kept in the journal are read rather than computed. The first unit that failed (by
/// index) is rethrown on every process: std::invalid_argument, rrl::DivergenceError,
/// std::bad_alloc or std::runtime_error as the unit threw it, its message prefixed "unit ID: ".
BatchResult run_batch(const Batch& batch, const BatchOptions& options);

}  // namespace rrl::run
