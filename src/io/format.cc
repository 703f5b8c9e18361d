// Number and line formatting (rrl/io/format.h).

#include "rrl/io/format.h"

#include <cstdarg>
#include <cstdio>
#include <vector>

namespace rrl::io {

std::string format_double(double v) {
  // printf, not std::to_chars: libc++ before 17 has no floating-point to_chars. 17 significant
  // digits identify every double; "-1.2345678901234567e-300" is the longest text (24 bytes).
  char text[32];
  const int size = std::snprintf(text, sizeof text, "%.17g", v);
  return std::string(text, size > 0 ? size : 0);
}

std::string formatted(const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list again;
  va_copy(again, args);
  const int size = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::vector<char> text(size > 0 ? size + 1 : 1, '\0');
  if (size > 0) std::vsnprintf(text.data(), text.size(), format, again);
  va_end(again);
  return std::string(text.data(), size > 0 ? size : 0);
}

}  // namespace rrl::io
