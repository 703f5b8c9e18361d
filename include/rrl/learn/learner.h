#pragma once
/// \file
/// A learner of the paper's four schemes over any problem, plant and linear-in-parameters
/// approximators, composed of parts with one job each:
///   - the TD critic (critic.h: 3.7-3.10),
///   - the policy of the scheme's family, chosen once when the learner is made (Policy, a
///     variant): actor-disturber (actor_disturber.h: 3.11-3.14, the actor-disturber-critic and
///     the actor-critic) or value gradient (value_gradient.h: 3.18-3.21, robust and standard),
///     each owning its networks, its acting, what the reward charges and its own learning
///     step; the value gradient's includes its dynamics model (model.h: D.7-D.9), the input
///     gain's source unless the exact plant's is used,
///   - the trial protocol (trial.h: length, t_up, failure, divergence),
/// with exploration noise (noise.h) filtered over τ_n and modulated by V (4.2.1).
///
/// The step-level interface drives a trial from outside, one transition at a time, the way an
/// outside simulator would (begin_trial, act, observe, end_trial); run_trial is the built-in
/// loop over it with RK4 on environment(). The plant by RK4, the learning dynamics by Euler, both
/// with Δt (docs/PAPER_NOTES.md#td-discretisation). After a failure (task.failed) the state is
/// frozen and the critic keeps learning from q = task.terminal_reward with V̇ = 0 for
/// task.terminal_duration (docs/PAPER_NOTES.md#terminal-reward); then the trial ends.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <utility>
#include <variant>

#include "rrl/approx/concept.h"
#include "rrl/learn/actor_disturber.h"
#include "rrl/learn/critic.h"
#include "rrl/learn/model.h"
#include "rrl/learn/noise.h"
#include "rrl/learn/settings.h"
#include "rrl/learn/trial.h"
#include "rrl/learn/value_gradient.h"
#include "rrl/plant/jacobian.h"
#include "rrl/plant/rk4.h"
#include "rrl/problem/concept.h"
#include "rrl/random.h"

namespace rrl::learn {

/// `Critic`, `Actor` and `Model` meet the approximator concept of approx/features.h; the actor
/// and disturber take the state, the model takes (x, u) and predicts ẋ - ∂f/∂w w.
template <class Task, class Critic, class Actor = Critic, class Model = Critic>
class Learner {
  // The user's types first, each with one message naming what is missing (*/concept.h).
  static_assert(problem::check_problem<Task>());
  static_assert(approx::check_approximator<Critic>() && approx::check_approximator<Actor>() &&
                approx::check_approximator<Model>());

 public:
  using Plant = typename Task::Plant;
  static constexpr int n = Plant::kStates, m = Plant::kControls, l = Plant::kDisturbances;
  using State = plant::StateOf<Plant>;
  using Control = plant::ControlOf<Plant>;
  using Disturbance = plant::DisturbanceOf<Plant>;
  /// Called by run_trial after every simulated step with (t, x, u, w).
  using Observer = std::function<void(double, const State&, const Control&, const Disturbance&)>;
  /// What act() returns: the control and the disturbance to apply over the next Δt.
  struct Action {
    Control u;
    Disturbance w;
  };

  /// `actor` needs m outputs, `disturber` l outputs, `model` n + m inputs and n outputs; the
  /// ones a scheme does not use may be std::nullopt.
  Learner(Task task, LearnerSettings settings, Critic critic, std::optional<Actor> actor,
          std::optional<Actor> disturber, std::optional<Model> model, std::uint64_t seed)
      : task_(std::move(task)),
        environment_(task_.plant),
        s_(validated(settings, task_)),
        critic_(make_critic(std::move(critic), s_)),
        policy_(make_policy(std::move(actor), std::move(disturber), std::move(model))),
        rng_(seed),
        noise_u_(s_.dt, s_.tau_n),
        noise_w_(s_.dt, s_.tau_n) {}

