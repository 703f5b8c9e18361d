// dc_motor: the swing-up of a pendulum driven through a DC motor with inductance (dc_motor.h),
// learned through the installed package only, with the library's default critic rate rule and no
// hand-tuned η (docs/TUTORIAL.md#the-dc-motor-example).
//
//   dc_motor [--scheme S] [--gamma G] [--controllers K] [--trials N] [--seed S] [--threads J]
//            [--quiet] [--set NAME=VALUE]... [--setting NAME=VALUE]... [--expect-success K]
// Prints, per controller, the critic's η, the mean t_up of its last 100 learning trials and its
// greedy t_up from rest at the test angle 5π/6; then one JSON line with the means (for scripts).
// Exit codes: rrl::cli's (0 done, 2 bad input, 1 a failed write), and 4 when the Jacobians
// disagree or, with --expect-success K, fewer than K controllers swing up greedily.

#include <limits>
#include <string>
#include <vector>

#include "dc_motor.h"
#include "rrl/cli/assignments.h"
#include "rrl/cli/format.h"
#include "rrl/cli/learn_flags.h"
#include "rrl/cli/program.h"
#include "rrl/cli/run_report.h"
#include "rrl/cli/validators.h"
#include "rrl/learn/controllers.h"

namespace {

struct Options {
  rrl::cli::LearnFlags learn{1000, 5, 1, 0, false};  // trials, controllers, seed, threads, quiet
  std::string scheme = "vg-robust";
  double gamma = 0.0;  // 0: the recipe's
  std::vector<std::string> set, setting;
  int expect_success = 0;
};

/// Learns the controllers, prints a row for each and the summary line; returns the number that
/// swing up greedily from the test angle.
int learn_and_test(const dc::DcMotorSwingUp& nominal, const Options& o) {
  const rrl::learn::Scheme scheme = rrl::learn::parse_scheme(o.scheme);
  dc::DcMotorSwingUp task = nominal;
  const double gamma = o.gamma > 0.0 ? o.gamma : dc::DcMotorRecipe::printed_gamma(scheme);
  task.set_gamma(gamma);
  const rrl::learn::LearnerSettings settings =
      rrl::cli::apply_settings(dc::DcMotorRecipe::default_settings(scheme), o.setting);
  rrl::cli::Progress progress("dc_motor " + o.scheme, 1L * o.learn.trials * o.learn.controllers,
                              o.learn.quiet);
  auto learned = rrl::learn::learn_controllers(task, dc::DcMotorRecipe::architecture(), settings,
                                               rrl::cli::learn_options(o.learn, progress));
  const rrl::cli::RunReport report(learned);
  report.print_diverged("dc_motor");
  std::string text = rrl::cli::formatted("%s (gamma = %g):\n  seed      eta  learn t_up  greedy t_up\n",
                                         o.scheme.c_str(), gamma);
  double eta = 0.0, sum_t_up = 0.0;
  int successes = 0;
  for (const int k : report.finished()) {
    auto& learner = *learned[k].learner;
    const auto greedy = rrl::learn::run_greedy_trial(learner, task.start_at(task.test_angle));
    const double t_up = rrl::cli::mean_of_last(learned[k].t_up, 100);
    eta = learner.critic_rate();
    sum_t_up += t_up;
    successes += greedy.trial.t_up > task.success_time;
    text += rrl::cli::formatted("  %4llu %8.3f %9.2f s %10.2f s\n",
                                static_cast<unsigned long long>(learned[k].seed), eta, t_up,
                                greedy.trial.t_up);
  }
  const int n = static_cast<int>(report.finished().size());
  const double mean = n > 0 ? sum_t_up / n : 0.0;  // a diverged controller learned nothing
  text += rrl::cli::formatted(
      "{\"scheme\": \"%s\", \"eta\": %.6g, \"mean_t_up_last_100\": %.4f, \"finished\": %d, "
      "\"controllers\": %d, \"greedy_successes\": %d}\n",
      o.scheme.c_str(), eta, mean * n / o.learn.controllers, n, o.learn.controllers, successes);
  rrl::cli::print_result(text);
  return successes;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Swing-up of a pendulum driven through a DC motor", "dc_motor"};
  Options o;
  rrl::cli::add_learn_flags(app, o.learn);
  app.add_option("--scheme", o.scheme, "vg-robust or vg-standard")
      ->check(CLI::IsMember({"vg-robust", "vg-standard"}))
      ->capture_default_str();
  app.add_option("--gamma", o.gamma, "γ of the robust scheme (default 0.5)")
      ->check(rrl::cli::positive_number());
  rrl::cli::add_set_flag(app, o.set);
  rrl::cli::add_setting_flag(app, o.setting);
  app.add_option("--expect-success", o.expect_success,
                 "exit 4 unless at least this many controllers swing up greedily from 5π/6")
      ->check(CLI::NonNegativeNumber);
  return rrl::cli::run(app, rrl::cli::arguments(argc, argv), [&] {
    dc::DcMotorSwingUp task;
    rrl::cli::apply_sets(task.plant, o.set);
    task.validate();
    const rrl::plant::JacobianCheck check = dc::check_plant(task.plant);
    rrl::cli::print_result("Jacobians through Jets against central differences: " +
                           check.summary() + "\n\n");
    if (!check.passed()) return 4;
    return learn_and_test(task, o) >= o.expect_success ? 0 : 4;
  });
}
