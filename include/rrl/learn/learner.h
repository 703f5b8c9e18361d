#pragma once
/// \file
/// Continuous-time TD learning with eligibility traces (3.7-3.10, after Doya 2000), and the four
/// learning schemes of the paper over any task, plant and linear-in-parameters approximators:
///   - actor-disturber-critic (3.11-3.14, 4.6, 4.7) and its standard counterpart, actor-critic;
///   - the value-gradient robust policy (3.20, 3.21, 4.8-4.11, D.5, D.6) with an online-learned
///     dynamics model for the input gain (4.3-4.5, D.7-D.9), and its standard counterpart.
///
/// Discretisation (NOTES.md, Doya 2000): the plant by RK4, the learning dynamics by Euler, both
/// with Δt. For the transition x_k → x_{k+1} under (u_k, w_k) with augmented reward q_k:
///   δ_k = q_k - V(x_{k+1})/τ + (V(x_{k+1}) - V(x_k))/Δt          (3.7)
///   e ← (1 - Δt/κ) e + Δt ∂V(x_k)/∂v                              (3.10)
///   v ← v + Δt η δ_k e                                              (3.9)
///   v^u ← v^u + Δt η_u δ_k n^u_k ∂A_u(x_k)/∂v^u                    (3.13)
///   v^w ← v^w - Δt η_w δ_k n^w_k ∂A_w(x_k)/∂v^w                    (3.14)
///   v^M ← v^M + Δt η_M (ẋ_k - ∂f/∂w w_k - f̂(x_k, u_k)) ∂f̂/∂v^M     (D.8)
/// with ẋ_k measured as (x_{k+1} - x_k)/Δt, what a learner on a real plant would see. Both values
/// in δ_k use the current weights. Traces and noise are reset to zero at the start of a trial.
///
/// Failure (task.failed): the state is frozen where it failed and, for task.terminal_duration,
/// the critic keeps learning from q = task.terminal_reward with V̇ = 0 (NOTES.md: "the learner
/// keeps receiving r = -2 for 0.5 s"); then the trial ends.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rrl/approx/features.h"
#include "rrl/autodiff.h"
#include "rrl/learn/noise.h"
#include "rrl/learn/settings.h"
#include "rrl/learn/trace.h"
#include "rrl/plant/jacobian.h"
#include "rrl/plant/rk4.h"

namespace rrl {

/// A learning run produced NaN or Inf, or a state that blew up.
class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What one trial did.
struct TrialResult {
  double t_up = 0.0;         ///< time with task.up(x) [s]
  double duration = 0.0;     ///< simulated time before the end or the failure [s]
  bool failed = false;       ///< ended by task.failed
  double mean_abs_td = 0.0;  ///< mean |δ| over the learning steps (0 when not learning)
};

/// How a trial runs.
enum class Mode {
  kLearn,   ///< exploration noise, disturber active (robust schemes), every update on
  kGreedy,  ///< greedy policy, no noise, no disturber, no learning (evaluation)
};

/// One learner: critic, optional actor and disturber, optional dynamics model, over a task.
/// `Critic`, `Actor` and `Model` meet the approximator concept of approx/features.h; the actor
/// and disturber take the state, the model takes (x, u) and predicts ẋ - ∂f/∂w w.
template <class Task, class Critic, class Actor = Critic, class Model = Critic>
class Learner {
 public:
  using Plant = typename Task::Plant;
  static constexpr int n = Plant::kStates, m = Plant::kControls, l = Plant::kDisturbances;
  using State = StateOf<Plant>;
  using Control = ControlOf<Plant>;
  using Disturbance = DisturbanceOf<Plant>;
  /// Called after every simulated step with (t, x, u, w) when given to run_trial.
  using Observer = std::function<void(double, const State&, const Control&, const Disturbance&)>;

