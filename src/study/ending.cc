// The checked write of a study's result (rrl/study/ending.h).

#include "rrl/study/ending.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace rrl::study {

void print_result(const std::string& text) {
  errno = 0;
  const bool ok =
      std::fwrite(text.data(), 1, text.size(), stdout) == text.size() && std::fflush(stdout) == 0;
  if (!ok)
    throw std::runtime_error(std::string("cannot write standard output: ") +
                             (errno ? std::strerror(errno) : "write failed"));
}

}  // namespace rrl::study
