#pragma once
/// \file
/// Forwarding header, kept for rrl 0.3 only: moved to rrl/recipes/paper.h (namespace rrl::recipes;
/// CHANGELOG.md, 0.3.0).
#pragma message("rrl/cli/paper_recipes.h is deprecated: include rrl/recipes/paper.h (rrl::recipes)")

#include "rrl/cli/studies.h"
#include "rrl/recipes/paper.h"

namespace rrl::cli {
using recipes::PaperSwingUpRecipes;
}  // namespace rrl::cli
