#pragma once
/// \file
/// The one place a program goes from a problem's name (a controller file's "task") to the
/// recipe that learns it, and so to its types: RecipeList<A, B>::dispatch(name, where, f) returns
/// f(Tag<A>{}) when `name` is A::Problem::kName, f(Tag<B>{}) when it is B's, and throws
/// std::invalid_argument("WHERE: unknown task 'NAME' (known: A's, B's)") otherwise.

#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "rrl/io/text.h"

namespace rrl::recipes {

/// A value that stands for the type T (C++17 has no std::type_identity).
template <class T>
struct Tag {
  using type = T;
};

template <class... Recipes>
struct RecipeList {
  /// f's result for every recipe must have one common type (a program's exit code, a Python
  /// object).
  template <class F>
  static auto dispatch(const std::string& name, const std::string& where, F&& f) {
    std::optional<std::common_type_t<decltype(f(Tag<Recipes>{}))...>> result;
    const bool known =
        ((name == Recipes::Problem::kName && (result.emplace(f(Tag<Recipes>{})), true)) || ...);
    if (!known)
      throw std::invalid_argument(where + ": unknown task " + io::quoted(name) +
                                  " (known: " + names() + ")");
    return *std::move(result);
  }
  /// The tasks this list knows, "pendulum_swing_up, cart_pole_swing_up".
  static std::string names() {
    std::string out;
    ((out += (out.empty() ? "" : ", ") + std::string(Recipes::Problem::kName)), ...);
    return out;
  }
};

}  // namespace rrl::recipes
