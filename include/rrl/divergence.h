#pragma once
/// \file
/// The error a learning run throws when its numbers stop being numbers. Below the learners
/// (learn/), which throw it, and the work units (run/), which record it as a unit's ending.

#include <stdexcept>

namespace rrl {

/// A learning run produced NaN or Inf, or a state that blew up.
class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rrl
