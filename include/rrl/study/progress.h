#pragma once
/// \file
/// Progress of a long run on stderr: "NAME: done/total trials, E s elapsed, ~L s left" (or what
/// else it counts), at most every two seconds and at the end (analysis/ reads these lines).

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace rrl::study {

class Progress {
 public:
  /// `total` trials (or `what`) to come; `quiet`: count, print nothing.
  Progress(std::string name, long total, bool quiet, std::string what = "trials");
  /// One done (from any thread).
  void tick();

 private:
  using Clock = std::chrono::steady_clock;
  std::string name_, what_;
  long total_;
  bool quiet_;
  std::atomic<long> done_{0};
  Clock::time_point start_, last_;
  std::mutex mutex_;
};

}  // namespace rrl::study