  /// `actor` needs m outputs, `disturber` l outputs, `model` n + m inputs and n outputs; the
  /// ones a scheme does not use may be std::nullopt.
  Learner(Task task, LearnerSettings settings, Critic critic, std::optional<Actor> actor,
          std::optional<Actor> disturber, std::optional<Model> model, std::uint64_t seed)
      : task_(std::move(task)),
        environment_(task_.plant),
        s_(validated(settings, task_)),
        critic_(std::move(critic)),
        actor_(std::move(actor)),
        disturber_(std::move(disturber)),
        model_(std::move(model)),
        rng_(seed),
        noise_u_(s_.dt, s_.tau_n),
        noise_w_(s_.dt, s_.tau_n),
        trace_(critic_.size(), 1.0 - s_.dt / s_.kappa, s_.dt) {
    if (critic_.dims() != n || critic_.outputs() != 1)
      throw std::invalid_argument("critic must take the state and have one output");
    const bool model_free = !is_value_gradient(s_.scheme);
    if (model_free && (!actor_ || actor_->dims() != n || actor_->outputs() != m))
      throw std::invalid_argument("actor must take the state and have one output per control");
    if (s_.scheme == Scheme::kActorDisturberCritic &&
        (!disturber_ || disturber_->dims() != n || disturber_->outputs() != l))
      throw std::invalid_argument(
          "disturber must take the state and have one output per disturbance");
    if (is_value_gradient(s_.scheme) && s_.input_gain == InputGain::kLearnedModel &&
        (!model_ || model_->dims() != n + m || model_->outputs() != n))
      throw std::invalid_argument("model must take (x, u) and predict every state derivative");
    phi_ = critic_.make_features();
    phi_next_ = critic_.make_features();
    // ∂V/∂x is read only through critic_at (weighted_sums), so the critic may store ∂φ/∂x
    // factored: the same numbers, a fraction of the memory traffic.
    phi_.factored_gradient = phi_next_.factored_gradient = true;
    // An actor or disturber on the critic's grid and window reads the critic's features at x
    // instead of computing its own (every task here).
    actor_shares_ = actor_ && shares_features(critic_, *actor_);
    disturber_shares_ = disturber_ && shares_features(critic_, *disturber_);
    if (actor_) psi_u_ = actor_->make_features();
    if (disturber_) psi_w_ = disturber_->make_features();
    if (model_) chi_ = model_->make_features();
  }

  /// The task the learner was built for. Its plant is the learner's knowledge of the plant:
  /// the exact input gain (InputGain::kExact) and the disturbance gain ∂f/∂w come from it.
  const Task& task() const { return task_; }
  Task& task() { return task_; }
  /// The plant that is simulated: task().plant unless changed. Changing it (a heavier
  /// pendulum, Fig. 7, Table 1) tests the learned controller on another plant without telling
  /// the controller, as a physical change would.
  const Plant& environment() const { return environment_; }
  Plant& environment() { return environment_; }
  const LearnerSettings& settings() const { return s_; }
  const Critic& critic() const { return critic_; }
  Critic& critic() { return critic_; }
  const std::optional<Actor>& actor() const { return actor_; }
  std::optional<Actor>& actor() { return actor_; }
  const std::optional<Actor>& disturber() const { return disturber_; }
  std::optional<Actor>& disturber() { return disturber_; }
  const std::optional<Model>& model() const { return model_; }
  std::optional<Model>& model() { return model_; }

  /// The input gain ∂f/∂u the value-gradient policy uses at x: the model's (D.9) or the plant's.
  Eigen::Matrix<double, n, m> input_gain(const State& x) const {
    if (s_.input_gain == InputGain::kExact || !model_) return plant_gains(x).dfdu;
    return model_input_gain(x);
  }

  /// ∂f̂/∂u at (x, u = 0) of the learned model, through Jets (D.9). The learning loop gets the
  /// same derivative from the model's feature gradient (model_input_gain_from_features), which
  /// shares the state axes' activations with the model update; tests/learner_test.cc checks that
  /// the two agree.
  Eigen::Matrix<double, n, m> model_input_gain(const State& x) const {
    Eigen::Matrix<double, n, m> gain;
    const double zero[m > 0 ? m : 1] = {};
    evaluate_jacobian<m, n>(ModelInControl{&*model_, &x}, zero, nullptr, &gain);
    return gain;
  }

