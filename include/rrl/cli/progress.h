#pragma once
/// \file
/// Forwarding header, kept for rrl 0.3 only: moved to rrl/study/progress.h (namespace rrl::study;
/// CHANGELOG.md, 0.3.0).
#pragma message("rrl/cli/progress.h is deprecated: include rrl/study/progress.h (rrl::study)")

#include "rrl/cli/studies.h"
#include "rrl/study/progress.h"
