#pragma once
/// \file
/// Named, unit-carrying plant parameters and the one generic mechanism that validates them and
/// reads or writes them by name (the programs' `--set m=3.0`).

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rrl::plant {

/// One physical parameter of a plant `Plant`: a `double` member with a name, a unit, a short
/// description and a lower bound. A plant lists its parameters in
/// `static auto parameters()` returning a `std::array<Parameter<Plant>, N>`.
template <class Plant>
struct Parameter {
  const char* name;         ///< name used on the command line and in files, e.g. "m"
  const char* unit;         ///< SI unit, e.g. "kg"
  const char* description;  ///< one line for help texts
  double Plant::*field;     ///< the member that holds the value
  double lower;             ///< smallest admissible value
  bool lower_inclusive;     ///< false: value must be > lower; true: value must be >= lower
};

/// Throws std::invalid_argument naming the first parameter that is non-finite or out of range.
template <class Plant>
void validate_parameters(const Plant& plant) {
  for (const auto& p : Plant::parameters()) {
    const double v = plant.*(p.field);
    const bool ok = std::isfinite(v) && (p.lower_inclusive ? v >= p.lower : v > p.lower);
    if (!ok) {
      std::ostringstream msg;
      msg << Plant::kName << ": parameter " << p.name << " = " << v << " " << p.unit << " must be "
          << (p.lower_inclusive ? ">= " : "> ") << p.lower;
      throw std::invalid_argument(msg.str());
    }
  }
}

/// Comma-separated list of the plant's parameter names, for error messages.
template <class Plant>
std::string parameter_names() {
  std::string names;
  for (const auto& p : Plant::parameters())
    names += (names.empty() ? "" : ", ") + std::string(p.name);
  return names;
}

/// Pointer to the named parameter of `plant`, or nullptr when the plant has no such parameter.
template <class Plant>
double* find_parameter(Plant& plant, std::string_view name) {
  for (const auto& p : Plant::parameters())
    if (name == p.name) return &(plant.*(p.field));
  return nullptr;
}

/// The value of the named parameter; throws std::invalid_argument for an unknown name.
template <class Plant>
double get_parameter(const Plant& plant, std::string_view name) {
  Plant copy = plant;
  const double* v = find_parameter(copy, name);
  if (!v)
    throw std::invalid_argument(std::string(Plant::kName) + ": unknown parameter '" +
                                std::string(name) + "' (known: " + parameter_names<Plant>() + ")");
  return *v;
}

/// Sets the named parameter and validates the whole plant; on any error the plant is unchanged
/// and std::invalid_argument says what was wrong.
template <class Plant>
void set_parameter(Plant& plant, std::string_view name, double value) {
  Plant copy = plant;
  double* v = find_parameter(copy, name);
  if (!v)
    throw std::invalid_argument(std::string(Plant::kName) + ": unknown parameter '" +
                                std::string(name) + "' (known: " + parameter_names<Plant>() + ")");
  *v = value;
  validate_parameters(copy);
  plant = copy;
}

}  // namespace rrl::plant
