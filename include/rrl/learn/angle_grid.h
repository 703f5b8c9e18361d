#pragma once
/// \file
/// How the networks of a learner represent the plant's angles (Plant::periodic()).
///
/// The paper gives the swing-up critics 21 bases along θ without saying whether they are
/// periodic, and ends a trial when |θ| > 5π, so its θ is integrated without wrapping. rrl's
/// recipes use periodic axes (one period [-π, π), the network periodic in θ). The other reading
/// is a plain grid over [-π, π], both ends included, fed the angle as the plant integrates it:
/// nothing in the paper maps the state to the network's input, and the over-rotation rule needs
/// the unwrapped θ in the state. Beyond the ends a normalised Gaussian network keeps about the
/// edge bases' values, and θ = π and θ = -π are two different points of the network. Fed so,
/// the network sees nothing of θ beyond ±π; "wrapped" feeds the same grid the angle wrapped
/// into [-π, π) instead, so that every turn looks alike and only the bottom is a seam.

#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rrl/approx/ngnet.h"
#include "rrl/learn/ngnet_learner.h"
#include "rrl/learn/settings.h"

namespace rrl::learn {

/// The representation of the plant's angles in the value and model grids.
enum class AngleGrid {
  kPeriodic,  ///< "periodic": `count` centres over one period [lo, lo + 2π), distances modulo 2π
  kBounded,   ///< "bounded": `count` centres over [lo, hi] inclusive, the raw angle fed
  kWrapped,   ///< "wrapped": the same centres, fed the angle less whole periods, in [lo, hi)
};

template <>
struct Choices<AngleGrid> {
  static constexpr std::array<std::pair<AngleGrid, const char*>, 3> kNames{
      {{AngleGrid::kPeriodic, "periodic"},
       {AngleGrid::kBounded, "bounded"},
       {AngleGrid::kWrapped, "wrapped"}}};
};

/// The angle representation of a network's axes (how a controller file's axes say it): wrapped
/// or bounded if one of the plant's angle dimensions is such an axis, periodic otherwise.
template <class Plant>
AngleGrid angle_grid_of(const std::vector<approx::Axis>& axes) {
  const auto angles = Plant::periodic();
  for (size_t d = 0; d < angles.size() && d < axes.size(); ++d)
    if (angles[d] && !axes[d].periodic)
      return axes[d].wrap ? AngleGrid::kWrapped : AngleGrid::kBounded;
  return AngleGrid::kPeriodic;
}

/// `recipe` with the axes over the plant's angle dimensions (Plant::periodic()) in the value
/// grid and in the state part of the model grid set to `grid`. The recipe's angle axes must be
/// periodic; "periodic" returns `recipe` unchanged, "bounded" keeps each axis's lo, hi and count
/// and makes it non-periodic, so the centres run from lo to hi inclusive (21 centres over
/// [-π, π]: spacing 2π/20 instead of 2π/21); "wrapped" also sets Axis::wrap.
template <class Plant>
NGnetArchitecture with_angle_grid(NGnetArchitecture recipe, AngleGrid grid) {
  const auto angles = Plant::periodic();
  auto apply = [&](std::vector<approx::Axis>& axes, const char* which) {
    if (axes.empty()) return;  // a recipe without a model grid
    if (axes.size() < angles.size())
      throw std::invalid_argument(std::string("the ") + which + " has fewer axes than " +
                                  Plant::kName + " has states");
    for (size_t d = 0; d < angles.size(); ++d) {
      if (!angles[d]) continue;
      if (!axes[d].periodic)
        throw std::invalid_argument(std::string("the ") + which + "'s axis " + std::to_string(d) +
                                    " over an angle of " + Plant::kName + " is not periodic");
      if (grid == AngleGrid::kPeriodic) continue;
      axes[d].periodic = false;
      axes[d].wrap = grid == AngleGrid::kWrapped;
    }
  };
  apply(recipe.value_grid, "value grid");
  apply(recipe.model_grid, "model grid");
  return recipe;
}

}  // namespace rrl::learn
