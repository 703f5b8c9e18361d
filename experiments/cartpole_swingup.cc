// cartpole_swingup: section 4.3. Learns K independent value-gradient swing-up controllers of
// the cart-pole (vg-robust or vg-standard) and writes their learning curves, summary.json and
// controller-<k>.json, like pendulum_swingup.

#include "rrl/cli/learn_program.h"
#include "rrl/recipes/cart_pole_swing_up.h"

int main(int argc, char** argv) {
  return rrl::cli::learn_main<rrl::recipes::CartPoleSwingUpRecipe>(
      argc, argv, "cartpole_swingup", "Cart-pole swing-up (section 4.3): learn controllers",
      {"vg-robust", "vg-standard"});
}
