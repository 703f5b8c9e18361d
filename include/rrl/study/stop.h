#pragma once
/// \file
/// Stopping a long run (docs/RELIABILITY.md#stopping): the first SIGINT or SIGTERM sets a flag
/// that the runs poll between trials or tests; they stop, keep what finished and say so. A
/// second signal ends the process at once.

#include <atomic>

namespace rrl::study {

/// Set by the first SIGINT or SIGTERM once install_stop_handlers() ran.
std::atomic<bool>& stop_requested();

/// Installs the handlers (reset after the first signal, so that a second one ends the process).
void install_stop_handlers();

}  // namespace rrl::study
