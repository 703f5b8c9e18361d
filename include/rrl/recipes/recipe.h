#pragma once
/// \file
/// The recipe concept: how one section of the paper learns one problem. A recipe R provides
///   - `using Problem = ...;` the problem (include/rrl/problem/),
///   - `static NGnetArchitecture architecture();` the networks' grids (the paper gives only the
///     numbers of bases; the ranges are rrl's, docs/DEVIATIONS.md#grids),
///   - `static LearnerSettings default_settings(Scheme);` what rrl learns with: the printed
///     settings with each deviation of docs/DEVIATIONS.md applied,
///   - optionally `static PrintedSettings printed_settings(Scheme);` the learning settings as the
///     section prints them, and for a problem with a γ `static double printed_gamma(Scheme);`
///     (a recipe of one's own plant has neither: its robust schemes need γ given).
/// recipes/concept.h checks it.
/// Recipes sit above the learners and below the searches and programs: mechanisms know no recipe.

#include <string>
#include <vector>

#include "rrl/learn/settings.h"

namespace rrl::recipes {

/// Settings as a section of the paper prints them. The paper leaves some unprinted (e.g. the
/// cart-pole's initial V); `values` holds rrl's choice for those, and `not_printed` names them.
struct PrintedSettings {
  learn::LearnerSettings values;
  std::vector<std::string> not_printed;

  bool printed(const std::string& name) const {
    for (const std::string& n : not_printed)
      if (n == name) return false;
    return true;
  }
};

}  // namespace rrl::recipes