  /// ∂f̂/∂u at (x, u = 0) as Σ_k W_k ∂b_k/∂u from the model's double feature gradient (D.9):
  /// what the learning loop uses. The features at (x, 0) stay in the learner for the model
  /// update of the same step, which then recomputes only the control axes.
  Eigen::Matrix<double, n, m> model_input_gain_from_features(const State& x) {
    double in[n + m];
    for (int i = 0; i < n; ++i) in[i] = x[i];
    for (int i = 0; i < m; ++i) in[n + i] = 0.0;
    model_->features(in, &chi_, true);
    chi_state_ = x;
    Eigen::Matrix<double, n, m> gain = Eigen::Matrix<double, n, m>::Zero();
    const double* weights = model_->weights().data();  // n × K column-major
    for (int j = 0; j < chi_.active; ++j) {
      const double* g = &chi_.db[static_cast<size_t>(j) * (n + m) + n];
      const double* wk = weights + static_cast<size_t>(chi_.index[j]) * n;
      for (int o = 0; o < n; ++o)
        for (int i = 0; i < m; ++i) gain(o, i) += wk[o] * g[i];
    }
    return gain;
  }

  /// The greedy control and the scheme's worst disturbance at x, without noise (3.20, 3.21 or
  /// 3.11, 3.12); the disturbance is 0 for the standard schemes.
  std::pair<Control, Disturbance> greedy_action(const State& x) {
    critic_.features(x.data(), &phi_, needs_value_gradient());
    critic_at(phi_, needs_value_gradient() ? grad_ : nullptr);
    Control u;
    Disturbance w;
    act(x, true, &u, &w, Eigen::Matrix<double, m, 1>::Zero(), Eigen::Matrix<double, l, 1>::Zero());
    return {u, w};
  }
  /// ∂V/∂x at x (what the value-gradient policies of 3.20 and 3.21 read).
  State value_gradient(const State& x) {
    critic_.features(x.data(), &phi_);
    State gradient;
    critic_at(phi_, gradient.data());
    return gradient;
  }
  /// V(x).
  double value(const State& x) {
    critic_.features(x.data(), &phi_, false);
    return critic_.value(phi_);
  }

