#pragma once
/// \file
/// Forwarding header, kept for rrl 0.3 only: moved to rrl/study/unit_study.h (namespace rrl::study;
/// CHANGELOG.md, 0.3.0).
#pragma message("rrl/cli/unit_journal.h is deprecated: include rrl/study/unit_study.h (rrl::study)")

#include "rrl/cli/studies.h"
#include "rrl/study/unit_study.h"
