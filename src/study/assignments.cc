// NAME=VALUE assignments (rrl/study/assignments.h).

#include "rrl/study/assignments.h"

#include <stdexcept>

#include "rrl/io/text.h"

namespace rrl::study {

Assignment split_assignment(const std::string& s, const std::string& flag) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument(flag + " expects NAME=VALUE, got '" + s + "'");
  return {s.substr(0, eq), s.substr(eq + 1)};
}

std::vector<Assignment> split_assignments(const std::vector<std::string>& texts,
                                          const std::string& flag) {
  std::vector<Assignment> all;
  for (const std::string& text : texts) {
    Assignment a = split_assignment(text, flag);
    for (const Assignment& earlier : all)
      if (earlier.name == a.name)
        throw std::invalid_argument(flag + " " + a.name + " is given twice (" + earlier.name + "=" +
                                    earlier.text + ", then " + a.name + "=" + a.text +
                                    "): give each name once");
    all.push_back(std::move(a));
  }
  return all;
}

double assignment_value(const Assignment& a, const std::string& flag) {
  return io::parse_number(a.text, flag + " " + a.name);
}

}  // namespace rrl::study
