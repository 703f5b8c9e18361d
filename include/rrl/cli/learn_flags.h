#pragma once
/// \file
/// The flags of a run that learns controllers (study/learning_run.h): --trials, --controllers,
/// --seed, --threads, --quiet; and of any study of units: --threads, --shard.

#include <CLI/CLI.hpp>
#include <string>

#include "rrl/cli/studies.h"
#include "rrl/study/learning_run.h"

namespace rrl::cli {

/// Adds --trials, --controllers, --seed, --threads and --quiet to `app`, with `flags`' values as
/// the defaults; `unit` is what the help calls one of them ("controller", "learner").
void add_learn_flags(CLI::App& app, study::LearningRun& flags,
                     const std::string& unit = "controller");

/// --threads: the threads of each process of the study (0: all cores).
CLI::Option* add_thread_flag(CLI::App& app, int& threads);

/// --shard K/N (one job of a job array computes every N-th unit; docs/CLUSTER.md#job-arrays).
CLI::Option* add_shard_flag(CLI::App& app, std::string& shard);

}  // namespace rrl::cli
