#pragma once
/// \file
/// `robust-rule`: what the plant linearised at its goal says about a robust scheme's γ and the
/// disturber's bound, before anything is learned (problem/linear_game.h): the linear game
/// (A, B1, B2, Q, R, τ), γ*, the rule's γ and w_max, the recipe's choices against them, and plain
/// hints where a choice cannot work (docs/TUTORIAL.md#12-choosing-the-disturbance-model-and-γ).
/// One JSON object on stdout (docs/FORMATS.md#robust-rule). The flags are
/// cli/robust_rule_program.h's.

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rrl/io/format.h"
#include "rrl/io/json.h"
#include "rrl/io/provenance.h"
#include "rrl/problem/linear_game.h"
#include "rrl/recipes/request.h"
#include "rrl/study/ending.h"

namespace rrl::study {

namespace internal {
inline nlohmann::json matrix_json(const Eigen::MatrixXd& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(row);
  }
  return rows;
}

/// The hints of the file comment for the task's γ (NaN: the task has none) and the rule.
template <class Task>
nlohmann::json robust_hints(const Task& task, double gamma, const problem::RobustRule& r) {
  nlohmann::json hints = nlohmann::json::array();
  if (gamma < r.gamma_star)
    hints.push_back(
        io::formatted("gamma %.4g is below gamma* %.4g: the linearised game has no "
                      "saddle point, the disturber wins near the goal",
                      gamma, r.gamma_star));
  for (size_t j = 0; j < r.w_hold.size(); ++j) {
    const double bound = problem::cost_bound(task.disturbance_cost[j]);
    if (std::isnan(r.w_max[j])) {  // the hold rule gives no bound here
      if (std::isinf(bound) && r.w_hold[j] == 0)
        hints.push_back(io::formatted(
            "disturbance %zu is unbounded and no bounded control holds a constant push of it at "
            "the goal: bound it (reward::ChannelCost) by a share of the actuator's authority on "
            "the state it acts on (examples/zoo/rules.h)",
            j));
    } else if (std::isinf(bound))
      hints.push_back(io::formatted(
          "disturbance %zu is unbounded while the controls saturate: where |dV/dx| is large it "
          "outpushes them (the controls hold %.4g at the goal); bound it (reward::ChannelCost, "
          "w_max = %.4g by the rule)",
          j, r.w_hold[j], r.w_max[j]));
    else if (r.push_over_hold[j] > 1)
      hints.push_back(
          io::formatted("disturbance %zu: w_max %.4g is more than the controls hold at "
                        "the goal (%.4g): lower it to about %.4g",
                        j, bound, r.w_hold[j], r.w_max[j]));
  }
  return hints;
}
}  // namespace internal

/// The study of the file comment for Recipe's task: the request's scheme, plant values and
/// settings; `arguments` recorded.
template <class Recipe>
int run_robust_rule(const recipes::LearningRequest& request,
                    const std::vector<std::string>& arguments) {
  using Task = typename Recipe::Problem;
  const Task task = recipes::make_task<Recipe>(request);
  const double tau = recipes::apply_settings(request, Recipe::default_settings(request.scheme)).tau;
  const problem::RobustRule r = problem::robust_rule(task, tau);
  const hinf::GameProblem& g = r.game;
  const double gamma = Task::kHasGamma ? task.gamma() : std::nan("");
  nlohmann::json out = {{"format", "rrl-robust-rule"},
                        {"version", 1},
                        {"task", Task::kName},
                        {"provenance", io::provenance(arguments)},
                        {"scheme", learn::scheme_name(request.scheme)},
                        {"parameters", io::parameters_to_json(task.plant)},
                        {"tau", tau},
                        {"A", internal::matrix_json(g.A)},
                        {"B1", internal::matrix_json(g.B1)},
                        {"B2", internal::matrix_json(g.B2)},
                        {"Q", internal::matrix_json(g.Q)},
                        {"R", internal::matrix_json(g.R)},
                        {"price_factor", r.price_factor},
                        {"gamma_margin", problem::kGammaMargin},
                        {"hold_fraction", problem::kHoldFraction}};
  out["gamma_star"] = Task::kHasGamma ? nlohmann::json(r.gamma_star) : nlohmann::json(nullptr);
  out["gamma_rule"] = Task::kHasGamma ? nlohmann::json(r.gamma) : nlohmann::json(nullptr);
  out["gamma_price"] = Task::kHasGamma ? nlohmann::json(r.gamma_price) : nlohmann::json(nullptr);
  out["disturber_share"] = problem::kDisturberShare;
  out["gamma"] = Task::kHasGamma ? io::inf_or_number(gamma) : nlohmann::json(nullptr);
  nlohmann::json w_max = nlohmann::json::array(), hold = w_max, rule = w_max;
  for (size_t j = 0; j < r.w_hold.size(); ++j) {
    w_max.push_back(io::inf_or_number(problem::cost_bound(task.disturbance_cost[j])));
    hold.push_back(io::inf_or_number(r.w_hold[j]));
    rule.push_back(std::isnan(r.w_max[j]) ? nlohmann::json(nullptr)
                                          : io::inf_or_number(r.w_max[j]));
  }
  out["w_max"] = w_max;
  out["w_hold"] = hold;
  out["w_max_rule"] = rule;
  out["hints"] = internal::robust_hints(task, Task::kHasGamma ? gamma : r.gamma_star, r);
  print_result(out.dump() + "\n");
  return 0;
}

}  // namespace rrl::study
