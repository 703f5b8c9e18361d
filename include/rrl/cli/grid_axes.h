#pragma once
/// \file
/// Forwarding header, kept for rrl 0.3 only: moved to rrl/study/grid_axes.h (namespace rrl::study;
/// CHANGELOG.md, 0.3.0).
#pragma message("rrl/cli/grid_axes.h is deprecated: include rrl/study/grid_axes.h (rrl::study)")

#include "rrl/cli/studies.h"
#include "rrl/study/grid_axes.h"