  /// The problem the learner was built for. Its plant is the learner's knowledge of the plant:
  /// the exact input gain (InputGain::kExact) and the disturbance gain ∂f/∂w come from it.
  const Task& task() const { return task_; }
  Task& task() { return task_; }
  /// The plant run_trial simulates: task().plant unless changed. Changing it (a heavier
  /// pendulum, Fig. 7, Table 1) tests the learned controller on another plant without telling
  /// the controller, as a physical change would.
  const Plant& environment() const { return environment_; }
  Plant& environment() { return environment_; }
  const LearnerSettings& settings() const { return s_; }
  /// η, the critic's learning rate that settings().eta and eta_rule give on its grid (3.9).
  double critic_rate() const { return critic_.rate(); }
  const Critic& critic() const { return critic_.approximator(); }
  Critic& critic() { return critic_.approximator(); }
  /// The actor and the disturber (the actor-disturber family's; null otherwise or without one).
  const Actor* actor() const { return ad() ? ad()->actor() : nullptr; }
  Actor* actor() { return ad() ? ad()->actor() : nullptr; }
  const Actor* disturber() const { return ad() ? ad()->disturber() : nullptr; }
  Actor* disturber() { return ad() ? ad()->disturber() : nullptr; }
  /// The dynamics model's approximator (the value-gradient family's), or null.
  const Model* model() const { return vg() ? vg()->model() : nullptr; }
  Model* model() { return vg() ? vg()->model() : nullptr; }
  /// The random-number engine (for initial states drawn by the caller).
  RandomEngine& rng() { return rng_; }

  // ---- the step-level interface ----

  /// Starts a trial at x0 (throws std::invalid_argument unless x0 is within ±state_bound):
  /// zero trace and noise.
  void begin_trial(const State& x0, const TrialOptions& options = {}) {
    clock_ = TrialClock(options, step_count(task_.trial_duration, s_.dt, "trial_duration"), s_.dt);
    if (!(x0.cwiseAbs().maxCoeff() <= s_.state_bound))
      throw std::invalid_argument("initial state must be finite and within ±state_bound");
    noise_u_.reset();
    noise_w_.reset();
    x_ = x0;
    critic_.begin(x_.data(), needs_value_gradient());
    sum_abs_td_ = 0.0;
    learn_steps_ = 0;
    clock_.start();
  }
  /// The state the next act() acts at.
  const State& state() const { return x_; }
  /// Whether the trial has ended (its length, a failure, or stop_after_t_up).
  bool trial_over() const { return clock_.over(); }
  /// What the trial has done so far.
  const TrialResult& trial_result() const { return clock_.result(); }

  /// The action at the current state: in a learning trial with exploration noise (and the
  /// disturber for a robust scheme), else greedy. Also fixes the augmented reward q_k of the
  /// transition (3.3, 3.15).
  Action act() {
    const bool learn = clock_.learning();
    v_ = critic_.value_at(needs_value_gradient() ? grad_ : nullptr);  // V(x_k), ∂V/∂x
    if (learn) step_noise(v_);
    for (int i = 0; i < m; ++i) nu_[i] = learn ? noise_u_[i] : 0.0;
    for (int j = 0; j < l; ++j) nw_[j] = learn ? noise_w_[j] : 0.0;
    act_at(x_, learn, nu_, nw_, &action_);
    q_ = reward(learn);
    return action_;
  }

  /// Reports the state the plant reached under the last act()'s action after Δt; learns from
  /// the transition in a learning trial. Returns trial_over(). Throws DivergenceError when the
  /// state leaves ±state_bound or a value becomes non-finite.
  bool observe(const State& next) {
    const bool learn = clock_.learning();
    const int k = clock_.step();
    if (!(next.cwiseAbs().maxCoeff() <= s_.state_bound) || !std::isfinite(q_))
      clock_.diverged("the state left ±state_bound or the reward became non-finite", k, learn);
    if (learn)
      learn_transition(next, k);
    else
      critic_.move_to(next.data(), needs_value_gradient());
    x_ = next;
    if (clock_.record(task_.up(x_), task_.failed(x_)) && learn) {
      critic_.learn_terminal(task_.terminal_reward,
                             step_count(task_.terminal_duration, s_.dt, "terminal_duration"));
      if (!critic_.fold()) clock_.diverged("the critic weights became non-finite", k, true);
    }
    return clock_.over();
  }

  /// Ends the trial: every update in the weights. Returns what the trial did.
  TrialResult end_trial() {
    if (!critic_.fold() && clock_.learning())
      clock_.diverged("the critic weights became non-finite", clock_.steps(), true);
    TrialResult result = clock_.result();
    result.mean_abs_td = learn_steps_ ? sum_abs_td_ / learn_steps_ : 0.0;
    return result;
  }

