#pragma once
// The recipes whose controllers the programs read, and the one dispatch from a controller file
// to its recipe: evaluate and robustness_search max-param take pendulum and cart-pole
// controllers alike.

#include <nlohmann/json.hpp>
#include <string>

#include "rrl/cli/dispatch.h"
#include "rrl/io/controller.h"
#include "rrl/io/files.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/pendulum_swing_up.h"

namespace rrl::programs {

using ControllerRecipes =
    cli::RecipeList<recipes::PendulumSwingUpRecipe, recipes::CartPoleSwingUpRecipe>;

/// Reads the controller file `path` and returns f(Tag<Recipe>{}, file) for the recipe of its
/// task; std::invalid_argument for a file that is not a controller or of a task none knows.
template <class F>
auto with_controller_file(const std::string& path, F&& f) {
  const nlohmann::json file = io::parse_controller_text(io::read_file(path), path);
  return ControllerRecipes::dispatch(io::controller_task(file, path), path,
                                     [&](auto recipe) { return f(recipe, file); });
}

}  // namespace rrl::programs
