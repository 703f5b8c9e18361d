#pragma once
/// \file
/// The plant conditions of an evaluation grid (study/grid.h): --grid NAME=V1,V2,... or
/// --grid NAME=LO:HI:N (N values from LO to HI, evenly spaced, both included), repeatable; the
/// conditions are every combination, the first axis varying slowest.

#include <string>
#include <vector>

#include "rrl/recipes/request.h"

namespace rrl::study {

struct GridAxis {
  std::string name;            ///< a plant parameter
  std::vector<double> values;  ///< in the order given (LO:HI:N: increasing)
  std::string flag =
      "--grid";  ///< the flag that gave it (--grid, a map's --x or --y), for messages
};

/// The most conditions a grid may have (each is a unit of tests per controller).
inline constexpr long kMaxGridConditions = 1'000'000;

/// Parses one value of `flag` (--grid, --x, --y); std::invalid_argument ("FLAG NAME: ...") for a
/// missing name, an empty list or an empty value in it ('1,,2'), a value that is not a number, a
/// range with LO > HI, or N < 1 (N = 1 needs LO = HI), or more than kMaxGridConditions values.
GridAxis parse_grid_axis(const std::string& text, const std::string& flag = "--grid");

/// Every value parsed, text i of flags[i] (default --grid); a parameter given twice is refused.
std::vector<GridAxis> parse_grid_axes(const std::vector<std::string>& texts,
                                      const std::vector<std::string>& flags = {});

/// Refuses a --set of a parameter that an axis sets in every condition (it would be silently
/// overridden).
void refuse_sets_of_axes(const std::vector<GridAxis>& axes,
                         const std::vector<recipes::ParameterValue>& sets);

/// The number of conditions (the product of the axes' sizes; 1 for no axes), refused above
/// kMaxGridConditions.
long condition_count(const std::vector<GridAxis>& axes);

/// Condition `index`'s value on each axis (the first axis varying slowest).
std::vector<double> condition(const std::vector<GridAxis>& axes, long index);

}  // namespace rrl::study