  /// One trial from x0 for task.trial_duration, simulated by RK4 on environment(), through the
  /// step-level interface.
  TrialResult run_trial(const State& x0, const TrialOptions& options = {},
                        const Observer& observer = {}) {
    begin_trial(x0, options);
    while (!trial_over()) {
      const Action a = act();
      const State next = plant::rk4_step(environment_, x_, a.u, a.w, s_.dt);
      const double t = (clock_.step() + 1) * s_.dt;
      observe(next);
      if (observer) observer(t, next, a.u, a.w);
    }
    return end_trial();
  }

  // ---- the learned functions outside a trial ----

  /// The input gain ∂f/∂u the value-gradient policy uses at x: the model's (D.9) or the plant's.
  Eigen::Matrix<double, n, m> input_gain(const State& x) const {
    return gain_from_model() ? vg()->dynamics()->input_gain(x) : plant_gains(x).dfdu;
  }
  /// ∂f̂/∂u at (x, u = 0) of the learned model through Jets (D.9).
  Eigen::Matrix<double, n, m> model_input_gain(const State& x) const {
    return vg()->dynamics()->input_gain(x);
  }
  /// The scratch of the queries below: the features of the critic, the actor, the disturber
  /// and the model at the queried state, and ∂V/∂x there. The queries are const and leave the
  /// learner as it was, mid-trial too; one workspace per thread.
  struct QueryWorkspace {
    approx::Features critic, actor, disturber, model;
    State gradient = State::Zero();
  };
  QueryWorkspace query_workspace() const {
    QueryWorkspace ws{critic_.make_features(), {}, {}, {}};
    if (ad())
      ws.actor = ad()->make_actor_features(), ws.disturber = ad()->make_disturber_features();
    if (vg() && vg()->dynamics()) ws.model = vg()->dynamics()->make_features();
    return ws;
  }

  /// The same from the model's double feature gradient: what the learning loop uses.
  Eigen::Matrix<double, n, m> model_input_gain_from_features(const State& x) const {
    approx::Features chi = vg()->dynamics()->make_features();  // only the model's are needed
    return vg()->dynamics()->input_gain_from_features(x, &chi);
  }
  /// The greedy control and the scheme's worst disturbance at x, without noise (3.20, 3.21 or
  /// 3.11, 3.12); the disturbance is 0 for the standard schemes.
  std::pair<Control, Disturbance> greedy_action(const State& x) const {
    QueryWorkspace ws = query_workspace();
    return greedy_action(x, &ws);
  }
  std::pair<Control, Disturbance> greedy_action(const State& x, QueryWorkspace* ws) const {
    critic_.features_at(x.data(), &ws->critic, needs_value_gradient());
    critic_.value_at(ws->critic, needs_value_gradient() ? ws->gradient.data() : nullptr);
    Action a;
    if (const VgPolicy* p = vg())
      p->greedy(task_, x, ws->gradient.data(), p->robust(), &ws->model, &a.u, &a.w);
    else
      ad()->act(task_, x.data(), ws->critic, ad()->robust(), Eigen::Matrix<double, m, 1>::Zero(),
                Eigen::Matrix<double, l, 1>::Zero(), &a.u, &a.w, &ws->actor, &ws->disturber);
    return {a.u, a.w};
  }
  /// ∂V/∂x at x (what the value-gradient policies of 3.20 and 3.21 read).
  State value_gradient(const State& x) const {
    approx::Features phi = critic_.make_features();  // only the critic's are needed
    State gradient;
    critic_.value_and_gradient(x.data(), gradient.data(), &phi);
    return gradient;
  }
  /// V(x).
  double value(const State& x) const {
    approx::Features phi = critic_.make_features();  // only the critic's are needed
    return critic_.value(x.data(), &phi);
  }
  double value(const State& x, QueryWorkspace* ws) const {
    return critic_.value(x.data(), &ws->critic);
  }

  /// The reward of a step at x under u without a disturber: L(x) - Σ S_i(u_i) (3.3), what a
  /// greedy trial is charged (its finiteness is checked every step).
  double control_reward(const State& x, const Control& u) const {
    double q = task_.state_reward(x);
    for (int i = 0; i < m; ++i) q -= task_.control_cost[i].cost(u[i]);
    return q;
  }