  /// Runs one trial from x0 for task.trial_duration. `trial` numbers the trial in errors. The
  /// trial also ends (not failed) once t_up exceeds `stop_after_t_up`: a test that only asks
  /// whether t_up > the success time is decided then.
  TrialResult run_trial(const State& x0, Mode mode, int trial = 0, const Observer& observer = {},
                        double stop_after_t_up = std::numeric_limits<double>::infinity()) {
    const bool learn = mode == Mode::kLearn;
    const double dt = s_.dt;
    const int steps = step_count(task_.trial_duration, "trial_duration");
    if (!(x0.cwiseAbs().maxCoeff() <= s_.state_bound))
      throw std::invalid_argument("initial state must be finite and within ±state_bound");
    trace_.reset();
    noise_u_.reset();
    noise_w_.reset();
    State x = x0;
    const bool with_gradient = needs_value_gradient();
    critic_.features(x.data(), &phi_, with_gradient);
    TrialResult result;
    double sum_abs_td = 0.0;
    int learn_steps = 0;
    int up_steps = 0;
    for (int k = 0; k < steps; ++k) {
      // V(x_k), and ∂V/∂x for the value-gradient policy, with the weights as updated so far.
      const double v = critic_at(phi_, with_gradient ? grad_ : nullptr);
      Control u;
      Disturbance w;
      Eigen::Matrix<double, m, 1> nu;
      Eigen::Matrix<double, l, 1> nw;
      if (learn) {
        const double su =
            s_.modulate_noise ? control_noise_scale(s_.sigma_u, v, s_.v0, s_.v1) : s_.sigma_u;
        const double sw =
            s_.modulate_noise ? disturbance_noise_scale(s_.sigma_w, v, s_.v0, s_.v1) : s_.sigma_w;
        noise_u_.step(su, rng_);
        noise_w_.step(sw, rng_);
      }
      for (int i = 0; i < m; ++i) nu[i] = learn ? noise_u_[i] : 0.0;
      for (int j = 0; j < l; ++j) nw[j] = learn ? noise_w_[j] : 0.0;
      act(x, learn, &u, &w, nu, nw);
      // Augmented reward (3.3, 3.15): L(x) - Σ S_i(u_i) + Σ Ω_j(w_j). The value-gradient critic
      // is charged for the greedy actions, without their exploration noise (see
      // LearnerSettings::charge_noise).
      const bool noise_free = is_value_gradient(s_.scheme) && !s_.charge_noise;
      const Control& u_cost = noise_free ? u_greedy_ : u;
      const Disturbance& w_cost = noise_free ? w_greedy_ : w;
      double q = task_.state_reward(x);
      for (int i = 0; i < m; ++i) q -= task_.control_cost[i].cost(u_cost[i]);
      if (learn && is_robust(s_.scheme))
        for (int j = 0; j < l; ++j) q += task_.disturbance_cost[j].cost(w_cost[j]);
      const State next = rk4_step(environment_, x, u, w, dt);
      if (!(next.cwiseAbs().maxCoeff() <= s_.state_bound) || !std::isfinite(q))
        diverged(trial, k, "the state left ±state_bound or the reward became non-finite", learn);
      if (observer) observer((k + 1) * dt, next, u, w);
      if (learn) {
        if (model_ && is_value_gradient(s_.scheme)) learn_model(x, next, u, w);
        critic_.features(next.data(), &phi_next_, with_gradient);
        const double v_next = critic_value(phi_next_);
        const double td = q - v_next / s_.tau + (v_next - v) / dt;  // (3.7)
        if (!std::isfinite(td)) diverged(trial, k, "the TD error became non-finite");
        sum_abs_td += std::abs(td);
        ++learn_steps;
        update_critic(phi_, td);
        if (!is_value_gradient(s_.scheme)) {
          // (3.13, 3.14) correlate δ with the perturbation of the actor's output A(x) before
          // s_u. With the noise on the action that is s_u⁻¹(u) - A(x), not the action noise.
          if (s_.noise == NoisePlacement::kOnAction) {
            for (int i = 0; i < m; ++i)
              nu[i] = actor_input_u(i, u[i]) - actor_->value(actor_features(), i);
            if (s_.scheme == Scheme::kActorDisturberCritic)
              for (int j = 0; j < l; ++j)
                nw[j] = actor_input_w(j, w[j]) - disturber_->value(disturber_features(), j);
          }
          update_actors(td, nu, nw);
        }
        std::swap(phi_, phi_next_);
      } else {
        critic_.features(next.data(), &phi_, with_gradient);
      }
      x = next;
      result.duration = (k + 1) * dt;
      if (task_.up(x)) ++up_steps;
      result.t_up = up_steps * dt;
      if (result.t_up > stop_after_t_up) break;
      if (task_.failed(x)) {
        result.failed = true;
        if (learn) {
          // Terminal phase: x frozen, q = terminal reward, V̇ = 0.
          const int terminal = step_count(task_.terminal_duration, "terminal_duration");
          for (int t = 0; t < terminal; ++t) {
            const double td = task_.terminal_reward - critic_value(phi_) / s_.tau;
            update_critic(phi_, td);
          }
          trace_.fold(critic_.weights());
          if (!critic_.weights().allFinite())
            diverged(trial, k, "the critic weights became non-finite");
        }
        break;
      }
    }
    trace_.fold(critic_.weights());
    if (learn && !critic_.weights().allFinite())
      diverged(trial, steps, "the critic weights became non-finite");
    result.mean_abs_td = learn_steps ? sum_abs_td / learn_steps : 0.0;
    return result;
  }

  /// ∂/∂x of the greedy closed loop ẋ = f(x, u*(x), 0) at x, in the simulated plant
  /// (environment()), with u*(x) the greedy control of greedy_action(): no noise, no disturber.
  /// Its eigenvalues are the closed loop's poles at an equilibrium, e.g. whether a controller
  /// pumps energy into the pole at rest at the bottom or holds it upright.
  ///   J = ∂f/∂x + ∂f/∂u ∂u*/∂x,
  /// ∂f/∂x and ∂f/∂u by Jets (plant_jacobians; a Coulomb friction term sign(v) contributes 0, its
  /// derivative away from v = 0), ∂u*/∂x by central differences with step h·max(1, |x_i|): u*
  /// depends on ∂V/∂x, so its derivative needs second derivatives of V.
  Eigen::Matrix<double, n, n> closed_loop_jacobian(const State& x, double h = 1e-5) {
    if (!(h > 0.0 && std::isfinite(h)))
      throw std::invalid_argument("closed_loop_jacobian: the step must be finite and > 0");
    const Control u = greedy_action(x).first;
    const auto plant = plant_jacobians(environment_, x, u, Disturbance::Zero());
    Eigen::Matrix<double, m, n> du;
    for (int i = 0; i < n; ++i) {
      const double step = h * std::max(1.0, std::abs(x[i]));
      State plus = x, minus = x;
      plus[i] += step;
      minus[i] -= step;
      du.col(i) = (greedy_action(plus).first - greedy_action(minus).first) / (plus[i] - minus[i]);
    }
    return plant.dfdx + plant.dfdu * du;
  }

