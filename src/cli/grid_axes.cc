// The conditions of an evaluation grid (rrl/cli/grid_axes.h).

#include "rrl/cli/grid_axes.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "rrl/cli/assignments.h"
#include "rrl/io/text.h"

namespace rrl::cli {

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (size_t at = text.find(separator); at != std::string::npos;
       start = at + 1, at = text.find(separator, start))
    parts.push_back(text.substr(start, at - start));
  parts.push_back(text.substr(start));
  return parts;
}

std::vector<double> range_values(const std::vector<std::string>& parts, const std::string& what) {
  if (parts.size() != 3) throw std::invalid_argument(what + ": a range is LO:HI:N");
  const double lo = io::parse_number(parts[0], what + " LO"),
               hi = io::parse_number(parts[1], what + " HI");
  std::uint64_t n = 0;
  std::string why;
  if (!io::read_whole(parts[2], &n, &why, kMaxGridConditions))
    throw std::invalid_argument(what + " N: " + why);
  if (n < 1) throw std::invalid_argument(what + ": N must be >= 1");
  if (lo > hi) throw std::invalid_argument(what + ": the range is reversed (LO > HI)");
  if (n == 1 && lo != hi) throw std::invalid_argument(what + ": one value needs LO = HI");
  std::vector<double> values;
  for (std::uint64_t i = 0; i < n; ++i)  // the ends exact; lo + (hi - lo) i / (n - 1) between
    values.push_back(n == 1 ? lo : i + 1 == n ? hi : lo + (hi - lo) * i / (n - 1.0));
  return values;
}

}  // namespace

GridAxis parse_grid_axis(const std::string& text) {
  const Assignment a = split_assignment(text, "--grid");
  const std::string what = "--grid " + a.name;
  GridAxis axis{a.name, {}};
  if (a.text.find(':') != std::string::npos) {
    axis.values = range_values(split(a.text, ':'), what);
    return axis;
  }
  if (a.text.empty()) throw std::invalid_argument(what + ": no values");
  for (const std::string& v : split(a.text, ',')) axis.values.push_back(io::parse_number(v, what));
  if (static_cast<long>(axis.values.size()) > kMaxGridConditions)
    throw std::invalid_argument(what + ": too many values");
  return axis;
}

std::vector<GridAxis> parse_grid_axes(const std::vector<std::string>& texts) {
  std::vector<GridAxis> axes;
  for (const std::string& t : texts) {
    GridAxis axis = parse_grid_axis(t);
    for (const GridAxis& other : axes)
      if (other.name == axis.name)
        throw std::invalid_argument("--grid " + axis.name + " is given twice");
    axes.push_back(std::move(axis));
  }
  condition_count(axes);
  return axes;
}

long condition_count(const std::vector<GridAxis>& axes) {
  long count = 1;
  for (const GridAxis& a : axes) {
    count *= static_cast<long>(a.values.size());
    if (count > kMaxGridConditions)
      throw std::invalid_argument("--grid: more than " + std::to_string(kMaxGridConditions) +
                                  " conditions");
  }
  return count;
}

std::vector<double> condition(const std::vector<GridAxis>& axes, long index) {
  std::vector<double> values(axes.size());
  for (size_t i = axes.size(); i-- > 0;) {
    const long n = static_cast<long>(axes[i].values.size());
    values[i] = axes[i].values[index % n];
    index /= n;
  }
  return values;
}

}  // namespace rrl::cli
