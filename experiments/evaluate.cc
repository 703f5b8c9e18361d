// evaluate: runs a saved pendulum or cart-pole controller greedily and reports t_up, or the
// success rate of --tests N random starts (rrl/cli/evaluate_program.h has the flags and the
// result).

#include "rrl/cli/evaluate_program.h"
#include "rrl/recipes/paper.h"

int main(int argc, char** argv) {
  return rrl::cli::evaluate_main<rrl::recipes::PaperSwingUpRecipes>(argc, argv);
}