  /// The random-number engine (for initial states drawn by the caller).
  std::mt19937_64& rng() { return rng_; }

 private:
  // The model seen as a map u -> f̂(x, u) for a fixed x, for evaluate_jacobian (D.9).
  struct ModelInControl {
    const Model* model;
    const State* x;
    template <class T>
    void operator()(const T* u, T* out) const {
      T in[n + m];
      for (int i = 0; i < n; ++i) in[i] = T((*x)[i]);
      for (int i = 0; i < m; ++i) in[n + i] = u[i];
      model->evaluate(static_cast<const T*>(in), out);
    }
  };

  PlantJacobians<Plant> plant_gains(const State& x) const {
    return plant_jacobians(task_.plant, x, Control::Zero(), Disturbance::Zero());
  }

  // Before the trace is built from κ and dt: the rules the controller reader applies too.
  static LearnerSettings validated(const LearnerSettings& settings, const Task& task) {
    settings.validate();
    check_step_counts(task, settings, "settings");
    return settings;
  }

  // round(duration / Δt) steps; throws std::invalid_argument when the duration is negative,
  // not finite, or more than kMaxSteps steps long (an int would overflow).
  int step_count(double duration, const char* name) const {
    const double steps = std::round(duration / s_.dt);
    if (!(std::isfinite(duration) && duration >= 0.0 && steps <= kMaxSteps))
      throw std::invalid_argument(std::string("task ") + name +
                                  " must be finite, >= 0 and at most " + std::to_string(kMaxSteps) +
                                  " steps of dt");
    return static_cast<int>(steps);
  }
  static constexpr int kMaxSteps = 1000000000;

  // `learning`: whether the trial learned (else it is a greedy trial, which learns nothing).
  [[noreturn]] void diverged(int trial, int step, const char* what, bool learning = true) const {
    std::ostringstream msg;
    if (learning)
      msg << "learning diverged: " << what << " in trial " << trial << " at step " << step;
    else
      msg << "the greedy trial diverged: " << what << " at step " << step;
    msg << " (t = " << step * s_.dt << " s)";
    throw DivergenceError(msg.str());
  }

