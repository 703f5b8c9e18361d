#pragma once
/// \file
/// Classical fourth-order Runge-Kutta over any plant (section 4, "Simulation setup"): u and w are
/// held constant over the step. The paper's Δt is 0.01 s (docs/PAPER_NOTES.md#td-discretisation).

#include "rrl/plant/plant.h"

namespace rrl::plant {

/// The paper's integration step [s].
inline constexpr double kPaperTimeStep = 0.01;

/// One RK4 step of length dt from x with u and w held.
template <class Plant>
StateOf<Plant> rk4_step(const Plant& plant, const StateOf<Plant>& x, const ControlOf<Plant>& u,
                        const DisturbanceOf<Plant>& w, double dt) {
  const StateOf<Plant> k1 = flow(plant, x, u, w);
  const StateOf<Plant> k2 = flow<Plant>(plant, x + (0.5 * dt) * k1, u, w);
  const StateOf<Plant> k3 = flow<Plant>(plant, x + (0.5 * dt) * k2, u, w);
  const StateOf<Plant> k4 = flow<Plant>(plant, x + dt * k3, u, w);
  return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace rrl::plant
