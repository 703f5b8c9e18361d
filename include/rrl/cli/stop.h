#pragma once
/// \file
/// Forwarding header, kept for rrl 0.3 only: moved to rrl/study/stop.h (namespace rrl::study;
/// CHANGELOG.md, 0.3.0).
#pragma message("rrl/cli/stop.h is deprecated: include rrl/study/stop.h (rrl::study)")

#include "rrl/cli/studies.h"
#include "rrl/study/stop.h"
