#pragma once
/// \file
/// The CLI maps flags onto the typed requests of the study layer (include/rrl/study/) and calls
/// its studies: every header of cli/ includes this one, so that the study layer's names are the
/// CLI's own.

#include "rrl/study/ending.h"  // declares rrl::study

namespace rrl::cli {
using namespace rrl::study;
}  // namespace rrl::cli
