#pragma once
// The programs' limits for the Python arguments that stand for their flags
// (docs/PYTHON.md#safety): each argument is checked against the range its flag is checked
// against (rrl/study/limits.h: the one place the bounds are written), as its text, with the
// programs' wording: the same bounds (tests at most 10^6, threads at most 1024,
// max_evaluations at most 10^6, ...) and the same message, "tests: '1000000000' is out of
// range: must be 1 to 1000000" where the program says "--tests: ...".
//
// And the memory the Python calls need, checked up front by io::check_memory (a ValueError
// with the programs' message: "... would need about X, more than the Y this run may use
// (half of the Z of SOURCE)").

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "common.h"
#include "rrl/io/memory.h"
#include "rrl/io/text.h"
#include "rrl/study/learning.h"
#include "rrl/study/limits.h"

namespace rrl::python {

// Throws std::invalid_argument("<argument>: <the refusal>") unless `text` is in `range`.
template <class Range>
void check_text(const std::string& text, const std::string& argument, const Range& range) {
  const std::string why = study::refusal(range, text);
  if (!why.empty()) throw std::invalid_argument(argument + ": " + why);
}

// A Python number as one would type it: an int's digits, a float's shortest repr.
inline std::string number_text(const py::handle& value, const std::string& argument) {
  if (PyLong_Check(value.ptr()) && !py::isinstance<py::bool_>(value))
    return py::str(value);  // exact, even beyond a double (then "too large")
  return py::repr(py::float_(to_number(value, argument)));
}

/// A Python number in `range`, as its text (number_text) checked as the programs check the
/// flag it stands for; ValueError otherwise.
inline double number_in(const py::handle& value, const std::string& argument,
                        const study::NumberRange& range) {
  const std::string text = number_text(value, argument);
  check_text(text, argument, range);
  return std::strtod(text.c_str(), nullptr);  // as read_number read it (a subnormal kept)
}

/// A Python sequence of numbers, each in `range`, as a list flag takes them ("--w-max W1,W2":
/// io::parse_number_list's rules).
inline std::vector<double> numbers_in(const py::handle& values, const std::string& argument,
                                      const study::NumberRange& range) {
  if (py::isinstance<py::str>(values) || !PySequence_Check(values.ptr()))
    throw std::invalid_argument(argument + " must be a sequence of numbers");
  std::string text;
  std::vector<double> out;
  for (const auto& v : values.cast<py::sequence>()) {
    const std::string one = number_text(v, argument);
    text += (text.empty() ? "" : ",") + one;
    out.push_back(std::strtod(one.c_str(), nullptr));
  }
  io::parse_number_list(text, argument,
                        [&range](const std::string& v) { return study::refusal(range, v); });
  return out;
}

/// A Python whole number (int, numpy integer; not bool) in `range` ("'-1' is not a whole number
/// >= 0", "... is out of range: must be 1 to 1000000"); ValueError otherwise.
inline std::uint64_t whole_in(const py::handle& value, const std::string& argument,
                              const study::WholeRange& range) {
  if (py::isinstance<py::bool_>(value) || !PyIndex_Check(value.ptr()))
    throw std::invalid_argument(argument + " must be a whole number, not " +
                                std::string(py::repr(value)));
  const std::string text = py::str(py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr())));
  check_text(text, argument, range);
  return std::strtoull(text.c_str(), nullptr, 10);
}

/// The same for a range whose values fit an int (counts: trials, tests, threads, ...).
inline int int_in(const py::handle& value, const std::string& argument,
                  const study::WholeRange& range) {
  return static_cast<int>(whole_in(value, argument, range));
}

// ---- memory ----

/// The learning programs' estimate for one learner that learns `trials` trials more
/// (study::check_swing_up_memory in rrl/study/learning.h: per controller its learner and
/// kPerTrial bytes per trial; kPerSerialisedWeight per weight for writing it), for a learner
/// that exists already. Python keeps less per trial (t_up and failed, and their arrays), so the
/// programs' bound is an upper one here. tests/test_limits.py checks that the program and
/// Python refuse the same run with the same numbers.
inline double learning_memory_bytes(double learner_bytes, int trials) {
  return study::learning_memory_bytes(learner_bytes, 1, trials);
}

/// What writing a learner's controller file takes: its JSON and its text, per weight (the
/// programs' per-serialised-weight budget).
inline double serialised_memory_bytes(double learner_bytes) {
  return learning_memory_bytes(learner_bytes, 0) - learner_bytes;
}

}  // namespace rrl::python
