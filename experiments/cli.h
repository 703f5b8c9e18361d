#pragma once
// What every experiment program shares (docs/RELIABILITY.md): one-line errors and the exit
// codes, the number rule for flags, flags refused by a mode that does not use them, stop
// handling, and checked writes to standard output.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "rrl/io/text.h"
#include "rrl/learn/learner.h"

namespace rrl::cli {

inline constexpr int kEnvironmentFailure = 1;  ///< a write failed, memory ran out
inline constexpr int kBadInput = 2;            ///< refused before the work
inline constexpr int kDiverged = 3;            ///< linear_hinf: a learner diverged
inline constexpr int kInterrupted = 130;       ///< SIGINT or SIGTERM: what finished is kept
/// The most threads a program starts (--threads).
inline constexpr int kMaxThreads = 1024;
/// The most tests one search may run (--max-evaluations, --global-evaluations): each is a
/// greedy trial, and each is kept in the result.
inline constexpr int kMaxEvaluations = 1'000'000;
/// The most controllers one run may learn (each is a file; all are held in memory, within the
/// memory check of io/memory.h).
inline constexpr int kMaxControllers = 100'000;

/// Set by the first SIGINT or SIGTERM once install_stop_handlers() ran: long runs poll it
/// between trials, stop, keep what they finished and say so. A second signal ends the process
/// at once (the handler is reset after the first).
inline std::atomic<bool>& stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}
inline void install_stop_handlers() {
  static_assert(std::atomic<bool>::is_always_lock_free,
                "the signal handler needs a lock-free flag");
  stop_requested();  // constructed before any signal can arrive
  struct sigaction action {};
  action.sa_handler = [](int) { stop_requested().store(true); };
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

/// Writes `text` to standard output and flushes it; std::runtime_error if it did not all arrive
/// (a full disk, /dev/full): a result that is lost is an error, not exit 0.
inline void print_result(const std::string& text) {
  errno = 0;
  const bool ok = std::fwrite(text.data(), 1, text.size(), stdout) == text.size() &&
                  std::fflush(stdout) == 0;
  if (!ok)
    throw std::runtime_error(std::string("cannot write standard output: ") +
                             (errno ? std::strerror(errno) : "write failed"));
}

inline void print_error(const std::string& program, const std::string& what) {
  std::fprintf(stderr, "%s: error: %s\n", program.c_str(), io::one_line(what).c_str());
}

/// Parses the command line and runs `body`, turning exceptions into one-line errors with the
/// exit codes above.
inline int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  const std::string name = app.get_name();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    print_error(name, e.what());
    return kBadInput;
  }
  int code = 0;
  try {
    code = body();
    print_result("");  // anything still buffered must arrive too
  } catch (const std::invalid_argument& e) {
    print_error(name, e.what());
    return kBadInput;
  } catch (const DivergenceError& e) {
    print_error(name, e.what());
    return kDiverged;
  } catch (const std::bad_alloc&) {
    print_error(name, "out of memory");
    return kEnvironmentFailure;
  } catch (const std::exception& e) {
    print_error(name, e.what());
    return kEnvironmentFailure;
  }
  return code;
}

/// A CLI11 validator for numbers of the rule in io/text.h in [lo, hi] (lo excluded when
/// `lo_open`); the message shows the bounds with %g.
inline CLI::Validator number_in(double lo, double hi, bool lo_open = false) {
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        double v = 0.0;
        std::string why;
        if (!io::read_number(s, &v, &why)) return why;
        const bool below = lo_open ? !(v > lo) : !(v >= lo);
        if (below || !(v <= hi))
          return io::quoted(s) + " is out of range: must be " + (lo_open ? "> " : ">= ") +
                 io::shown_number(lo) + " and <= " + io::shown_number(hi);
        return {};
      },
      "NUMBER");
}
/// Any finite number.
inline CLI::Validator finite_number() { return number_in(-1.7e308, 1.7e308); }
/// A finite number > 0.
inline CLI::Validator positive_number() { return number_in(0.0, 1.7e308, true); }

/// A CLI11 validator for whole numbers in [lo, hi].
inline CLI::Validator whole_in(std::uint64_t lo, std::uint64_t hi) {
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        std::uint64_t v = 0;
        std::string why;
        if (!io::read_whole(s, &v, &why)) return why;
        if (v < lo || v > hi)
          return io::quoted(s) + " is out of range: must be " + std::to_string(lo) + " to " +
                 std::to_string(hi);
        return {};
      },
      "INTEGER");
}
inline CLI::Validator positive_int() { return whole_in(1, 2147483647); }
inline CLI::Validator nonnegative_int() { return whole_in(0, 2147483647); }
/// A seed: 0 to 2^64 - 1.
inline CLI::Validator seed() { return whole_in(0, UINT64_MAX); }

/// Throws std::invalid_argument unless seeds seed, ..., seed + count - 1 are all 64-bit.
inline void check_seed_range(std::uint64_t seed, int count) {
  if (count > 0 && seed > UINT64_MAX - static_cast<std::uint64_t>(count - 1))
    throw std::invalid_argument("--seed " + std::to_string(seed) + ": the seeds of " +
                                std::to_string(count) + " runs (S, S+1, ...) pass 2^64 - 1");
}

/// The command line as given, for the records of io/output.h.
inline std::vector<std::string> arguments(int argc, char** argv) {
  return std::vector<std::string>(argv, argv + argc);
}

/// A CLI11 validator for non-empty strings (paths).
inline CLI::Validator non_empty() {
  return CLI::Validator(
      [](std::string& s) -> std::string { return s.empty() ? "must not be empty" : ""; },
      "NONEMPTY");
}

/// Throws std::invalid_argument for the first flag given on the command line that is not in
/// `used`: a mode refuses every flag it does not read, instead of ignoring it.
inline void refuse_unused(const CLI::App& app, const std::string& mode,
                          const std::vector<std::string>& used) {
  for (const CLI::Option* option : app.get_options()) {
    if (option->count() == 0) continue;
    const std::string flag = option->get_name();
    if (flag == "--help" || std::find(used.begin(), used.end(), flag) != used.end()) continue;
    throw std::invalid_argument(flag + " is not used by " + mode);
  }
}

}  // namespace rrl::cli
