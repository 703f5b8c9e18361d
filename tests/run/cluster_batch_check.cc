// Batches over the ranks of an MPI job (rrl/run/batch.h), run by tests/cluster_test.sh under
// mpirun with 1, 2 and 3 ranks (and without mpirun): every rank checks what it gets, and the
// program exits 1 naming the first check that failed. Checked: results by index on every rank
// (everywhere) or on the root only; the journal read and kept on the root; a decided batch; a
// unit that fails on whichever rank runs it, rethrown on every rank with its identity and kind;
// more ranks than units.

#include <atomic>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>

#include "rrl/run/batch.h"
#include "rrl/run/cluster.h"
#include "run/memory_journal.h"

namespace {

using namespace rrl::run;

int failures = 0;

void check(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "cluster_batch_check: rank %d: %s\n", cluster().rank, what);
  ++failures;
}

Batch squares(int n) {
  Batch b;
  for (int i = 0; i < n; ++i) b.ids.push_back(unit_id({"u", std::to_string(i)}));
  b.compute = [](int i, const std::atomic<bool>&) -> Result {
    std::this_thread::sleep_for(std::chrono::milliseconds((i * 7) % 5));  // uneven costs
    return std::to_string(i * i);
  };
  return b;
}

bool all_squares(const BatchResult& r, int n) {
  if (static_cast<int>(r.results.size()) != n) return false;
  for (int i = 0; i < n; ++i)
    if (!r.results[i] || *r.results[i] != std::to_string(i * i)) return false;
  return true;
}

void results_everywhere_and_on_the_root() {
  BatchOptions o;
  o.threads = 2;
  check(all_squares(run_batch(squares(23), o), 23), "everywhere: results by index");
  o.everywhere = false;
  const BatchResult r = run_batch(squares(23), o);
  check(is_root() ? all_squares(r, 23) : r.results.empty(), "root only: results on the root");
  check(all_squares(run_batch(squares(1), o), 1) || !is_root(), "more ranks than units");
}

void journal_on_the_root() {
  rrl::testing::MemoryJournal memory;
  const Journal j = memory.journal();
  const auto& kept = memory.kept;
  BatchOptions o;
  o.journal = is_root() ? &j : nullptr;
  run_batch(squares(9), o);
  check(!is_root() || kept.size() == 9, "journal: every unit kept on the root");
  const BatchResult again = run_batch(squares(9), o);
  check(all_squares(again, 9), "journal: results of a resumed batch");
  check(!is_root() || again.stats.from_journal == 9, "journal: nothing computed again");
}

void decided_batch() {
  Batch b = squares(12);
  b.decided = [](const std::vector<Result>& r) { return r[0] && r[1]; };
  const BatchResult r = run_batch(b, BatchOptions{});
  check(r.decided && *r.results[0] == "0" && *r.results[1] == "1", "decided batch");
}

void failing_unit() {
  Batch b = squares(8);
  b.compute = [](int i, const std::atomic<bool>&) -> Result {
    if (i == 5) throw std::invalid_argument("bad value");
    return std::to_string(i);
  };
  try {
    run_batch(b, BatchOptions{});
    check(false, "failing unit: no exception");
  } catch (const std::invalid_argument& e) {
    check(std::string(e.what()) == "unit u-5: bad value", "failing unit: message");
  }
}

}  // namespace

int main() {
  try {
    results_everywhere_and_on_the_root();
    journal_on_the_root();
    decided_batch();
    failing_unit();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cluster_batch_check: rank %d: %s\n", cluster().rank, e.what());
    return 1;
  }
  if (is_root())
    std::printf("cluster_batch_check: %d ranks, %s\n", cluster().size,
                failures ? "FAILED" : "all checks passed");
  return finish(failures ? 1 : 0);
}
