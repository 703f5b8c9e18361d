// pendulum_swingup: section 4.2 (Figs. 4-6). Learns K independent swing-up controllers of one
// scheme on the pendulum, writes their learning curves, summary.json, controller-<k>.json, and
// the value function, actor and disturber of controller 0 sampled on a grid (surface.csv).

#include "rrl/cli/learn_program.h"
#include "rrl/io/format.h"
#include "rrl/recipes/pendulum_swing_up.h"

namespace {

using rrl::io::format_double;

// V, the greedy control and the scheme's disturbance on a 61×61 grid over (θ, θ̇) (Figs. 5, 6).
void write_surface(
    const std::vector<rrl::learn::LearnedController<rrl::problem::PendulumSwingUp>>& controllers,
    rrl::io::RunFolder& folder) {
  const auto& learner = *controllers[0].learner;
  auto workspace = learner.query_workspace();
  std::string csv = "theta,theta_dot,V,u,w\n";
  constexpr int kPoints = 61;
  for (int i = 0; i < kPoints; ++i)
    for (int j = 0; j < kPoints; ++j) {
      const double theta = -rrl::reward::kPi + 2 * rrl::reward::kPi * i / (kPoints - 1);
      const double rate = -2 * rrl::reward::kPi + 4 * rrl::reward::kPi * j / (kPoints - 1);
      const Eigen::Vector2d x(theta, rate);
      const auto [u, w] = learner.greedy_action(x, &workspace);
      csv += format_double(theta) + "," + format_double(rate) + "," +
             format_double(learner.value(x, &workspace)) + "," + format_double(u[0]) + "," +
             format_double(w[0]) + "\n";
    }
  folder.write("surface.csv", csv);
}

}  // namespace

int main(int argc, char** argv) {
  return rrl::cli::learn_main<rrl::recipes::PendulumSwingUpRecipe>(
      argc, argv, "pendulum_swingup", "Pendulum swing-up (section 4.2): learn controllers",
      {"adc", "ac", "vg-robust", "vg-standard"}, write_surface);
}
