// Batches of work units over threads and processes (rrl/run/batch.h).

#include "rrl/run/batch.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <stdexcept>

#include "batch_state.h"
#include "rrl/divergence.h"
#include "rrl/io/text.h"
#include "rrl/parallel.h"
#include "rrl/run/cluster.h"

namespace rrl::run {

namespace internal {

// The coordinator and the other ranks' side of a batch over MPI (mpi_batch.cc; absent without
// MPI, where the cluster has one process and these are never called).
BatchResult run_batch_over_ranks(const Batch& batch, const BatchOptions& options);
#ifndef RRL_WITH_MPI
BatchResult run_batch_over_ranks(const Batch&, const BatchOptions&) {
  throw std::logic_error("a batch over several processes in an rrl built without MPI");
}
#endif

Outcome compute_unit(const Batch& batch, int index, const std::atomic<bool>& cancel) {
  try {
    Result r = batch.compute(index, cancel);
    return r ? Outcome{Ending::kFinished, std::move(*r)} : Outcome{};
  } catch (const std::invalid_argument& e) {
    return {Ending::kBadInput, e.what()};
  } catch (const rrl::DivergenceError& e) {
    return {Ending::kDiverged, e.what()};
  } catch (const std::bad_alloc&) {
    return {Ending::kMemory, "out of memory"};
  } catch (const std::exception& e) {
    return {Ending::kOther, e.what()};
  } catch (...) {
    return {Ending::kOther, "unknown exception"};
  }
}

void print_stats(const BatchResult& r, int ranks, int threads) {
  const char* wanted = std::getenv("RRL_RUN_STATS");
  if (!wanted || std::string(wanted) != "1") return;
  std::string per;
  for (int n : r.stats.units_by_rank) per += (per.empty() ? "" : ",") + std::to_string(n);
  std::fprintf(stderr,
               "rrl run: %zu units over %d ranks x %d threads in %.3f s; root waited %.3f s, "
               "handled messages %.3f s, its threads idle at the end %.3f s; units by rank %s; "
               "%d from the journal\n",
               r.results.size(), ranks, threads, r.stats.total_seconds, r.stats.wait_seconds,
               r.stats.handle_seconds, r.stats.idle_seconds, per.c_str(), r.stats.from_journal);
}

void rethrow(const std::string& id, const Outcome& failure) {
  const std::string what = "unit " + id + ": " + failure.text;
  switch (failure.ending) {
    case Ending::kBadInput:
      throw std::invalid_argument(what);
    case Ending::kDiverged:
      throw rrl::DivergenceError(what);
    case Ending::kMemory:
      throw std::bad_alloc();
    default:
      throw std::runtime_error(what);
  }
}

void compute_threads(const Batch& batch, int threads, const std::atomic<bool>& cancel,
                     const std::function<int()>& take,
                     const std::function<void(int, Outcome)>& deliver) {
  // One worker per thread, each taking units until none is left (compute_unit throws nothing).
  rrl::parallel_for(threads, threads, [&](int) {
    for (int i = take(); i >= 0; i = take()) deliver(i, compute_unit(batch, i, cancel));
  });
}

RootState::RootState(const Batch& batch, const BatchOptions& options)
    : batch_(batch),
      options_(options),
      results_(batch.ids.size()),
      failures_(batch.ids.size(), Outcome{Ending::kFinished, ""}),
      handed_out_(batch.ids.size(), 0),
      start_(std::chrono::steady_clock::now()) {
  stats.units_by_rank.assign(cluster().size, 0);
  if (!options.journal) return;
  for (size_t i = 0; i < batch.ids.size(); ++i)
    if ((results_[i] = options.journal->read(batch.ids[i]))) {
      handed_out_[i] = 1;  // kept by an earlier run: not computed again
      ++stats.from_journal;
    }
  if (batch.decided && batch.decided(results_)) decided_ = true, cancel_ = true;
}

int RootState::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (decided_ || stop_requested()) return -1;
  while (next_ < static_cast<int>(handed_out_.size()) &&
         (handed_out_[next_] || !options_.shard.holds(next_)))
    ++next_;
  if (next_ == static_cast<int>(handed_out_.size())) return -1;
  handed_out_[next_] = 1;
  return next_++;
}

void RootState::deliver(int index, Outcome outcome, int rank) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats.units_by_rank[rank];
  if (outcome.ending == Ending::kUnfinished) return;
  if (outcome.ending != Ending::kFinished) {
    failures_[index] = std::move(outcome);
    cancel_ = true;  // the batch fails: the others need not finish
    decided_ = true;
    return;
  }
  if (decided_) return;  // finished after the decision: neither used nor kept
  if (options_.journal) options_.journal->keep(batch_.ids[index], outcome.text);
  results_[index] = std::move(outcome.text);
  if (rank != 0 && options_.on_remote_result) options_.on_remote_result(index);
  if (batch_.decided && batch_.decided(results_)) decided_ = true, cancel_ = true;
}

int RootState::first_failure() const {
  for (size_t i = 0; i < failures_.size(); ++i)
    if (failures_[i].ending != Ending::kFinished) return static_cast<int>(i);
  return -1;
}

BatchResult RootState::result() {
  BatchResult r;
  r.decided = decided_;
  bool missing = false;
  for (size_t i = 0; i < results_.size(); ++i)
    missing = missing || (!results_[i] && options_.shard.holds(static_cast<int>(i)));
  r.partial = !options_.shard.whole();
  r.stopped = !decided_ && (missing || stop_requested());
  r.results = std::move(results_);
  stats.total_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  r.stats = stats;
  return r;
}

}  // namespace internal

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  std::uint64_t k = 0, n = 0;
  std::string why;
  if (slash == std::string::npos || !io::read_whole(text.substr(0, slash), &k, &why, 1 << 20) ||
      !io::read_whole(text.substr(slash + 1), &n, &why, 1 << 20) || n < 1 || k >= n)
    throw std::invalid_argument("--shard expects K/N with 0 <= K < N, got " + io::quoted(text));
  return {static_cast<int>(k), static_cast<int>(n)};
}

std::string number_part(double v) { return io::exact_number(v); }

std::string unit_id(const std::vector<std::string>& parts) {
  std::string id;
  for (const std::string& part : parts) {
    if (part.empty()) throw std::invalid_argument("a unit identity has an empty part");
    for (char c : part)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' ||
            c == '=' || c == '-'))
        throw std::invalid_argument("a unit identity's part \"" + part +
                                    "\" holds a character other than letters, digits, . _ + = -");
    id += (id.empty() ? "" : "-") + part;
  }
  return id;
}

BatchResult run_batch(const Batch& batch, const BatchOptions& options) {
  if (cluster().size > 1) return internal::run_batch_over_ranks(batch, options);
  internal::RootState state(batch, options);
  const int threads = std::clamp(options.threads, 1, std::max<int>(1, batch.ids.size()));
  internal::compute_threads(
      batch, threads, state.cancel(), [&] { return state.take(); },
      [&](int i, internal::Outcome o) { state.deliver(i, std::move(o), 0); });
  if (const int f = state.first_failure(); f >= 0)
    internal::rethrow(batch.ids[f], state.failure(f));
  BatchResult r = state.result();
  if (options.stop) options.stop->store(r.stopped || options.stop->load());
  internal::print_stats(r, 1, std::max(1, options.threads));
  return r;
}

}  // namespace rrl::run
