#pragma once
/// \file
/// The swing-up recipes of the paper as one list (recipes/recipe_list.h): the controller files the
/// shipped evaluate and robustness_search read, and the Python package loads.

#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "rrl/recipes/recipe_list.h"

namespace rrl::recipes {

using PaperSwingUpRecipes =
    RecipeList<recipes::PendulumSwingUpRecipe, recipes::CartPoleSwingUpRecipe>;

}  // namespace rrl::recipes
