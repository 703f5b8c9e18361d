// Progress lines (rrl/study/progress.h).

#include "rrl/study/progress.h"

#include <cstdio>

namespace rrl::study {

Progress::Progress(std::string name, long total, bool quiet, std::string what)
    : name_(std::move(name)),
      what_(std::move(what)),
      total_(total),
      quiet_(quiet),
      start_(Clock::now()),
      last_(start_) {}

void Progress::tick() {
  const long done = ++done_;
  if (quiet_) return;
  const auto now = Clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  if (done != total_ && now - last_ < std::chrono::seconds(2)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double left = done > 0 ? elapsed * (total_ - done) / done : 0.0;
  std::fprintf(stderr, "%s: %ld/%ld %s, %.0f s elapsed, ~%.0f s left\n", name_.c_str(), done,
               total_, what_.c_str(), elapsed, left);
}

}  // namespace rrl::study
