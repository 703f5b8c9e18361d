#pragma once
/// \file
/// Forwarding header, kept for rrl 0.3 only: moved to rrl/study/controller_file.h (namespace
/// rrl::study; CHANGELOG.md, 0.3.0).
#pragma message( \
    "rrl/cli/controller_file.h is deprecated: include rrl/study/controller_file.h (rrl::study)")

#include "rrl/cli/studies.h"
#include "rrl/study/controller_file.h"
