#pragma once
/// \file
/// A program's frame (docs/RELIABILITY.md): one-line errors on stderr (the exit codes and the
/// checked write of a result are the study layer's: study/ending.h), and run(), which parses the
/// command line and turns what the work throws into one error line and its exit code.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "rrl/cli/studies.h"
#include "rrl/study/ending.h"

namespace rrl::cli {

/// "PROGRAM: error: WHAT" on stderr, WHAT on one line (control characters escaped).
void print_error(const std::string& program, const std::string& what);

/// The command line as given (argv[0] first), for the records of io/output.h.
std::vector<std::string> arguments(int argc, char** argv);

/// Parses `argv` (argv[0] first) into `app` and runs `body`: --help and --version (the line of
/// rrl::version_line, added unless the app has its own) exit 0; a parse error or
/// std::invalid_argument is bad input (2), a DivergenceError 3, anything else (std::bad_alloc,
/// a failed write) 1; each as one line "NAME: error: ..." (a subcommand's errors name it too).
/// Returns body's exit code when it returns. Memory running out anywhere, parsing included, is
/// "NAME: error: out of memory (...)" and exit 1, never a signal: a std::bad_alloc that no
/// handler can take (one thrown by a destructor while another unwinds) ends the program there
/// with that line. Under an MPI launcher only rank 0 prints (run::mute_other_ranks).
int run(CLI::App& app, const std::vector<std::string>& argv, const std::function<int()>& body);

/// The programs' handling of memory running out (run() installs it): a new-handler that frees a
/// reserve so that unwinding can still allocate, and a terminate handler that turns a
/// std::bad_alloc no handler can take into "NAME: error: out of memory (...)" and exit 1. For a
/// program's process only, never a library's host (the Python module does not install it); the
/// programs of experiments/ also install it before main (experiments/memory_guard.cc), so that
/// memory running out while main builds its command line is covered too.
void guard_memory(const char* name) noexcept;
int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

}  // namespace rrl::cli
