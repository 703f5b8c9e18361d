// robustness_search table1: the flags of Table 1's study (rrl/study/table1.h).

#include <string>
#include <vector>

#include "rrl/cli/search_flags.h"
#include "rrl/problem/pendulum_swing_up.h"
#include "rrl/study/table1.h"
#include "searches.h"

namespace rrl::programs {

using namespace cli;  // the search pieces (rrl/cli/search_flags.h)

Search add_table1(CLI::App& app) {
  return make_search<study::LearningSearch>(
      app, "table1", "Table 1: the heaviest pendulum swung up for γ = 0.25, 0.5, 1.0 and ∞",
      [](CLI::App& c, study::LearningSearch& o) {
        add_learning_search_flags(c, o, "controller");
        add_search_shard_flag(c, o);
      },
      [](const CLI::App& command, const study::LearningSearch& o,
         const std::vector<std::string>& command_line) {
        check_budget(command, o.boundary);
        const double m = problem::PendulumSwingUp().plant.m;  // searched from m to 10 m
        check_resolution(m, 10 * m, o.boundary, "m", "from the nominal to 10 times it");
        check_result(o.result);
        return study::table1(o, command_line);
      });
}

}  // namespace rrl::programs
