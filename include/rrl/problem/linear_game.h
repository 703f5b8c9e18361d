#pragma once
/// \file
/// A problem linearised at its goal as the linear-quadratic game of section 3.3, and the rules
/// that follow from it for a plant nobody tuned (docs/TUTORIAL.md#12-choosing-the-disturbance-
/// model-and-γ):
///   - γ*: below it the linearised game has no stabilising solution, whatever the input matrix
///     (a voltage that reaches the acceleration only through a current included);
///   - the hold: what the controls need to hold the goal against the largest constant
///     disturbance, against their bounds (the actuator's authority);
///   - the price: for a bounded disturber, the γ at which its full push (kUsefulPush · w_max)
///     costs it kDisturberShare of what the state reward loses at the test start, per second;
///   - the default γ = max(kGammaMargin γ*, the price) and bound w_max = kHoldFraction · (the
///     disturbance the actuator can hold), which a recipe of one's own plant uses when it gives
///     neither.

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "rrl/detect.h"
#include "rrl/hinf/game_riccati.h"
#include "rrl/plant/jacobian.h"
#include "rrl/plant/plant.h"

namespace rrl::problem {

/// γ ≥ kGammaMargin γ*: between the paper's pendulum choices, 0.25 = 1.12 γ* (value gradient)
/// and 0.45 = 2.01 γ* (actor-disturber-critic), γ* = √R = 0.2236 (docs/TUTORIAL.md#12).
inline constexpr double kGammaMargin = 1.5;
/// γ ≥ the price at which a push of kUsefulPush · w_max costs the disturber kDisturberShare of
/// the state reward's loss at the test start per second: on the DC-motor pendulum, where γ* says
/// 0.28, greedy successes rose from 3 to 8 of 10 seeds between γ = 0.28 and 1 (this price: 0.99;
/// docs/TUTORIAL.md#12 has the sweep).
inline constexpr double kDisturberShare = 0.5;
inline constexpr double kUsefulPush = 0.8;
/// w_max = kHoldFraction · w_hold: the disturber may push with a fifth of what the actuator can
/// hold at the goal, so the game stays winnable with the controls saturating
/// (docs/TUTORIAL.md#12).
inline constexpr double kHoldFraction = 0.2;

namespace linear_game_ops {
template <class T>
using Goal = decltype(std::declval<const T&>().goal());
template <class C>
using Maximum = decltype(std::declval<const C&>().maximum);
}  // namespace linear_game_ops

/// The task's goal state: its goal() if it has one, else start_at(0) (the swing-ups' upright
/// rest).
template <class Task>
plant::StateOf<typename Task::Plant> goal_state(const Task& task) {
  if constexpr (detected<linear_game_ops::Goal, Task>)
    return task.goal();
  else
    return task.start_at(0.0);
}

/// A cost's bound (+∞ for one without: reward::QuadraticCost).
template <class Cost>
double cost_bound(const Cost& c) {
  if constexpr (detected<linear_game_ops::Maximum, Cost>)
    return c.maximum;
  else
    return std::numeric_limits<double>::infinity();
}

/// Q = -½ ∇² state_reward at x, by central differences of step h (the reward is a double
/// function), symmetrised; entries below 1e-9 of the largest are taken as 0.
template <class Task>
Eigen::MatrixXd state_weight(const Task& task, const plant::StateOf<typename Task::Plant>& x,
                             double h = 1e-4) {
  const int n = static_cast<int>(x.size());
  Eigen::MatrixXd Q(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      auto at = [&](double di, double dj) {
        auto y = x;
        y[i] += di;
        y[j] += dj;
        return task.state_reward(y);
      };
      Q(i, j) = -0.5 * (at(h, h) - at(h, -h) - at(-h, h) + at(-h, -h)) / (4 * h * h);
    }
  Q = 0.5 * (Q + Q.transpose()).eval();
  const double scale = Q.cwiseAbs().maxCoeff();
  for (int k = 0; k < Q.size(); ++k)
    if (std::abs(Q.data()[k]) < 1e-9 * scale) Q.data()[k] = 0.0;
  return Q;
}

/// The task linearised at its goal with u = w = 0: A, B1 = ∂f/∂u, Q from the state reward, R =
/// S''(0)/2 of each control cost, discount τ; B2's column j is ∂f/∂w_j / γ_j with γ_j² =
/// Ω_j''(0)/2 the channel's price now, so that `gamma` = 1 is the task as it is and γ* of this
/// game is the factor by which every disturbance price γ_j could shrink before the game breaks.
template <class Task>
hinf::GameProblem linear_game(const Task& task, double tau) {
  using Plant = typename Task::Plant;
  const auto x = goal_state(task);
  const auto J = plant::plant_jacobians(task.plant, x, plant::ControlOf<Plant>::Zero(),
                                        plant::DisturbanceOf<Plant>::Zero());
  hinf::GameProblem g;
  g.A = J.dfdx;
  g.B1 = J.dfdu;
  g.B2 = J.dfdw;
  g.Q = state_weight(task, x);
  g.R = Eigen::MatrixXd::Zero(Plant::kControls, Plant::kControls);
  for (int i = 0; i < Plant::kControls; ++i) g.R(i, i) = 0.5 * task.control_cost[i].curvature();
  for (int j = 0; j < Plant::kDisturbances; ++j)
    g.B2.col(j) /= std::sqrt(0.5 * task.disturbance_cost[j].curvature());
  g.gamma = 1.0;
  g.tau = tau;
  return g;
}

/// What the linearised game says about a task (robust_rule).
struct RobustRule {
  hinf::GameProblem game;     ///< linear_game of the task with every disturbance priced at γ = 1
  double price_factor = 0.0;  ///< γ* of linear_game: how far the disturbance prices may shrink
  double gamma_star = 0.0;    ///< a task with a γ: γ* = γ · price_factor
  double gamma_price = 0.0;   ///< the price rule's γ over the bounded disturbances (0: none)
  double gamma = 0.0;         ///< max(kGammaMargin γ*, gamma_price) (a task with a γ)
  /// Per disturbance: the largest |u_i| / u_i^max that holding the goal against a constant
  /// push w_j = 1 (in w_j's units) needs; 0 when the controls are unbounded, +∞ when no control
  /// holds it.
  std::vector<double> control_per_unit;
  /// Per disturbance: the largest constant push the bounded controls can hold at the goal
  /// (+∞ when they are unbounded or the hold needs none, 0 when no static hold exists).
  std::vector<double> w_hold;
  /// kHoldFraction · w_hold where w_hold is finite and positive; NaN where the rule gives no
  /// bound (w_hold 0 or +∞).
  std::vector<double> w_max;
  /// Per disturbance: its bound now over w_hold (> 1: the disturber can push the plant off the
  /// goal; +∞ for an unbounded disturbance; 0 when w_hold is +∞, NaN when it is 0).
  std::vector<double> push_over_hold;
};

namespace internal {
/// The controls that hold the goal against a constant w = e_j: the least-squares (x_free, u) of
/// A x + B1 u = -B2 e_j with the `fixed` components held at 0, the other states (speeds,
/// currents, a motor's angle) free; empty when the equations have no exact solution (relative
/// residual > 1e-9: the cart-pole's push on the cart needs the pole to lean).
inline Eigen::VectorXd holding_controls(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B1,
                                        const Eigen::VectorXd& b2, const std::vector<bool>& fixed) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B1.cols());
  std::vector<int> free;
  for (int i = 0; i < n; ++i)
    if (!fixed[i]) free.push_back(i);
  Eigen::MatrixXd M(n, free.size() + m);
  for (size_t k = 0; k < free.size(); ++k) M.col(k) = A.col(free[k]);
  M.rightCols(m) = B1;
  const Eigen::VectorXd z = M.completeOrthogonalDecomposition().solve(-b2);
  if ((M * z + b2).norm() > 1e-9 * (b2.norm() + 1e-300)) return {};
  return z.tail(m);
}
}  // namespace internal

