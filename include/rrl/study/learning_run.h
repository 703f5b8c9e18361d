#pragma once
/// \file
/// The size of a run that learns controllers (the swing-up programs, the searches that learn,
/// a user's own program): how many, how long, from which seed, on how many threads, and
/// whether progress is shown; and the library's LearnOptions made from it.

#include <cstdint>

#include "rrl/learn/controllers.h"
#include "rrl/study/progress.h"

namespace rrl::study {

struct LearningRun {
  int trials = 1000;       ///< --trials: learning trials per controller
  int controllers = 10;    ///< --controllers: independent controllers, seeds S, S+1, ...
  std::uint64_t seed = 1;  ///< --seed S
  int threads = 0;         ///< --threads: 0 for all cores
  bool quiet = false;      ///< --quiet: no progress lines
};

/// The threads a run uses for --threads `threads`: all cores for 0.
int thread_count(int threads);

/// The LearnOptions of `run`: its threads resolved, `progress` ticked after every trial, and
/// the stop flag of study/stop.h.
learn::LearnOptions learn_options(const LearningRun& run, Progress& progress);

/// Throws std::invalid_argument unless seeds seed, ..., seed + count - 1 are all 64-bit.
void check_seed_range(std::uint64_t seed, int count);

}  // namespace rrl::study
