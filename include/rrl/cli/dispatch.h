#pragma once
/// \file
/// Forwarding header, kept for rrl 0.3 only: moved to rrl/recipes/recipe_list.h (namespace
/// rrl::recipes; CHANGELOG.md, 0.3.0).
#pragma message( \
    "rrl/cli/dispatch.h is deprecated: include rrl/recipes/recipe_list.h (rrl::recipes)")

#include "rrl/cli/studies.h"
#include "rrl/recipes/recipe_list.h"

namespace rrl::cli {
using recipes::RecipeList;
using recipes::Tag;
}  // namespace rrl::cli