  // The control and disturbance at x, whose critic features are in phi_ and value gradient in
  // grad_, with noise nu, nw (zero in greedy mode). `disturb`: whether the scheme's disturber
  // acts. Fills gains_ with the plant's gains at x when the scheme needs them.
  void act(const State& x, bool disturb, Control* u, Disturbance* w,
           const Eigen::Matrix<double, m, 1>& nu, const Eigen::Matrix<double, l, 1>& nw) {
    const bool robust = disturb && is_robust(s_.scheme);
    if (is_value_gradient(s_.scheme)) {
      gains_ = plant_gains(x);
      const Eigen::Map<const Eigen::Matrix<double, n, 1>> dv(grad_);
      const Eigen::Matrix<double, n, m> gu = (s_.input_gain == InputGain::kExact || !model_)
                                                 ? gains_.dfdu
                                                 : model_input_gain_from_features(x);
      for (int i = 0; i < m; ++i) u_greedy_[i] = task_.control_cost[i].greedy(gu.col(i).dot(dv));
      for (int j = 0; j < l; ++j)
        w_greedy_[j] = robust ? task_.disturbance_cost[j].greedy(-gains_.dfdw.col(j).dot(dv)) : 0.0;
      for (int i = 0; i < m; ++i)  // (3.18, 3.20, D.5)
        (*u)[i] = task_.control_cost[i].admissible(
            with_noise(gu.col(i).dot(dv), nu[i], task_.control_cost[i].curvature(),
                       [&](double z) { return task_.control_cost[i].greedy(z); }));
      for (int j = 0; j < l; ++j)  // (3.19, 3.21, D.6)
        (*w)[j] =
            robust ? task_.disturbance_cost[j].admissible(with_noise(
                         -gains_.dfdw.col(j).dot(dv), nw[j], task_.disturbance_cost[j].curvature(),
                         [&](double z) { return task_.disturbance_cost[j].greedy(z); }))
                   : 0.0;
    } else {
      if (!actor_shares_) actor_->features(x.data(), &psi_u_, false);
      for (int i = 0; i < m; ++i)  // (3.11, D.3)
        (*u)[i] = task_.control_cost[i].admissible(
            with_noise(actor_->value(actor_features(), i), nu[i], actor_curvature_u(i),
                       [&](double z) { return actor_output_u(i, z); }));
      if (robust && !disturber_shares_) disturber_->features(x.data(), &psi_w_, false);
      for (int j = 0; j < l; ++j)  // (3.12, D.4)
        (*w)[j] = robust
                      ? task_.disturbance_cost[j].admissible(with_noise(
                            disturber_->value(disturber_features(), j), nw[j], actor_curvature_w(j),
                            [&](double z) { return actor_output_w(j, z); }))
                      : 0.0;
    }
  }

  // s(z + n) or s(z + k n) with k = S''(0) (1 for identity outputs), as settings().noise says.
  template <class Output>
  double with_noise(double z, double noise, double curvature, const Output& s) const {
    return s_.noise == NoisePlacement::kInsideOutput ? s(z + noise) : s(z + curvature * noise);
  }

  // s_u⁻¹ and s_w⁻¹: the cost derivative S' (Ω') for greedy-inverse outputs, else identity.
  double actor_input_u(int i, double a) const {
    return s_.actor_output == ActorOutput::kIdentity ? a : task_.control_cost[i].derivative(a);
  }
  double actor_input_w(int j, double a) const {
    return s_.actor_output == ActorOutput::kIdentity ? a : task_.disturbance_cost[j].derivative(a);
  }

  // The inverse slope at 0 of the actor's and the disturber's output functions.
  double actor_curvature_u(int i) const {
    return s_.actor_output == ActorOutput::kIdentity ? 1.0 : task_.control_cost[i].curvature();
  }
  double actor_curvature_w(int j) const {
    return s_.actor_output == ActorOutput::kIdentity ? 1.0 : task_.disturbance_cost[j].curvature();
  }

  double actor_output_u(int i, double z) const {
    return s_.actor_output == ActorOutput::kIdentity ? z : task_.control_cost[i].greedy(z);
  }
  double actor_output_w(int j, double z) const {
    return s_.actor_output == ActorOutput::kIdentity ? z : task_.disturbance_cost[j].greedy(z);
  }

  // (3.9, 3.10) through the lazy trace: O(active features).
  void update_critic(const Features& phi, double td) {
    trace_.step(phi, s_.dt * s_.eta * td, critic_.weights());
  }

  // V with the weights as updated so far in this trial (rows = 1: contiguous).
  double critic_value(const Features& f) const {
    return trace_.dot(critic_.weights().data(), f, f.b.data(), 1);
  }
  // V, and ∂V/∂x into grad unless it is null, the same way. One pass: each effective weight is
  // read once for both.
  double critic_at(const Features& f, double* grad) const {
    if (!grad) return critic_value(f);
    const double* folded = critic_.weights().data();
    return weighted_sums<n>(
        f, n, [&](int k) { return trace_.weight_of(folded, k); }, grad);
  }
  // Only the value-gradient policies (3.20, 3.21) read ∂V/∂x.
  bool needs_value_gradient() const { return is_value_gradient(s_.scheme); }

