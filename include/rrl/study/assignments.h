#pragma once
/// \file
/// NAME=TEXT assignments as text gives them (--set, --setting, a map's --group NAME=DIR, a
/// grid's axes): split and checked. A bad assignment is std::invalid_argument naming the flag it
/// came by (bad input, exit 2). Plant values and settings reach a study as values
/// (recipes/request.h: ParameterValue, SettingValue).

#include <string>
#include <vector>

namespace rrl::study {

/// One NAME=VALUE assignment of option `flag` (e.g. "--set").
struct Assignment {
  std::string name, text;
};
Assignment split_assignment(const std::string& s, const std::string& flag);
/// The assignment's value, a number of the rule in io/text.h.
double assignment_value(const Assignment& a, const std::string& flag);
/// Every NAME=VALUE of option `flag`, in order; a NAME given twice is refused (the last would
/// silently win).
std::vector<Assignment> split_assignments(const std::vector<std::string>& texts,
                                          const std::string& flag);

}  // namespace rrl::study
