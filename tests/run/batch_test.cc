// Batches of work units in one process (rrl/run/batch.h): results by index for any thread
// count, the journal read before computing and kept as units finish, a decided batch cancelling
// the rest, failures rethrown with the unit's identity and kind, a stop. The same batches over
// MPI ranks: tests/cluster_batch_check.cc.

#include "rrl/run/batch.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "rrl/learn/trial.h"
#include "run/memory_journal.h"

namespace rrl::run {
namespace {

Batch squares(int n) {
  Batch b;
  for (int i = 0; i < n; ++i) b.ids.push_back(unit_id({"unit", std::to_string(i)}));
  b.compute = [](int i, const std::atomic<bool>&) -> Result {
    std::this_thread::sleep_for(std::chrono::microseconds(100 * ((i * 7) % 5)));  // uneven
    return std::to_string(i * i);
  };
  return b;
}

TEST(Batch, ResultsAreByIndexForAnyThreadCount) {
  for (int threads : {1, 2, 3, 8}) {
    BatchOptions o;
    o.threads = threads;
    const BatchResult r = run_batch(squares(17), o);
    ASSERT_EQ(r.results.size(), 17u);
    for (int i = 0; i < 17; ++i) EXPECT_EQ(*r.results[i], std::to_string(i * i)) << threads;
    EXPECT_FALSE(r.stopped);
    EXPECT_FALSE(r.decided);
  }
}

TEST(Batch, JournalIsReadBeforeComputingAndKeepsEachFinishedUnit) {
  testing::MemoryJournal memory;
  memory.kept = {{"unit-3", "earlier"}};
  const Journal j = memory.journal();
  auto& kept = memory.kept;
  std::atomic<int> computed{0};
  Batch b = squares(6);
  const auto compute = b.compute;
  b.compute = [&](int i, const std::atomic<bool>& c) {
    ++computed;
    return compute(i, c);
  };
  BatchOptions o;
  o.threads = 2;
  o.journal = &j;
  const BatchResult r = run_batch(b, o);
  EXPECT_EQ(computed.load(), 5);        // unit 3 came from the journal
  EXPECT_EQ(*r.results[3], "earlier");  // as kept, not recomputed
  EXPECT_EQ(r.stats.from_journal, 1);
  EXPECT_EQ(kept.size(), 6u);
  EXPECT_EQ(kept["unit-5"], "25");
  computed = 0;
  run_batch(b, o);  // everything kept: nothing computed
  EXPECT_EQ(computed.load(), 0);
}

TEST(Batch, DecidedBatchHandsOutNoMoreUnitsAndCancelsThoseRunning) {
  // Unit 0 decides the batch; the others wait for the cancel flag (or give up after 10 s).
  Batch b;
  for (int i = 0; i < 8; ++i) b.ids.push_back(unit_id({"u", std::to_string(i)}));
  std::atomic<int> started{0};
  b.compute = [&](int i, const std::atomic<bool>& cancel) -> Result {
    ++started;
    if (i == 0) return std::string("yes");
    for (int k = 0; k < 10000 && !cancel.load(); ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return cancel.load() ? Result() : Result("late");
  };
  b.decided = [](const std::vector<Result>& r) { return r[0].has_value(); };
  BatchOptions o;
  o.threads = 3;
  const BatchResult r = run_batch(b, o);
  EXPECT_TRUE(r.decided);
  EXPECT_FALSE(r.stopped);
  EXPECT_EQ(*r.results[0], "yes");
  for (int i = 1; i < 8; ++i) EXPECT_FALSE(r.results[i].has_value()) << i;
  EXPECT_LE(started.load(), 3);  // at most one unit per thread was ever handed out
}

TEST(Batch, TheFirstFailureByIndexIsRethrownWithItsIdentityAndKind) {
  Batch b = squares(5);
  b.compute = [](int i, const std::atomic<bool>&) -> Result {
    if (i == 3) throw std::invalid_argument("bad value");
    if (i == 4) throw rrl::DivergenceError("blew up");
    return std::to_string(i);
  };
  BatchOptions o;
  o.threads = 1;  // in order: 3 fails first, and the batch then stops handing out units
  try {
    run_batch(b, o);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unit unit-3: bad value");
  }
  b.compute = [](int i, const std::atomic<bool>&) -> Result {
    if (i == 1) throw rrl::DivergenceError("blew up");
    return std::to_string(i);
  };
  EXPECT_THROW(run_batch(b, o), rrl::DivergenceError);
}

TEST(Batch, AStopLeavesTheRestUnfinishedAndSaysSo) {
  std::atomic<bool> stop{false};
  Batch b = squares(6);
  b.compute = [&](int i, const std::atomic<bool>&) -> Result {
    if (i == 2) stop = true;  // the signal arrives while unit 2 runs: it does not finish
    return i >= 2 ? Result() : Result(std::to_string(i));
  };
  BatchOptions o;
  o.threads = 1;
  o.stop = &stop;
  const BatchResult r = run_batch(b, o);
  EXPECT_TRUE(r.stopped);
  EXPECT_TRUE(stop.load());
  EXPECT_EQ(*r.results[1], "1");
  for (int i = 2; i < 6; ++i) EXPECT_FALSE(r.results[i].has_value());
}

TEST(UnitId, JoinsPartsAndRefusesWhatIsNoFileName) {
  EXPECT_EQ(unit_id({"gamma", number_part(0.525), "seed", "3"}), "gamma-0.525-seed-3");
  EXPECT_EQ(unit_id({"mp=" + number_part(0.35)}), "mp=0.35");
  EXPECT_EQ(number_part(1e-5), "1e-05");
  EXPECT_EQ(number_part(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(number_part(0.1 + 0.2), "0.30000000000000004");  // exact: reads back the same
  EXPECT_THROW(unit_id({"a/b"}), std::invalid_argument);
  EXPECT_THROW(unit_id({""}), std::invalid_argument);
  EXPECT_THROW(unit_id({"a b"}), std::invalid_argument);
}

}  // namespace
}  // namespace rrl::run
