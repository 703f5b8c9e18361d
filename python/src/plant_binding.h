#pragma once
// A plant class for Python: its sizes and names, a constructor taking the named parameters as
// keywords (validated by rrl::plant::set_parameter: the messages of --set), a property per
// parameter, parameters() and repr. Shared by the plants and the learners (their environment).

#include <sstream>
#include <string>

#include "common.h"
#include "rrl/plant/jacobian.h"
#include "rrl/plant/parameters.h"
#include "rrl/plant/rk4.h"

namespace rrl::python {

template <class Plant>
plant::StateOf<Plant> state_of(const py::handle& x) {
  return to_vector<Plant::kStates>(x, "x");
}
template <class Plant>
plant::ControlOf<Plant> control_of(const py::handle& u) {
  return to_vector<Plant::kControls>(u, "u");
}
template <class Plant>
plant::DisturbanceOf<Plant> disturbance_of(const py::handle& w) {
  return to_vector<Plant::kDisturbances>(w, "w");
}

/// Sets the parameters named in `values` (a dict or kwargs), validated; the plant is
/// unchanged on any error.
template <class Plant>
void set_parameters(Plant* plant, const py::dict& values) {
  Plant copy = *plant;
  for (const auto& [key, value] : values) {
    const std::string name = py::str(key);
    plant::set_parameter(copy, name,
                         to_number(value, std::string(Plant::kName) + ": parameter " + name));
  }
  *plant = copy;
}

template <class Plant>
py::dict parameters_dict(const Plant& plant) {
  py::dict d;
  for (const auto& p : Plant::parameters()) d[p.name] = plant.*(p.field);
  return d;
}

// The docstring: what the plant is, then every parameter with its unit, default and bound.
template <class Plant>
std::string plant_doc(const std::string& what) {
  std::ostringstream doc;
  const Plant defaults;
  doc << what << "\n\nKeyword parameters (validated; unknown names are refused):\n";
  for (const auto& p : Plant::parameters())
    doc << "  " << p.name << " [" << p.unit << "]: " << p.description << ", default "
        << defaults.*(p.field) << ", " << (p.lower_inclusive ? ">= " : "> ") << p.lower << "\n";
  return doc.str();
}

template <class Plant>
py::class_<Plant> bind_plant(py::module_& m, const char* name, const std::string& what) {
  py::class_<Plant> c(m, name, plant_doc<Plant>(what).c_str());
  c.def(py::init([](const py::kwargs& kw) {
     Plant p;
     set_parameters(&p, kw);
     return p;
   }))
      .def("parameters", &parameters_dict<Plant>, "The parameters as a dict, name -> value.")
      .def(
          "set", [](Plant& p, const py::kwargs& kw) { set_parameters(&p, kw); },
          "Sets parameters by name, validated (all or none).")
      .def("copy", [](const Plant& p) { return p; })
      .def("__copy__", [](const Plant& p) { return p; })
      .def("__deepcopy__", [](const Plant& p, const py::dict&) { return p; })
      .def("__repr__", [name](const Plant& p) {
        std::string s = std::string(name) + "(";
        bool first = true;
        for (const auto& q : Plant::parameters()) {  // Python's shortest round-trip digits
          s += (first ? "" : ", ") + std::string(q.name) + "=" +
               std::string(py::repr(py::float_(p.*(q.field))));
          first = false;
        }
        return s + ")";
      });
  for (const auto& q : Plant::parameters()) {
    const std::string pname = q.name;
    c.def_property(
        q.name, [pname](const Plant& p) { return plant::get_parameter(p, pname); },
        [pname](Plant& p, const py::handle& v) {
          plant::set_parameter(p, pname,
                               to_number(v, std::string(Plant::kName) + ": parameter " + pname));
        },
        (std::string(q.description) + " [" + q.unit + "]").c_str());
  }
  c.attr("name") = Plant::kName;
  c.attr("n_states") = Plant::kStates;
  c.attr("n_controls") = Plant::kControls;
  c.attr("n_disturbances") = Plant::kDisturbances;
  py::list names, periodic;
  for (const char* s : Plant::state_names()) names.append(s);
  for (bool b : Plant::periodic()) periodic.append(b);
  c.attr("state_names") = py::tuple(names);
  c.attr("periodic") = py::tuple(periodic);
  return c;
}

}  // namespace rrl::python
