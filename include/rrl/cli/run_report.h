#pragma once
/// \file
/// Forwarding header, kept for rrl 0.3 only: moved to rrl/study/run_report.h (namespace rrl::study;
/// CHANGELOG.md, 0.3.0).
#pragma message("rrl/cli/run_report.h is deprecated: include rrl/study/run_report.h (rrl::study)")

#include "rrl/cli/studies.h"
#include "rrl/study/run_report.h"
