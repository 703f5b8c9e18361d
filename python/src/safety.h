#pragma once
// What makes a long call from Python as safe as the programs (docs/PYTHON.md#safety):
//   - CallGuard: learn() runs without the GIL, so without a guard another Python thread could
//     call the same learner meanwhile (a second learn(), a query reading torn weights, a copy):
//     every call on a learner asks its guard first and is refused with a RuntimeError naming
//     the object and the call while learn() runs on it;
//   - interruptible(): a long call runs without the GIL and stops on Ctrl-C, with
//     KeyboardInterrupt, at the next point where its work polls the stop flag (between trials,
//     tests or probes, as the programs stop);
//   - std::bad_alloc that still escapes a call is one line, "out of memory" (the programs' word),
//     as MemoryError.

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <utility>

namespace rrl::python {

namespace py = pybind11;

/// Who may call a learner now. Idle: anyone. While learn() (a long mutating call, which holds
/// the guard) runs: nobody from another thread; from the learning thread itself, i.e. from
/// learn()'s progress callback between two trials, only queries. All checks happen with the
/// GIL held; the mutex makes the guard correct without it too.
class CallGuard {
 public:
  CallGuard() = default;
  // A copy (copy(), load_controller) is a learner of its own: idle.
  CallGuard(const CallGuard&) {}
  CallGuard& operator=(const CallGuard&) { return *this; }

  /// Throws std::runtime_error("<object>.<call>: refused: ...") unless `call` may run now;
  /// `mutating` calls change the learner (learn, the step API, initial_state, environment =).
  void check(const std::string& object, const char* call, bool mutating) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!busy_) return;
    const std::string name = object + "." + call + ": refused: ";
    if (owner_ != std::this_thread::get_id())
      throw std::runtime_error(name +
                               "learn() is running on this learner in another thread (one "
                               "call at a time per learner: wait for it, or give each thread a "
                               "copy())");
    if (mutating)
      throw std::runtime_error(name +
                               "called from the progress callback of learn() (which may "
                               "query the learner between trials, not change it)");
  }

  /// Holds the guard for a long mutating call on this thread (after check()).
  class Hold {
   public:
    Hold(CallGuard& guard, const std::string& object, const char* call) : guard_(guard) {
      std::lock_guard<std::mutex> lock(guard_.mutex_);
      if (guard_.busy_)  // check() ran with the GIL held; this holds without it too
        throw std::runtime_error(object + "." + call + ": refused: the learner is busy");
      guard_.busy_ = true;
      guard_.owner_ = std::this_thread::get_id();
    }
    ~Hold() {
      std::lock_guard<std::mutex> lock(guard_.mutex_);
      guard_.busy_ = false;
    }
    Hold(const Hold&) = delete;
    Hold& operator=(const Hold&) = delete;

   private:
    CallGuard& guard_;
  };

 private:
  mutable std::mutex mutex_;
  bool busy_ = false;
  std::thread::id owner_;
};

/// Thrown by a work's own hook (a greedy trial's observer) to end it at once on a stop; the
/// KeyboardInterrupt is raised instead.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

/// Whether this thread is Python's main thread, the only one whose PyErr_CheckSignals runs the
/// signal handlers (Python delivers SIGINT there). GIL held.
inline bool on_main_thread() {
  const py::object main = py::module_::import("threading").attr("main_thread")();
  return PyThread_get_thread_ident() == main.attr("ident").cast<unsigned long>();
}

/// How often a call waiting for its work looks for Ctrl-C.
inline constexpr std::chrono::milliseconds kSignalPoll{50};

/// Runs work() without the GIL and returns what it returns (its exceptions rethrown here).
/// `work` polls `stop` between its units (trials, tests, probes). Called on the main thread,
/// the work runs on a thread of its own while this one looks for signals every kSignalPoll:
/// when a handler raises (Ctrl-C: KeyboardInterrupt), `stop` is set, the work ends at its next
/// poll, and that exception is raised. On another thread (where Python handles no signals), or
/// when no thread can be started, the work runs here. Either way the work computes the same.
template <class F>
auto interruptible(std::atomic<bool>& stop, F&& work) -> decltype(work()) {
  using Result = decltype(work());
  if (!on_main_thread()) {
    py::gil_scoped_release release;
    return work();
  }
  std::optional<Result> result;
  std::exception_ptr failure;
  std::optional<py::error_already_set> signal;  // the handler's exception
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  {
    py::gil_scoped_release release;
    std::thread worker;
    try {
      worker = std::thread([&] {
        try {
          result.emplace(work());
        } catch (...) {
          failure = std::current_exception();
        }
        std::lock_guard<std::mutex> lock(mutex);
        done = true;
        finished.notify_one();
      });
    } catch (const std::system_error&) {  // no thread to be had: uninterruptible, as before
      return work();
    }
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished.wait_for(lock, kSignalPoll, [&] { return done; })) {
      if (signal) continue;  // stopping: wait for the work's next poll
      lock.unlock();
      {
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) {
          signal.emplace();
          stop = true;
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (signal) throw std::move(*signal);
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

/// The same for a work that calls back often on the calling thread (a greedy trial's observer,
/// every step): poll() without the GIL, cheap (a counter; the clock every 64 calls), looks for
/// signals once kSignalPoll has passed, on the main thread only, and then throws Interrupted to
/// end the work; raise() afterwards raises the handler's exception. No thread is started, so a
/// short call costs nothing more.
class SignalPoll {
 public:
  SignalPoll() : main_(on_main_thread()), last_(std::chrono::steady_clock::now()) {}

  void poll() {
    if (!main_ || (++calls_ & 63) != 0) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < kSignalPoll) return;
    last_ = now;
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() == 0) return;
    signal_.emplace();
    throw Interrupted();
  }

  /// Raises the signal handler's exception if poll() met one.
  void raise() {
    if (signal_) throw std::move(*signal_);
  }

 private:
  bool main_;
  unsigned calls_ = 0;
  std::chrono::steady_clock::time_point last_;
  std::optional<py::error_already_set> signal_;
};

/// std::bad_alloc from any call: MemoryError("out of memory"), one line (pybind11's own says
/// "std::bad_alloc").
inline void register_memory_error() {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, "out of memory");
    }
  });
}

}  // namespace rrl::python
