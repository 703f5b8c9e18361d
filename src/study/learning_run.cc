// The size of a learning run (rrl/study/learning_run.h).

#include "rrl/study/learning_run.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <thread>

#include "rrl/study/stop.h"

namespace rrl::study {

int thread_count(int threads) {
  return threads > 0 ? threads
                     : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

learn::LearnOptions learn_options(const LearningRun& run, Progress& progress) {
  learn::LearnOptions learn;
  learn.trials = run.trials;
  learn.controllers = run.controllers;
  learn.seed = run.seed;
  learn.threads = thread_count(run.threads);
  learn.on_trial = [&progress](int, int) { progress.tick(); };
  learn.stop = &stop_requested();
  return learn;
}

void check_seed_range(std::uint64_t seed, int count) {
  if (count > 0 && seed > UINT64_MAX - static_cast<std::uint64_t>(count - 1))
    throw std::invalid_argument("--seed " + std::to_string(seed) + ": the seeds of " +
                                std::to_string(count) + " runs (S, S+1, ...) pass 2^64 - 1");
}

}  // namespace rrl::study
