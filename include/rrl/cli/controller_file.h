#pragma once
/// \file
/// From a controller file to the recipe of its task, for any list of recipes: the one dispatch
/// behind evaluate and the parameter searches (a controller of a task the list does not know
/// is refused with the list of those it knows).

#include <nlohmann/json.hpp>
#include <string>

#include "rrl/cli/dispatch.h"
#include "rrl/io/controller.h"
#include "rrl/io/files.h"

namespace rrl::cli {

/// Reads the controller file `path` and returns f(Tag<Recipe>{}, file) for the recipe of its
/// task among `Recipes` (a RecipeList); std::invalid_argument for a file that is not a
/// controller or of a task the list does not know.
template <class Recipes, class F>
auto with_controller_file(const std::string& path, F&& f) {
  const nlohmann::json file = io::parse_controller_text(io::read_file(path), path);
  return Recipes::dispatch(io::controller_task(file, path), path,
                           [&](auto recipe) { return f(recipe, file); });
}

}  // namespace rrl::cli
