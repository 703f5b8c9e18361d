// The stop flag and its signal handlers (rrl/study/stop.h).

#include "rrl/study/stop.h"

#include <csignal>

namespace rrl::study {

std::atomic<bool>& stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}

void install_stop_handlers() {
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

}  // namespace rrl::study
