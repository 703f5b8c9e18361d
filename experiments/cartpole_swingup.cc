// cartpole_swingup: section 4.3. Learns K independent value-gradient swing-up controllers of
// the cart-pole (vg-robust or vg-standard) and writes their learning curves, summary.json and
// controller-<k>.json, like pendulum_swingup.

#include "rrl/cli/program.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "swing_up_run.h"

int main(int argc, char** argv) {
  CLI::App app{"Cart-pole swing-up (section 4.3): learn controllers", "cartpole_swingup"};
  rrl::programs::SwingUpOptions o;
  rrl::programs::add_swing_up_options(app, o, {"vg-robust", "vg-standard"});
  o.arguments = rrl::cli::arguments(argc, argv);
  return rrl::cli::run(app, o.arguments, [&] {
    return rrl::programs::run_swing_up<rrl::recipes::CartPoleSwingUpRecipe>(
        "cartpole_swingup", o, [](const auto&, rrl::io::RunFolder&) {});
  });
}
