#pragma once
/// \file
/// A program's frame (docs/RELIABILITY.md): the exit codes, one-line errors on stderr, checked
/// writes to standard output, and run(), which parses the command line and turns what the work
/// throws into one error line and its exit code.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace rrl::cli {

inline constexpr int kEnvironmentFailure = 1;  ///< a write failed, memory ran out
inline constexpr int kBadInput = 2;            ///< refused before the work
inline constexpr int kDiverged = 3;            ///< a learner diverged (DivergenceError)
inline constexpr int kInterrupted = 130;       ///< SIGINT or SIGTERM: what finished is kept

/// Writes `text` to standard output and flushes it; std::runtime_error if it did not all arrive
/// (a full disk, /dev/full): a result that is lost is an error, not exit 0.
void print_result(const std::string& text);

/// "PROGRAM: error: WHAT" on stderr, WHAT on one line (control characters escaped).
void print_error(const std::string& program, const std::string& what);

/// The command line as given (argv[0] first), for the records of io/output.h.
std::vector<std::string> arguments(int argc, char** argv);

/// Parses `argv` (argv[0] first) into `app` and runs `body`: --help and --version (the line of
/// rrl::version_line, added unless the app has its own) exit 0; a parse error or
/// std::invalid_argument is bad input (2), a DivergenceError 3, anything else (std::bad_alloc,
/// a failed write) 1; each as one line "NAME: error: ..." (a subcommand's errors name it too).
/// Returns body's exit code when it returns.
int run(CLI::App& app, const std::vector<std::string>& argv, const std::function<int()>& body);
int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

}  // namespace rrl::cli