  /// ∂/∂x of the greedy closed loop ẋ = f(x, u*(x), 0) at x in environment(), u* from
  /// greedy_action(): its eigenvalues are the closed loop's poles at an equilibrium.
  ///   J = ∂f/∂x + ∂f/∂u ∂u*/∂x,
  /// ∂f/∂x and ∂f/∂u by Jets (a Coulomb friction term sign(v) contributes 0), ∂u*/∂x by central
  /// differences with step h·max(1, |x_i|): u* depends on ∂V/∂x, so its derivative needs second
  /// derivatives of V.
  Eigen::Matrix<double, n, n> closed_loop_jacobian(const State& x, double h = 1e-5) const {
    if (!(h > 0.0 && std::isfinite(h)))
      throw std::invalid_argument("closed_loop_jacobian: the step must be finite and > 0");
    QueryWorkspace ws = query_workspace();
    const Control u = greedy_action(x, &ws).first;
    const auto plant = plant::plant_jacobians(environment_, x, u, Disturbance::Zero());
    Eigen::Matrix<double, m, n> du;
    for (int i = 0; i < n; ++i) {
      const double step = h * std::max(1.0, std::abs(x[i]));
      State plus = x, minus = x;
      plus[i] += step;
      minus[i] -= step;
      du.col(i) =
          (greedy_action(plus, &ws).first - greedy_action(minus, &ws).first) / (plus[i] - minus[i]);
    }
    return plant.dfdx + plant.dfdu * du;
  }

 private:
  using Critics = TdCritic<Critic, n>;
  using AdPolicy = ActorDisturberPolicy<Task, Actor, m, l>;
  using VgPolicy = ValueGradientPolicy<Task, Model>;
  /// The scheme's family, chosen once: the actor-disturber's (adc, ac) or the value
  /// gradient's (vg-robust, vg-standard), each owning its networks, its acting, its reward
  /// charge and its learning step.
  using Policy = std::variant<AdPolicy, VgPolicy>;

  // Before the trace is built from κ and dt: the rules the controller reader applies too.
  static LearnerSettings validated(const LearnerSettings& settings, const Task& task) {
    settings.validate();
    check_step_counts(task, settings, "settings");
    return settings;
  }
  static Critics make_critic(Critic critic, const LearnerSettings& s) {
    if (critic.dims() != n || critic.outputs() != 1)
      throw std::invalid_argument("critic must take the state and have one output");
    const double eta = learn::critic_rate(s, critic);
    if (!(std::isfinite(eta) && eta >= 0.0))
      throw std::invalid_argument("the critic's rate eta_rule gives is not finite and >= 0");
    return Critics(std::move(critic), s.dt, s.kappa, eta, s.tau);
  }
  // The scheme's policy with the networks it uses; those it does not use must be absent.
  Policy make_policy(std::optional<Actor> actor, std::optional<Actor> disturber,
                     std::optional<Model> model) const {
    if (is_value_gradient(s_.scheme)) {
      if (s_.input_gain == InputGain::kLearnedModel &&
          (!model || model->dims() != n + m || model->outputs() != n))
        throw std::invalid_argument("model must take (x, u) and predict every state derivative");
      if (actor || disturber)
        throw std::invalid_argument("a value-gradient scheme takes no actor or disturber");
      return VgPolicy(std::move(model), ValueGradientParameters::of(s_));
    }
    if (!actor || actor->dims() != n || actor->outputs() != m)
      throw std::invalid_argument("actor must take the state and have one output per control");
    if (s_.scheme == Scheme::kActorDisturberCritic &&
        (!disturber || disturber->dims() != n || disturber->outputs() != l))
      throw std::invalid_argument(
          "disturber must take the state and have one output per disturbance");
    if (model) throw std::invalid_argument("an actor-disturber scheme takes no dynamics model");
    return AdPolicy(std::move(actor), std::move(disturber), critic_.approximator(),
                    ActorDisturberParameters::of(s_));
  }
  const AdPolicy* ad() const { return std::get_if<AdPolicy>(&policy_); }
  AdPolicy* ad() { return std::get_if<AdPolicy>(&policy_); }
  const VgPolicy* vg() const { return std::get_if<VgPolicy>(&policy_); }
  VgPolicy* vg() { return std::get_if<VgPolicy>(&policy_); }

