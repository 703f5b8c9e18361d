#pragma once
// What every experiment program shares: one-line errors with exit code 2 for bad input, 3 for a
// learning run that diverged, 1 for anything else; nothing is written before the work is done.

#include <CLI/CLI.hpp>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>

#include "rrl/learn/learner.h"

namespace rrl::cli {

inline constexpr int kBadInput = 2;
inline constexpr int kDiverged = 3;
inline constexpr int kInterrupted = 130;
/// The most controllers one run may learn (each is a file; all are held in memory).
inline constexpr int kMaxControllers = 100'000;

/// Set by SIGINT and SIGTERM once install_stop_handlers() ran: long runs poll it between trials,
/// stop, keep what they finished and say so.
inline std::atomic<bool>& stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}
inline void install_stop_handlers() {
  static_assert(std::atomic<bool>::is_always_lock_free,
                "the signal handler needs a lock-free flag");
  stop_requested();  // constructed before any signal can arrive
  auto handler = [](int) { stop_requested().store(true); };
  std::signal(SIGINT, handler);
  std::signal(SIGTERM, handler);
}

/// Parses the command line and runs `body`, turning exceptions into one-line errors.
inline int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  const std::string name = app.get_name();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s\n", name.c_str(), e.what());
    return kBadInput;
  }
  try {
    return body();
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: error: %s\n", name.c_str(), e.what());
    return kBadInput;
  } catch (const DivergenceError& e) {
    std::fprintf(stderr, "%s: error: %s\n", name.c_str(), e.what());
    return kDiverged;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", name.c_str(), e.what());
    return 1;
  }
}

/// A CLI11 validator for finite numbers (NaN and ±inf rejected).
inline CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        try {
          size_t used = 0;
          const double v = std::stod(s, &used);
          if (used != s.size() || !std::isfinite(v)) return "must be a finite number";
        } catch (...) {
          return "must be a finite number";
        }
        return {};
      },
      "FINITE");
}

/// A CLI11 validator for non-empty strings (paths).
inline CLI::Validator non_empty() {
  return CLI::Validator(
      [](std::string& s) -> std::string { return s.empty() ? "must not be empty" : ""; },
      "NONEMPTY");
}

/// A CLI11 validator for finite numbers > 0.
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        try {
          size_t used = 0;
          const double v = std::stod(s, &used);
          if (used != s.size() || !std::isfinite(v) || !(v > 0))
            return "must be a finite number > 0";
        } catch (...) {
          return "must be a finite number > 0";
        }
        return {};
      },
      "POSITIVE");
}

}  // namespace rrl::cli
