// cartpole_swingup: section 4.3. Learns K independent value-gradient swing-up controllers of
// the cart-pole (vg-robust or vg-standard) and writes their learning curves, summary.json and
// controller-<k>.json, like pendulum_swingup.

#include "rrl/recipes/cart_pole_swing_up.h"
#include "swing_up_main.h"

int main(int argc, char** argv) {
  CLI::App app{"Cart-pole swing-up (section 4.3): learn controllers", "cartpole_swingup"};
  rrl::cli::SwingUpOptions o;
  rrl::cli::add_swing_up_options(app, o);
  o.arguments = rrl::cli::arguments(argc, argv);
  return rrl::cli::run(app, argc, argv, [&] {
    if (o.scheme != "vg-robust" && o.scheme != "vg-standard")
      throw std::invalid_argument("--scheme must be vg-robust or vg-standard for the cart-pole");
    return rrl::cli::run_swing_up<rrl::CartPoleSwingUpRecipe>("cartpole_swingup", o,
                                                        [](const auto&, rrl::io::RunFolder&) {});
  });
}
