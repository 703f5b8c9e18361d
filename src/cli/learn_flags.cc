// The learning run's flags (rrl/cli/learn_flags.h).

#include "rrl/cli/learn_flags.h"

#include <algorithm>
#include <thread>

#include "rrl/cli/stop.h"
#include "rrl/cli/validators.h"

namespace rrl::cli {

void add_learn_flags(CLI::App& app, LearnFlags& flags, const std::string& unit) {
  app.add_option("--trials", flags.trials, "learning trials per " + unit)
      ->check(positive_int())
      ->capture_default_str();
  app.add_option("--controllers", flags.controllers,
                 "independent " + unit + "s (seeds S, S+1, ...)")
      ->check(whole_in(1, kMaxControllers))
      ->capture_default_str();
  app.add_option("--seed", flags.seed, "seed S of the first " + unit + " (0 to 2^64 - 1)")
      ->check(seed())
      ->capture_default_str();
  add_thread_flag(app, flags.threads);
  app.add_flag("--quiet", flags.quiet, "no progress lines");
}

CLI::Option* add_thread_flag(CLI::App& app, int& threads) {
  return app
      .add_option("--threads", threads,
                  "threads of each process (0: all cores; at most 1024; under MPI: the cores "
                  "of a rank)")
      ->check(whole_in(0, kMaxThreads))
      ->capture_default_str();
}

int thread_count(int threads) {
  return threads > 0 ? threads
                     : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

learn::LearnOptions learn_options(const LearnFlags& flags, Progress& progress) {
  learn::LearnOptions learn;
  learn.trials = flags.trials;
  learn.controllers = flags.controllers;
  learn.seed = flags.seed;
  learn.threads = thread_count(flags.threads);
  learn.on_trial = [&progress](int, int) { progress.tick(); };
  learn.stop = &stop_requested();
  return learn;
}

}  // namespace rrl::cli
