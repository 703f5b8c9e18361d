#pragma once
/// \file
/// The flags of a run that learns controllers (the swing-up programs, the searches that learn,
/// a user's own program): how many, how long, from which seed, on how many threads, and
/// whether progress is shown; and the library's LearnOptions made from them.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "rrl/cli/progress.h"
#include "rrl/learn/controllers.h"

namespace rrl::cli {

struct LearnFlags {
  int trials = 1000;       ///< --trials: learning trials per controller
  int controllers = 10;    ///< --controllers: independent controllers, seeds S, S+1, ...
  std::uint64_t seed = 1;  ///< --seed S
  int threads = 0;         ///< --threads: 0 for all cores
  bool quiet = false;      ///< --quiet: no progress lines
};

/// Adds --trials, --controllers, --seed, --threads and --quiet to `app`, with `flags`' values as
/// the defaults; `unit` is what the help calls one of them ("controller", "learner").
void add_learn_flags(CLI::App& app, LearnFlags& flags, const std::string& unit = "controller");

/// --threads: the threads of each process of the study (0: all cores).
CLI::Option* add_thread_flag(CLI::App& app, int& threads);

/// The threads a run uses for --threads `threads`: all cores for 0.
int thread_count(int threads);

/// The LearnOptions of `flags`: its threads resolved, `progress` ticked after every trial, and
/// the stop flag of rrl/cli/stop.h.
learn::LearnOptions learn_options(const LearnFlags& flags, Progress& progress);

}  // namespace rrl::cli
