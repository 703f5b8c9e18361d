// rrl._rrl: the C++ part of the Python package rrl (python/rrl/__init__.py re-exports it).
// Every function here calls the library code the programs run.

#include "common.h"
#include "diagnose.h"
#include "rrl/version.h"
#include "safety.h"

PYBIND11_MODULE(_rrl, m) {
  m.doc() =
      "rrl: robust reinforcement learning in continuous time (Morimoto & Doya 2005). Plants "
      "with exact Jacobians, learners and learned controllers, the H-infinity solver and the "
      "robustness searches; C++ errors arrive as ValueError (bad input), RuntimeError or "
      "MemoryError (docs/PYTHON.md#safety).";
  m.attr("__version__") = rrl::build_info().version;
  m.attr("build_info") = rrl::version_line("rrl python module");
  rrl::python::register_memory_error();
  rrl::python::bind_plants(m);
  rrl::python::bind_tasks(m);
  rrl::python::bind_learners(m);
  rrl::python::bind_hinf(m);
  rrl::python::bind_search(m);
  rrl::python::bind_diagnose(m);
}
