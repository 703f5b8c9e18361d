#pragma once
// The programs' limits for the Python arguments that stand for their flags
// (docs/PYTHON.md#safety): each program's flags are declared here by the programs' own
// add_*_options, once, and a Python value is given to its flag as the program parses it (the
// flag's validators, its conversion, its callback): the same bounds (--tests at most 10^6,
// --threads at most 1024, --max-evaluations at most 10^6, ...) and the same message, "tests:
// '1000000000' is out of range: must be 1 to 1000000" where the program says "--tests: ...".
// Nothing here repeats a bound.
//
// And the memory the Python calls need, checked up front by io::check_memory (a ValueError
// with the programs' message: "... would need about X, more than the Y this run may use
// (half of the Z of SOURCE)").

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

#include "common.h"
#include "rrl/cli/evaluate_program.h"
#include "rrl/cli/learn_program.h"
#include "rrl/cli/min_gamma_search.h"
#include "rrl/cli/paper_recipes.h"
#include "rrl/cli/parameter_search.h"
#include "rrl/cli/swing_up_options.h"
#include "rrl/io/memory.h"

namespace rrl::python {

// The command lines whose flags Python's arguments stand for.
struct ProgramFlags {
  CLI::App evaluate{"", "evaluate"}, swing_up{"", "swing_up"}, max_param{"", "max-param"},
      min_param{"", "min-param"}, min_gamma{"", "min-gamma"};
  cli::EvaluateOptions evaluate_options;
  cli::SwingUpOptions swing_up_options;
  cli::internal::ParamOptions max_options, min_options;
  cli::internal::MinGammaOptions min_gamma_options;

  ProgramFlags() {
    cli::add_evaluate_options<cli::PaperSwingUpRecipes>(evaluate, evaluate_options);
    cli::add_swing_up_options(swing_up, swing_up_options, {"adc", "ac", "vg-robust", "vg-standard"},
                              "the paper's", cli::w_max_help<problem::CartPoleSwingUp>());
    max_options.direction = search::Direction::kLargest;
    cli::internal::add_param_flags<cli::PaperSwingUpRecipes>(max_param, max_options);
    min_options.direction = search::Direction::kSmallest;
    cli::internal::add_param_flags<cli::PaperSwingUpRecipes>(min_param, min_options);
    cli::internal::add_min_gamma_flags(min_gamma, min_gamma_options);
  }

  std::mutex mutex;  // the options hold what they were last given

  static ProgramFlags& get() {
    static ProgramFlags flags;
    return flags;
  }

  /// The flag `flag` ("--tests") of `program` ("evaluate", "swing_up" (pendulum_swingup and
  /// cartpole_swingup), "max-param", "min-param", "min-gamma").
  CLI::Option* option(const std::string& program, const std::string& flag) {
    CLI::App& app = program == "evaluate"    ? evaluate
                    : program == "swing_up"  ? swing_up
                    : program == "max-param" ? max_param
                    : program == "min-param" ? min_param
                                             : min_gamma;
    return app.get_option(flag);
  }
};

// Throws std::invalid_argument("<argument>: <the program's message>") unless `text` is a value
// the program takes for the flag: the flag is given `text` as if parsed (its validators, its
// conversion and its own callback run: the program's rule, whatever form it takes). The
// program's message names the flag; the argument's name stands in for it.
inline void check_flag_text(const std::string& text, const std::string& argument,
                            const std::string& program, const std::string& flag) {
  ProgramFlags& flags = ProgramFlags::get();
  std::lock_guard<std::mutex> lock(flags.mutex);
  CLI::Option* option = flags.option(program, flag);
  std::string why;
  try {
    option->clear();
    option->add_result(text);
    option->run_callback();
  } catch (const CLI::Error& e) {
    why = e.what();
  } catch (const std::invalid_argument& e) {
    why = e.what();
  }
  option->clear();
  if (why.empty()) return;
  if (why.rfind(flag + ": ", 0) == 0) why = why.substr(flag.size() + 2);
  throw std::invalid_argument(argument + ": " + why);
}

// A Python number as one would type it: an int's digits, a float's shortest repr.
inline std::string number_text(const py::handle& value, const std::string& argument) {
  if (PyLong_Check(value.ptr()) && !py::isinstance<py::bool_>(value))
    return py::str(value);  // exact, even beyond a double (then "too large")
  return py::repr(py::float_(to_number(value, argument)));
}

/// A Python number for `flag` of `program`, as its text (number_text) checked as the program
/// checks the flag; ValueError otherwise.
inline double flag_number(const py::handle& value, const std::string& argument,
                          const std::string& program, const std::string& flag) {
  const std::string text = number_text(value, argument);
  check_flag_text(text, argument, program, flag);
  return std::strtod(text.c_str(), nullptr);  // as read_number read it (a subnormal kept)
}

/// A Python sequence of numbers for a list flag of `program` ("--w-max W1,W2"): as the list's
/// text, checked as the flag checks it.
inline std::vector<double> flag_numbers(const py::handle& values, const std::string& argument,
                                        const std::string& program, const std::string& flag) {
  if (py::isinstance<py::str>(values) || !PySequence_Check(values.ptr()))
    throw std::invalid_argument(argument + " must be a sequence of numbers");
  std::string text;
  std::vector<double> out;
  for (const auto& v : values.cast<py::sequence>()) {
    const std::string one = number_text(v, argument);
    text += (text.empty() ? "" : ",") + one;
    out.push_back(std::strtod(one.c_str(), nullptr));
  }
  check_flag_text(text, argument, program, flag);
  return out;
}

/// A Python whole number (int, numpy integer; not bool) for `flag` of `program`, checked by
/// its validators ("'-1' is not a whole number >= 0", "... is out of range: must be 1 to
/// 1000000"); ValueError otherwise.
inline std::uint64_t flag_whole(const py::handle& value, const std::string& argument,
                                const std::string& program, const std::string& flag) {
  if (py::isinstance<py::bool_>(value) || !PyIndex_Check(value.ptr()))
    throw std::invalid_argument(argument + " must be a whole number, not " +
                                std::string(py::repr(value)));
  const std::string text = py::str(py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr())));
  check_flag_text(text, argument, program, flag);
  return std::strtoull(text.c_str(), nullptr, 10);
}

/// The same for a flag whose values fit an int (counts: --trials, --tests, --threads, ...).
inline int flag_int(const py::handle& value, const std::string& argument,
                    const std::string& program, const std::string& flag) {
  return static_cast<int>(flag_whole(value, argument, program, flag));
}

// ---- memory ----

/// The learning programs' estimate for one learner that learns `trials` trials more
/// (cli::check_swing_up_memory in rrl/cli/learn_program.h: per controller its learner and
/// kPerTrial bytes per trial; kPerSerialisedWeight per weight for writing it), for a learner
/// that exists already. Python keeps less per trial (t_up and failed, and their arrays), so the
/// programs' bound is an upper one here. tests/test_limits.py checks that the program and
/// Python refuse the same run with the same numbers.
inline double learning_memory_bytes(double learner_bytes, int trials) {
  return cli::learning_memory_bytes(learner_bytes, 1, trials);
}

/// What writing a learner's controller file takes: its JSON and its text, per weight (the
/// programs' per-serialised-weight budget).
inline double serialised_memory_bytes(double learner_bytes) {
  return learning_memory_bytes(learner_bytes, 0) - learner_bytes;
}

}  // namespace rrl::python
