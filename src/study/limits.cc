// The refusals of the requests' limits (rrl/study/limits.h).

#include "rrl/study/limits.h"

#include "rrl/io/text.h"

namespace rrl::study {

std::string refusal(const NonEmpty&, const std::string& text) {
  return text.empty() ? "must not be empty" : "";
}

std::string refusal(const NumberRange& r, const std::string& text) {
  double v = 0.0;
  std::string why;
  if (!io::read_number(text, &v, &why)) return why;
  const bool below = r.lo_open ? !(v > r.lo) : !(v >= r.lo);
  if (below || !(v <= r.hi))
    return io::quoted(text) + " is out of range: must be " + (r.lo_open ? "> " : ">= ") +
           io::shown_number(r.lo) + " and <= " + io::shown_number(r.hi);
  return {};
}

std::string refusal(const WholeRange& r, const std::string& text) {
  std::uint64_t v = 0;
  std::string why;
  if (!io::read_whole(text, &v, &why)) return why;
  if (v < r.lo || v > r.hi)
    return io::quoted(text) + " is out of range: must be " + std::to_string(r.lo) + " to " +
           std::to_string(r.hi);
  return {};
}

}  // namespace rrl::study
