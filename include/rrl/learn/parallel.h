#pragma once
/// \file
/// Forwarding header, kept for rrl 0.3 only: parallel_for moved to rrl/parallel.h (namespace rrl).
#pragma message("rrl/learn/parallel.h is deprecated: include rrl/parallel.h (rrl::parallel_for)")

#include "rrl/parallel.h"

namespace rrl::learn {
using rrl::parallel_for;
}  // namespace rrl::learn
