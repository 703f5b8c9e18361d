// evaluate_grid: saved pendulum or cart-pole controllers over a grid of plant conditions and
// starts, as work units over threads and MPI processes (rrl/cli/grid_program.h has the flags and
// the files): Fig. 8 is one command of it, and so are the robustness maps.

#include "rrl/cli/grid_program.h"
#include "rrl/recipes/paper.h"

int main(int argc, char** argv) {
  return rrl::cli::grid_main<rrl::recipes::PaperSwingUpRecipes>(argc, argv);
}
