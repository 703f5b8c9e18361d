#pragma once
/// \file
/// Forwarding header, kept for rrl 0.3 only: moved to rrl/study/diagnosis_hints.h (namespace
/// rrl::study; CHANGELOG.md, 0.3.0).
#pragma message( \
    "rrl/cli/diagnosis_hints.h is deprecated: include rrl/study/diagnosis_hints.h (rrl::study)")

#include "rrl/cli/studies.h"
#include "rrl/study/diagnosis_hints.h"