  plant::PlantJacobians<Plant> plant_gains(const State& x) const {
    return plant::plant_jacobians(task_.plant, x, Control::Zero(), Disturbance::Zero());
  }
  // Whether the value-gradient policy takes ∂f/∂u from the learned model (else the plant's).
  bool gain_from_model() const { return vg() && vg()->gain_from_model(); }
  // Only the value-gradient policies (3.20, 3.21) read ∂V/∂x.
  bool needs_value_gradient() const { return vg() != nullptr; }

  // Filtered noise with σ modulated by V (4.2.1); both drawn every learning step.
  void step_noise(double v) {
    const double su =
        s_.modulate_noise ? control_noise_scale(s_.sigma_u, v, s_.v0, s_.v1) : s_.sigma_u;
    const double sw =
        s_.modulate_noise ? disturbance_noise_scale(s_.sigma_w, v, s_.v0, s_.v1) : s_.sigma_w;
    noise_u_.step(su, rng_);
    noise_w_.step(sw, rng_);
  }

  // The action at x, whose critic features and value gradient are current, with noise nu, nw.
  // `disturb`: whether the scheme's disturber acts.
  void act_at(const State& x, bool disturb, const Eigen::Matrix<double, m, 1>& nu,
              const Eigen::Matrix<double, l, 1>& nw, Action* a) {
    if (VgPolicy* p = vg())
      p->act(task_, x, grad_, disturb && p->robust(), nu, nw, &a->u, &a->w);
    else
      ad()->act(task_, x.data(), critic_.features(), disturb && ad()->robust(), nu, nw, &a->u,
                &a->w);
  }

  // Augmented reward (3.3, 3.15) of the last action at x_: L(x) - Σ S_i(u_i) + Σ Ω_j(w_j). The
  // value-gradient critic may be charged for the greedy actions (LearnerSettings::charge_noise).
  double reward(bool learn) const {
    const auto [charged_u, charged_w] =
        std::visit([&](const auto& p) { return p.charged(action_.u, action_.w); }, policy_);
    const Disturbance& w = *charged_w;
    double q = control_reward(x_, *charged_u);
    if (learn && std::visit([](const auto& p) { return p.robust(); }, policy_))
      for (int j = 0; j < l; ++j) q += task_.disturbance_cost[j].cost(w[j]);
    return q;
  }

  // Model (D.8), critic (3.7-3.10) and, model-free, actor and disturber (3.13, 3.14) updates for
  // the transition x_ → next (step k) under the last action.
  void learn_transition(const State& next, int k) {
    if (VgPolicy* p = vg()) p->learn(x_, next, action_.u, action_.w);  // the model (D.8)
    const double v_next = critic_.next_value(next.data(), needs_value_gradient());
    const double td = q_ - v_next / s_.tau + (v_next - v_) / s_.dt;  // (3.7)
    if (!std::isfinite(td)) clock_.diverged("the TD error became non-finite", k, true);
    sum_abs_td_ += std::abs(td);
    ++learn_steps_;
    critic_.learn(td);
    if (AdPolicy* p = ad()) p->learn(task_, critic_.features(), td, action_.u, action_.w, nu_, nw_);
    critic_.advance();
  }

  Task task_;
  Plant environment_;
  LearnerSettings s_;
  Critics critic_;
  Policy policy_;
  RandomEngine rng_;
  FilteredNoise<m> noise_u_;
  FilteredNoise<l> noise_w_;

  // The trial under way.
  TrialClock clock_;
  State x_ = State::Zero();
  Action action_{Control::Zero(), Disturbance::Zero()};
  Eigen::Matrix<double, m, 1> nu_ = Eigen::Matrix<double, m, 1>::Zero();
  Eigen::Matrix<double, l, 1> nw_ = Eigen::Matrix<double, l, 1>::Zero();
  double v_ = 0.0, q_ = 0.0;  // V(x_k) and q_k of the last act()
  double grad_[n] = {};       // ∂V/∂x at the current state (value gradient)
  double sum_abs_td_ = 0.0;
  int learn_steps_ = 0;
};

}  // namespace rrl::learn
