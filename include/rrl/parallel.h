#pragma once
/// \file
/// Independent jobs over threads, with results that do not depend on the thread count. Below the
/// learners (learn/) and the work units (run/), which both run jobs over threads.

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <system_error>
#include <thread>
#include <vector>

namespace rrl {

/// Runs `count` jobs over `threads` threads (fewer if the system cannot start that many); job i
/// gets index i. Exceptions are rethrown (the first one by index) after all threads finish.
inline void parallel_for(int count, int threads, const std::function<void(int)>& job) {
  threads = std::max(1, std::min(threads, count));
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(count);
  auto worker = [&] {
    for (int i = next++; i < count; i = next++) {
      try {
        job(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // the system has no more threads to give: the jobs run on those there are
    }
  }
  worker();
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace rrl
