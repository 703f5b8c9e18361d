#pragma once
// rrl.diagnose(controller, out, trials=20, seed=1, slice=61, replace=False): the task programs'
// `diagnose` (rrl/study/diagnose.h) for a controller file of the paper's tasks: the same run
// folder (slice.csv, trials.csv, diagnosis.json) written by the same code, and diagnosis.json
// returned as a dict (its "hints" the lines the program prints). The arguments are checked in
// the ranges of diagnose's flags (study/limits.h: "trials: ..." for "--trials: ..."); the work
// runs without the GIL and stops on Ctrl-C with KeyboardInterrupt between trials, nothing
// written (safety.h).

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "common.h"
#include "limits.h"
#include "rrl/recipes/paper.h"
#include "rrl/study/diagnose.h"
#include "safety.h"

namespace rrl::python {

inline py::object diagnose(const py::object& controller, const py::object& out,
                           const py::handle& trials, const py::handle& seed,
                           const py::handle& slice, bool replace) {
  study::DiagnoseRequest o;
  o.controller = path_of(controller);
  o.out = path_of(out);
  check_text(o.controller, "controller", study::limits::kNonEmpty);
  check_text(o.out, "out", study::limits::kNonEmpty);
  o.trials = int_in(trials, "trials", study::limits::kDiagnoseTrials);
  o.seed = whole_in(seed, "seed", study::limits::kSeed);
  o.slice = int_in(slice, "slice", study::limits::kSlicePoints);
  o.replace = replace;
  o.arguments = {"rrl.diagnose",
                 o.controller,
                 o.out,
                 "trials=" + std::to_string(o.trials),
                 "seed=" + std::to_string(o.seed),
                 "slice=" + std::to_string(o.slice)};
  if (replace) o.arguments.push_back("replace=True");
  std::atomic<bool> stop{false};
  const nlohmann::json diagnosis = interruptible(
      stop, [&] { return study::diagnose_controller<recipes::PaperSwingUpRecipes>(o, &stop); });
  return to_python(diagnosis);
}

inline void bind_diagnose(py::module_& m) {
  m.def("diagnose", &diagnose, py::arg("controller"), py::arg("out"), py::arg("trials") = 20,
        py::arg("seed") = 1, py::arg("slice") = 61, py::arg("replace") = false,
        "Why a controller does not learn (the task programs' `diagnose`): writes slice.csv, "
        "trials.csv and diagnosis.json into the run folder `out` (refused when it holds an "
        "earlier run, unless replace) and returns diagnosis.json as a dict, with its hints.");
}

}  // namespace rrl::python
