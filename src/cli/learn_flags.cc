// The learning run's flags (rrl/cli/learn_flags.h).

#include "rrl/cli/learn_flags.h"

#include "rrl/cli/validators.h"

namespace rrl::cli {

void add_learn_flags(CLI::App& app, study::LearningRun& flags, const std::string& unit) {
  app.add_option("--trials", flags.trials, "learning trials per " + unit)
      ->check(positive_int())
      ->capture_default_str();
  app.add_option("--controllers", flags.controllers,
                 "independent " + unit + "s (seeds S, S+1, ...)")
      ->check(whole_in(study::limits::kControllers))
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
      ->check(whole_in(study::limits::kThreads))
      ->capture_default_str();
}

CLI::Option* add_shard_flag(CLI::App& app, std::string& shard) {
  return app.add_option("--shard", shard,
                        "compute only the units K, K + N, ... of the study (K/N: one job of a job "
                        "array); the outputs come from merging the shards' units "
                        "(scripts/merge_units.py) and --resume");
}

}  // namespace rrl::cli
