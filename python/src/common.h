#pragma once
// What every part of the binding shares: numbers and vectors from Python checked with one-line
// ValueErrors (std::invalid_argument, which pybind11 turns into ValueError with the same
// message), JSON handed to Python as plain dicts, and the bind functions of each topic.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace rrl::python {

namespace py = pybind11;

/// A Python number as a double; ValueError("<what> must be a number") for anything else (a
/// bool included: True is not a mass).
inline double to_number(const py::handle& value, const std::string& what) {
  if (py::isinstance<py::bool_>(value) || !PyNumber_Check(value.ptr()) ||
      py::isinstance<py::str>(value))
    throw std::invalid_argument(what + " must be a number, not " +
                                std::string(py::str(py::repr(value))));
  const double v = PyFloat_AsDouble(value.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    throw std::invalid_argument(what + " must be a number");
  }
  return v;
}

/// A finite number; ValueError naming `what` otherwise.
inline double to_finite(const py::handle& value, const std::string& what) {
  const double v = to_number(value, what);
  if (!std::isfinite(v)) throw std::invalid_argument(what + " must be finite");
  return v;
}

/// An array-like of exactly N finite numbers (a plain number for N = 1) as an Eigen vector.
template <int N>
Eigen::Matrix<double, N, 1> to_vector(const py::handle& value, const std::string& what) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || py::isinstance<py::str>(value)) {
    PyErr_Clear();
    throw std::invalid_argument(what + " must be an array of " + std::to_string(N) + " numbers");
  }
  if (a.ndim() > 1 || a.size() != N)
    throw std::invalid_argument(what + " must have " + std::to_string(N) + " entr" +
                                (N == 1 ? "y" : "ies") + ", not " + std::to_string(a.size()));
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = a.data()[i];
  if (!v.allFinite()) throw std::invalid_argument(what + " must be finite");
  return v;
}

/// A JSON value as the dict, list or number Python's json module reads from it.
inline py::object to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

/// A str or os.PathLike as a path string (os.fspath's rule).
inline std::string path_of(const py::handle& path) {
  return py::module_::import("os").attr("fspath")(path).cast<std::string>();
}

void bind_plants(py::module_& m);
void bind_tasks(py::module_& m);
void bind_learners(py::module_& m);
void bind_hinf(py::module_& m);
void bind_search(py::module_& m);

}  // namespace rrl::python
