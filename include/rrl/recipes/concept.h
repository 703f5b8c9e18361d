#pragma once
/// \file
/// The recipe concept of recipes/recipe.h, checked: `static_assert(
/// rrl::recipes::check_recipe<R>())` stops a compilation at the first member missing or wrong,
/// with one message naming it. The programs' pieces (rrl/cli) call it where they take a user's
/// recipe. printed_settings and printed_gamma are optional: a recipe of one's own plant has no
/// printed values; has_printed_settings / has_printed_gamma say whether it has them.

#include <type_traits>
#include <utility>

#include "rrl/detect.h"
#include "rrl/learn/ngnet_learner.h"
#include "rrl/learn/settings.h"
#include "rrl/problem/concept.h"
#include "rrl/recipes/recipe.h"

namespace rrl::recipes {

namespace concept_ops {
template <class R>
using Problem = typename R::Problem;
template <class R>
using Architecture = decltype(R::architecture());
template <class R>
using DefaultSettings = decltype(R::default_settings(learn::Scheme::kValueGradientRobust));
template <class R>
using Printed = decltype(R::printed_settings(learn::Scheme::kValueGradientRobust));
template <class R>
using PrintedGamma = decltype(R::printed_gamma(learn::Scheme::kValueGradientRobust));
}  // namespace concept_ops

/// Whether R prints the paper's settings (`static PrintedSettings printed_settings(Scheme);`).
template <class R>
inline constexpr bool has_printed_settings = detected_as<PrintedSettings, concept_ops::Printed, R>;
/// Whether R gives each robust scheme a γ (`static double printed_gamma(Scheme);`).
template <class R>
inline constexpr bool has_printed_gamma = detected_as<double, concept_ops::PrintedGamma, R>;

template <class>
inline constexpr bool kRecipeConceptFailed = false;

/// True for a recipe the programs can learn and test with (its problem a swing-up problem,
/// problem/concept.h); otherwise a static_assert names the first member missing or wrong.
template <class R>
constexpr bool check_recipe() {
  using namespace concept_ops;
  if constexpr (!detected<Problem, R>) {
    static_assert(kRecipeConceptFailed<R>,
                  "rrl recipe concept (rrl/recipes/recipe.h): the recipe needs `using Problem = "
                  "...;`");
    return false;
  } else if constexpr (!problem::check_swing_up<typename R::Problem>()) {
    return false;  // check_swing_up has said what
  } else if constexpr (!detected_as<learn::NGnetArchitecture, Architecture, R>) {
    static_assert(kRecipeConceptFailed<R>,
                  "rrl recipe concept (rrl/recipes/recipe.h): the recipe needs `static "
                  "rrl::learn::NGnetArchitecture architecture();`");
    return false;
  } else if constexpr (!detected_as<learn::LearnerSettings, DefaultSettings, R>) {
    static_assert(kRecipeConceptFailed<R>,
                  "rrl recipe concept (rrl/recipes/recipe.h): the recipe needs `static "
                  "rrl::learn::LearnerSettings default_settings(rrl::learn::Scheme);`");
    return false;
  } else {
    return true;
  }
}

}  // namespace rrl::recipes
