// The root's state of one batch (run/batch.h), shared by its compute threads and, under MPI, its
// coordinator (mpi_batch.cc): which units are handed out, their outcomes, the journal.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <vector>

#include "rrl/run/batch.h"

namespace rrl::run::internal {

/// How a unit ended.
enum class Ending : char { kFinished, kUnfinished, kBadInput, kDiverged, kMemory, kOther };

struct Outcome {
  Ending ending = Ending::kUnfinished;
  std::string text;  ///< the result (kFinished) or the error message
};

/// Runs batch.compute(index) and turns what it returns or throws into an Outcome.
Outcome compute_unit(const Batch& batch, int index, const std::atomic<bool>& cancel);

/// With RRL_RUN_STATS=1, one stderr line of what the root did in the batch (BatchStats).
void print_stats(const BatchResult& r, int ranks, int threads);

/// Rethrows a failed outcome of unit `id` as the kind it was thrown as.
[[noreturn]] void rethrow(const std::string& id, const Outcome& failure);

/// The threads of this process compute units from `take` until it gives -1, passing each outcome
/// to `deliver`; returns once all have ended.
void compute_threads(const Batch& batch, int threads, const std::atomic<bool>& cancel,
                     const std::function<int()>& take,
                     const std::function<void(int, Outcome)>& deliver);

class RootState {
 public:
  RootState(const Batch& batch, const BatchOptions& options);
  /// The next unit to compute, or -1 when none is left, the batch is decided or stopped.
  int take();
  /// Records unit `index`'s outcome: kept in the journal if finished; the decision checked.
  void deliver(int index, Outcome outcome, int rank);
  /// The first failed unit by index, or -1.
  int first_failure() const;
  const Outcome& failure(int index) const { return failures_[index]; }
  /// The batch's result (failures aside: see first_failure).
  BatchResult result();
  const std::atomic<bool>& cancel() const { return cancel_; }
  std::mutex& mutex() { return mutex_; }
  BatchStats stats;

 private:
  bool stop_requested() const { return options_.stop && options_.stop->load(); }
  const Batch& batch_;
  const BatchOptions& options_;
  std::mutex mutex_;
  std::vector<Result> results_;
  std::vector<Outcome> failures_;  // by index, kFinished where none
  int next_ = 0;                   // the lowest index that may not have been handed out
  std::vector<char> handed_out_;
  bool decided_ = false;
  std::atomic<bool> cancel_{false};
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rrl::run::internal
