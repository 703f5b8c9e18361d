// The conditions of an evaluation grid (rrl/study/grid_axes.h).

#include "rrl/study/grid_axes.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "rrl/io/text.h"
#include "rrl/study/assignments.h"

namespace rrl::study {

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

GridAxis parse_grid_axis(const std::string& text, const std::string& flag) {
  const Assignment a = split_assignment(text, flag);
  const std::string what = flag + " " + a.name;
  GridAxis axis{a.name, {}, flag};
  if (a.text.find(':') != std::string::npos) {
    axis.values = range_values(split(a.text, ':'), what);
    return axis;
  }
  if (std::count(a.text.begin(), a.text.end(), ',') >= kMaxGridConditions)
    throw std::invalid_argument(what + ": too many values");
  axis.values = io::parse_number_list(a.text, what);
  return axis;
}

std::vector<GridAxis> parse_grid_axes(const std::vector<std::string>& texts,
                                      const std::vector<std::string>& flags) {
  std::vector<GridAxis> axes;
  for (size_t i = 0; i < texts.size(); ++i) {
    GridAxis axis = parse_grid_axis(texts[i], i < flags.size() ? flags[i] : "--grid");
    for (const GridAxis& other : axes)
      if (other.name == axis.name)
        throw std::invalid_argument(axis.flag + " " + axis.name +
                                    (other.flag == axis.flag
                                         ? " is given twice"
                                         : ": " + other.flag + " varies " + axis.name + " too"));
    axes.push_back(std::move(axis));
  }
  condition_count(axes);
  return axes;
}

void refuse_sets_of_axes(const std::vector<GridAxis>& axes,
                         const std::vector<recipes::ParameterValue>& sets) {
  for (const recipes::ParameterValue& s : sets)
    for (const GridAxis& a : axes)
      if (a.name == s.name)
        throw std::invalid_argument("--set " + s.name + "=" + io::exact_number(s.value) +
                                    " conflicts with " + a.flag + " " + a.name + ", which sets " +
                                    a.name + " in every cell: give its values in " + a.flag +
                                    " only");
}

long condition_count(const std::vector<GridAxis>& axes) {
  long count = 1;
  for (const GridAxis& a : axes) {
    count *= static_cast<long>(a.values.size());
    if (count > kMaxGridConditions)
      throw std::invalid_argument(a.flag + ": more than " + std::to_string(kMaxGridConditions) +
                                  " conditions in all");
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

}  // namespace rrl::study
