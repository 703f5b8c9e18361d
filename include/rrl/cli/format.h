#pragma once
/// \file
/// Forwarding header, kept for rrl 0.3 only: moved to rrl/io/format.h (namespace rrl::io;
/// CHANGELOG.md, 0.3.0).
#pragma message("rrl/cli/format.h is deprecated: include rrl/io/format.h (rrl::io)")

#include "rrl/cli/studies.h"
#include "rrl/io/format.h"

namespace rrl::cli {
using io::format_double;
using io::formatted;
}  // namespace rrl::cli