  // Actor and disturber updates (3.13, 3.14) with the features of the transition's state.
  void update_actors(double td, const Eigen::Matrix<double, m, 1>& nu,
                     const Eigen::Matrix<double, l, 1>& nw) {
    for (int i = 0; i < m; ++i) {
      const double gain = s_.dt * s_.eta_u * td * nu[i];
      const Features& psi = actor_features();
      for (int j = 0; j < psi.active; ++j) actor_->weights()(i, psi.index[j]) += gain * psi.b[j];
    }
    if (s_.scheme == Scheme::kActorDisturberCritic) {
      for (int k = 0; k < l; ++k) {
        const double gain = -s_.dt * s_.eta_w * td * nw[k];
        const Features& psi = disturber_features();
        for (int j = 0; j < psi.active; ++j)
          disturber_->weights()(k, psi.index[j]) += gain * psi.b[j];
      }
    }
  }

  void learn_model(const State& x, const State& next, const Control& u, const Disturbance& w) {
    double in[n + m];
    for (int i = 0; i < n; ++i) in[i] = x[i];
    for (int i = 0; i < m; ++i) in[n + i] = u[i];
    // act() left the features at (x, 0) in chi_ when it used the model's gain: only the
    // control axes change.
    const bool same_state = s_.input_gain == InputGain::kLearnedModel && chi_state_ == x;
    model_->features(in, &chi_, false, same_state ? n : 0);
    const State measured = (next - x) / s_.dt;
    const State target = measured - gains_.dfdw * w;  // ẋ - ∂f/∂w w   (4.3, D.7)
    // (D.8) integrated exactly over the step with the features held: along φ the error decays
    // as exp(-η_M |φ|² t), so the step is (1 - exp(-η_M Δt |φ|²))/|φ|² instead of Euler's η_M Δt.
    // For NGnet features (|φ|² ≤ 1) the two differ by less than 5%; for the unbounded features
    // of the linear model (4.5) Euler is unstable once η_M Δt |φ|² > 2, i.e. |u| > 4.5 with the
    // paper's η_M = 10 (seen: the linear value-gradient run diverged within 0.13 s).
    double norm2 = 0.0;
    for (int j = 0; j < chi_.active; ++j) norm2 += chi_.b[j] * chi_.b[j];
    const double a = s_.eta_model * s_.dt * norm2;
    const double step = a > 1e-12 ? -std::expm1(-a) / norm2 : s_.eta_model * s_.dt;
    // All n outputs in one pass for the values and one for the update: the weights are
    // n × K column-major, so the n weights of a feature are adjacent.
    double* weights = model_->weights().data();
    double predicted[n] = {};
    for (int j = 0; j < chi_.active; ++j) {
      const double* wk = weights + static_cast<size_t>(chi_.index[j]) * n;
      for (int o = 0; o < n; ++o) predicted[o] += wk[o] * chi_.b[j];
    }
    double gain[n];
    for (int o = 0; o < n; ++o) gain[o] = step * (target[o] - predicted[o]);
    for (int j = 0; j < chi_.active; ++j) {
      double* wk = weights + static_cast<size_t>(chi_.index[j]) * n;
      for (int o = 0; o < n; ++o) wk[o] += gain[o] * chi_.b[j];
    }
  }

  Task task_;
  Plant environment_;
  LearnerSettings s_;
  Critic critic_;
  std::optional<Actor> actor_, disturber_;
  std::optional<Model> model_;
  std::mt19937_64 rng_;
  FilteredNoise<m> noise_u_;
  FilteredNoise<l> noise_w_;
  LazyTdTrace trace_;
  Features phi_, phi_next_, psi_u_, psi_w_, chi_;
  bool actor_shares_ = false, disturber_shares_ = false;
  // The actor's and disturber's features at the current state x (phi_ holds the critic's).
  const Features& actor_features() const { return actor_shares_ ? phi_ : psi_u_; }
  const Features& disturber_features() const { return disturber_shares_ ? phi_ : psi_w_; }
  PlantJacobians<Plant> gains_;  // the plant's gains at the current state (value gradient)
  double grad_[n] = {};          // ∂V/∂x at the current state (value gradient)
  State chi_state_ = State::Constant(std::numeric_limits<double>::quiet_NaN());
  Control u_greedy_ = Control::Zero();  // value gradient: the action without noise
  Disturbance w_greedy_ = Disturbance::Zero();
};

}  // namespace rrl