/// The price rule's γ for a bounded disturbance channel `cost` (its form and bound; its weight is
/// ignored) of a task whose state reward loses `loss` at its test start; 0 when unbounded.
template <class Cost>
double price_gamma(const Cost& cost, double loss) {
  const double bound = cost_bound(cost);
  if (!std::isfinite(bound) || !(loss > 0)) return 0.0;
  Cost unit = cost;
  unit.weight = 1.0;
  return std::sqrt(kDisturberShare * loss / unit.cost(kUsefulPush * bound));
}

/// The rule of the file comment for `task` (its plant and costs as they are) and discount τ.
/// The hold keeps the goal's coordinate Task::kAngle (the one the tests start away from) at the
/// goal and lets every other state settle (a motor's angle behind a spring, a current). Throws
/// std::runtime_error when the linearised game has no γ* (the controls cannot stabilise the
/// goal).
template <class Task>
RobustRule robust_rule(const Task& task, double tau) {
  using Plant = typename Task::Plant;
  Task priced = task;
  if constexpr (Task::kHasGamma) priced.set_gamma(1.0);
  RobustRule r;
  r.game = linear_game(priced, tau);
  const hinf::GameProblem& g = r.game;
  r.price_factor = hinf::critical_gamma(g);
  if constexpr (Task::kHasGamma) {
    const double loss =
        task.state_reward(goal_state(task)) - task.state_reward(task.start_at(task.test_angle));
    for (const auto& d : task.disturbance_cost)
      r.gamma_price = std::max(r.gamma_price, price_gamma(d, loss));
    r.gamma_star = r.price_factor;
    r.gamma = std::max(kGammaMargin * r.gamma_star, r.gamma_price);
  }
  std::vector<bool> fixed(Plant::kStates, false);
  fixed[Task::kAngle] = true;
  const auto J =
      plant::plant_jacobians(task.plant, goal_state(task), plant::ControlOf<Plant>::Zero(),
                             plant::DisturbanceOf<Plant>::Zero());
  for (int j = 0; j < Plant::kDisturbances; ++j) {
    const Eigen::VectorXd u = internal::holding_controls(g.A, g.B1, J.dfdw.col(j), fixed);
    double per_unit = u.size() ? 0.0 : std::numeric_limits<double>::infinity();
    for (int i = 0; i < u.size(); ++i)
      per_unit = std::max(per_unit, std::abs(u[i]) / cost_bound(task.control_cost[i]));
    const double hold = per_unit > 0 ? 1.0 / per_unit : std::numeric_limits<double>::infinity();
    // The rule bounds w only where a bounded control holds a finite push: none where no static
    // hold exists (an unactuated joint's push, held only by moving the arm) or where the hold
    // takes no control (the free states absorb it, as a beam tilting under a ball).
    const bool rule = hold > 0 && std::isfinite(hold);
    r.control_per_unit.push_back(per_unit);
    r.w_hold.push_back(hold);
    r.w_max.push_back(rule ? kHoldFraction * hold : std::nan(""));
    r.push_over_hold.push_back(rule       ? cost_bound(task.disturbance_cost[j]) / hold
                               : hold > 0 ? 0.0
                                          : std::nan(""));
  }
  return r;
}

}  // namespace rrl::problem
