// rrl_benchmarks: the hot paths of rrl (issue 9), for docs/PERFORMANCE.md.
//
//   build/bin/rrl_benchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Groups (the name says what one iteration is):
//   plant/rk4/<plant>           one RK4 step in double
//   plant/jacobians/<plant>     f, ∂f/∂x, ∂f/∂u, ∂f/∂w at one point through Jets
//   ngnet/<grid>/<window>/double   the double fast path: features (with ∂b/∂x) + value + gradient
//   ngnet/<grid>/<window>/jet      evaluate<Jet<D>> through evaluate_jacobian: value + gradient
//   ngnet/<grid>/<window>/features the features alone (with ∂b/∂x), for the cost breakdown
//   ngnet/model_<grid>/dense/values the dynamics model's share of a step: features without
//                                  ∂b/∂x at (x, u) and the value of every output
//   model_input_gain/<plant>       ∂f̂/∂u of the learned model at u = 0 through Jets (D.9)
//   learn_step/<plant>/<scheme>    one learning trial (Mode::kLearn) of a learner that keeps
//                                  learning across iterations; the per-step time is the counter
//                                  `per_step` = CPU time / simulated steps (a trial that fails
//                                  early counts only the steps it simulated; its terminal phase
//                                  is charged to them)
//   run/pendulum/vg-robust/1000_trials  a whole learning run: fresh learner, seed 1, model gain
//
// Counters: `per_step` and `per_basis` are CPU seconds per simulated step / per basis
// evaluated (inverted rates); `bases` is the number of bases one evaluation visits;
// `steps_per_trial` the mean number of simulated steps per trial.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rrl/approx/ngnet.h"
#include "rrl/autodiff.h"
#include "rrl/learn/controllers.h"
#include "rrl/learn/learner.h"
#include "rrl/plant/cart_pole.h"
#include "rrl/plant/jacobian.h"
#include "rrl/plant/pendulum.h"
#include "rrl/plant/rk4.h"
#include "rrl/problem/linear_balance.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/linear_case.h"
#include "rrl/recipes/pendulum_swing_up.h"

namespace {

using benchmark::Counter;

// Inputs cycle through this many precomputed points, so that neither the branch predictor nor
// the compiler sees one fixed input.
constexpr int kPoints = 256;

// Uniform random points in the box of `axes`, flattened point-major.
std::vector<double> RandomPoints(const std::vector<rrl::approx::Axis>& axes, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> points;
  points.reserve(static_cast<size_t>(kPoints) * axes.size());
  for (int p = 0; p < kPoints; ++p)
    for (const rrl::approx::Axis& ax : axes)
      points.push_back(std::uniform_real_distribution<double>(ax.lo, ax.hi)(rng));
  return points;
}

// ---- plants ------------------------------------------------------------------------------

// Typical operating boxes of the plants (swing-up ranges; small angles for the linear one).
template <class Plant>
std::vector<rrl::approx::Axis> PlantBox();
template <>
std::vector<rrl::approx::Axis> PlantBox<rrl::plant::Pendulum>() {
  return {
      {-rrl::reward::kPi, rrl::reward::kPi}, {-6.0, 6.0}, {-5.0, 5.0}, {-1.0, 1.0}};  // θ, θ̇, u, w
}
template <>
std::vector<rrl::approx::Axis> PlantBox<rrl::plant::LinearPendulum>() {
  return {{-0.5, 0.5}, {-0.5, 0.5}, {-5.0, 5.0}, {-1.0, 1.0}};
}
template <>
std::vector<rrl::approx::Axis> PlantBox<rrl::plant::CartPole>() {
  return {
      {-3.0, 3.0},                            // x
      {-3.0, 3.0},                            // v
      {-rrl::reward::kPi, rrl::reward::kPi},  // θ
      {-8.0, 8.0},                            // θ̇
      {-20.0, 20.0},                          // F
      {-1.0, 1.0},                            // w1
      {-10.0, 10.0},                          // w2
  };
}

template <class Plant>
struct PlantInputs {
  std::vector<rrl::plant::StateOf<Plant>> x;
  std::vector<rrl::plant::ControlOf<Plant>> u;
  std::vector<rrl::plant::DisturbanceOf<Plant>> w;
};

template <class Plant>
PlantInputs<Plant> MakePlantInputs() {
  constexpr int n = Plant::kStates, m = Plant::kControls, l = Plant::kDisturbances;
  const std::vector<double> p = RandomPoints(PlantBox<Plant>(), 17);
  PlantInputs<Plant> in;
  for (int k = 0; k < kPoints; ++k) {
    const double* q = &p[static_cast<size_t>(k) * (n + m + l)];
    in.x.emplace_back(Eigen::Map<const rrl::plant::StateOf<Plant>>(q));
    in.u.emplace_back(Eigen::Map<const rrl::plant::ControlOf<Plant>>(q + n));
    in.w.emplace_back(Eigen::Map<const rrl::plant::DisturbanceOf<Plant>>(q + n + m));
  }
  return in;
}

template <class Plant>
void BM_Rk4(benchmark::State& state) {
  const Plant plant;
  const PlantInputs<Plant> in = MakePlantInputs<Plant>();
  int k = 0;
  for (auto _ : state) {
    rrl::plant::StateOf<Plant> next =
        rrl::plant::rk4_step(plant, in.x[k], in.u[k], in.w[k], rrl::plant::kPaperTimeStep);
    benchmark::DoNotOptimize(next);
    k = (k + 1) % kPoints;
  }
}

template <class Plant>
void BM_Jacobians(benchmark::State& state) {
  const Plant plant;
  const PlantInputs<Plant> in = MakePlantInputs<Plant>();
  int k = 0;
  for (auto _ : state) {
    rrl::plant::PlantJacobians<Plant> j =
        rrl::plant::plant_jacobians(plant, in.x[k], in.u[k], in.w[k]);
    benchmark::DoNotOptimize(j);
    k = (k + 1) % kPoints;
  }
}

// ---- NGnet -------------------------------------------------------------------------------

// A network over `axes` with one output and N(0, 1) weights.
rrl::approx::NGnet RandomNet(const std::vector<rrl::approx::Axis>& axes, int radius) {
  rrl::approx::NGnet net(axes, 1, radius);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int k = 0; k < net.size(); ++k) net.weights()(0, k) = normal(rng);
  return net;
}

// Bases one evaluation visits: the product of the per-axis window lengths.
int VisitedBases(const rrl::approx::NGnet& net) {
  int bases = 1;
  for (const rrl::approx::Axis& ax : net.axes())
    bases *= (net.window_radius() == 0 || 2 * net.window_radius() + 1 >= ax.count)
                 ? ax.count
                 : 2 * net.window_radius() + 1;
  return bases;
}

void SetBasisCounters(benchmark::State& state, const rrl::approx::NGnet& net) {
  const int bases = VisitedBases(net);
  state.counters["bases"] = bases;
  state.counters["per_basis"] =
      Counter(bases, Counter::kIsIterationInvariantRate | Counter::kInvert);
}

// features (with ∂b/∂x) + value + gradient: what the critic does every step.
void BM_NGnetDouble(benchmark::State& state, std::vector<rrl::approx::Axis> axes, int radius) {
  const rrl::approx::NGnet net = RandomNet(axes, radius);
  const std::vector<double> points = RandomPoints(axes, 23);
  rrl::approx::Features f = net.make_features();
  const int D = net.dims();
  double grad[rrl::approx::NGnet::kMaxDims];
  int k = 0;
  for (auto _ : state) {
    net.features(&points[static_cast<size_t>(k) * D], &f);
    double v = net.value(f);
    net.gradient(f, grad);
    benchmark::DoNotOptimize(v);
    benchmark::DoNotOptimize(grad);
    k = (k + 1) % kPoints;
  }
  SetBasisCounters(state, net);
}

// The features alone (with ∂b/∂x).
void BM_NGnetFeatures(benchmark::State& state, std::vector<rrl::approx::Axis> axes, int radius) {
  const rrl::approx::NGnet net = RandomNet(axes, radius);
  const std::vector<double> points = RandomPoints(axes, 23);
  rrl::approx::Features f = net.make_features();
  const int D = net.dims();
  int k = 0;
  for (auto _ : state) {
    net.features(&points[static_cast<size_t>(k) * D], &f);
    benchmark::DoNotOptimize(f.b.data());
    benchmark::DoNotOptimize(f.db.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kPoints;
  }
  SetBasisCounters(state, net);
}

struct NetFunctor {
  const rrl::approx::NGnet* net;
  template <class T>
  void operator()(const T* in, T* out) const {
    net->evaluate(in, out);
  }
};

// evaluate<Jet<D>>: value and gradient through Jets of the input dimension.
template <int D>
void BM_NGnetJet(benchmark::State& state, std::vector<rrl::approx::Axis> axes, int radius) {
  const rrl::approx::NGnet net = RandomNet(axes, radius);
  const std::vector<double> points = RandomPoints(axes, 23);
  Eigen::Matrix<double, 1, D> jac;
  int k = 0;
  for (auto _ : state) {
    double v;
    rrl::evaluate_jacobian<D, 1>(NetFunctor{&net}, &points[static_cast<size_t>(k) * D], &v, &jac);
    benchmark::DoNotOptimize(v);
    benchmark::DoNotOptimize(jac);
    k = (k + 1) % kPoints;
  }
  SetBasisCounters(state, net);
}

// The dynamics model's part of learn_model (D.8): features without ∂b/∂x at (x, u), then every
// output's value.
void BM_NGnetModelValues(benchmark::State& state, std::vector<rrl::approx::Axis> axes,
                         int outputs) {
  rrl::approx::NGnet net(axes, outputs, rrl::approx::NGnet::kDense);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int o = 0; o < outputs; ++o)
    for (int k = 0; k < net.size(); ++k) net.weights()(o, k) = normal(rng);
  const std::vector<double> points = RandomPoints(axes, 29);
  rrl::approx::Features f = net.make_features();
  const int D = net.dims();
  int k = 0;
  for (auto _ : state) {
    net.features(&points[static_cast<size_t>(k) * D], &f, false);
    for (int o = 0; o < outputs; ++o) {
      double v = net.value(f, o);
      benchmark::DoNotOptimize(v);
    }
    k = (k + 1) % kPoints;
  }
  SetBasisCounters(state, net);
}

// ---- learners ----------------------------------------------------------------------------

// The model's input gain ∂f̂/∂u at (x, u = 0) through Jets (D.9), as act() computes it every
// step of a value-gradient learner with InputGain::kLearnedModel; model weights N(0, 1).
template <class Recipe>
void BM_ModelInputGain(benchmark::State& state) {
  using Task = typename Recipe::Problem;
  Task task;
  auto learner = rrl::learn::make_ngnet_learner(
      task, Recipe::architecture(),
      Recipe::default_settings(rrl::learn::Scheme::kValueGradientStandard), 1);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd& w = learner.model()->weights();
  for (int o = 0; o < w.rows(); ++o)
    for (int k = 0; k < w.cols(); ++k) w(o, k) = normal(rng);
  const std::vector<double> points = RandomPoints(Recipe::architecture().value_grid, 31);
  constexpr int n = Task::Plant::kStates;
  int k = 0;
  for (auto _ : state) {
    const Eigen::Map<const rrl::plant::StateOf<typename Task::Plant>> x(
        &points[static_cast<size_t>(k) * n]);
    auto gain = learner.model_input_gain(x);
    benchmark::DoNotOptimize(gain);
    k = (k + 1) % kPoints;
  }
  state.counters["bases"] = learner.model()->size();
}

// One learning trial per iteration, the learner learning on across iterations (as in a run).
template <class L>
void RunLearningTrials(benchmark::State& state, L& learner) {
  const double dt = learner.settings().dt;
  double steps = 0.0;
  int trial = 0;
  for (auto _ : state) {
    const auto x0 = learner.task().initial_state(learner.rng());
    const rrl::learn::TrialResult r = learner.run_trial(x0, {rrl::learn::Mode::kLearn, trial++});
    benchmark::DoNotOptimize(r);
    steps += static_cast<double>(std::lround(r.duration / dt));
  }
  state.SetItemsProcessed(static_cast<int64_t>(steps));
  state.counters["per_step"] = Counter(steps, Counter::kIsRate | Counter::kInvert);
  state.counters["steps_per_trial"] = Counter(steps, Counter::kAvgIterations);
}

rrl::problem::PendulumSwingUp PendulumTask(rrl::learn::Scheme scheme) {
  rrl::problem::PendulumSwingUp task;
  task.set_gamma(rrl::learn::is_robust(scheme)
                     ? rrl::recipes::PendulumSwingUpRecipe::printed_gamma(scheme)
                     : std::numeric_limits<double>::infinity());
  return task;
}

void BM_LearnPendulum(benchmark::State& state, rrl::learn::Scheme scheme,
                      rrl::learn::InputGain gain) {
  const rrl::problem::PendulumSwingUp task = PendulumTask(scheme);
  rrl::learn::LearnerSettings settings =
      rrl::recipes::PendulumSwingUpRecipe::default_settings(scheme);
  settings.input_gain = gain;
  auto learner = rrl::learn::make_ngnet_learner(
      task, rrl::recipes::PendulumSwingUpRecipe::architecture(), settings, 1);
  RunLearningTrials(state, learner);
}

void BM_LearnCartPole(benchmark::State& state, rrl::learn::Scheme scheme) {
  const rrl::problem::CartPoleSwingUp task;
  auto learner = rrl::learn::make_ngnet_learner(
      task, rrl::recipes::CartPoleSwingUpRecipe::architecture(),
      rrl::recipes::CartPoleSwingUpRecipe::default_settings(scheme), 1);
  RunLearningTrials(state, learner);
}

void BM_LearnLinear(benchmark::State& state, bool value_gradient) {
  const rrl::problem::LinearBalance task;
  const rrl::recipes::LinearCaseOptions options;
  rrl::recipes::LinearLearner learner =
      value_gradient ? rrl::recipes::make_linear_value_gradient(task, options, 1)
                     : rrl::recipes::make_linear_adc(task, options, 1);
  RunLearningTrials(state, learner);
}

// A whole learning run as pendulum_swingup --scheme vg-robust --controllers 1 --seed 1 does it
// (the loop of rrl::learn::learn_trials, counting the simulated steps).
void BM_PendulumRun(benchmark::State& state, int trials) {
  const rrl::learn::Scheme scheme = rrl::learn::Scheme::kValueGradientRobust;
  const rrl::problem::PendulumSwingUp task = PendulumTask(scheme);
  rrl::learn::LearnerSettings settings =
      rrl::recipes::PendulumSwingUpRecipe::default_settings(scheme);
  settings.input_gain = rrl::learn::InputGain::kLearnedModel;
  double steps = 0.0, up = 0.0;
  for (auto _ : state) {
    auto learner = rrl::learn::make_ngnet_learner(
        task, rrl::recipes::PendulumSwingUpRecipe::architecture(), settings, 1);
    for (int t = 0; t < trials; ++t) {
      const auto x0 = learner.task().initial_state(learner.rng());
      const rrl::learn::TrialResult r = learner.run_trial(x0, {rrl::learn::Mode::kLearn, t});
      steps += static_cast<double>(std::lround(r.duration / settings.dt));
      if (t == trials - 1) up += r.t_up;
    }
    benchmark::DoNotOptimize(learner.critic().weights().data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(steps));
  state.counters["per_step"] = Counter(steps, Counter::kIsRate | Counter::kInvert);
  state.counters["steps_per_trial"] = Counter(steps / trials, Counter::kAvgIterations);
  state.counters["last_t_up"] = Counter(up, Counter::kAvgIterations);  // sanity: it learned
}

void RegisterAll() {
  using rrl::plant::CartPole;
  using rrl::plant::LinearPendulum;
  using rrl::plant::Pendulum;
  benchmark::RegisterBenchmark("plant/rk4/pendulum", BM_Rk4<Pendulum>);
  benchmark::RegisterBenchmark("plant/rk4/linear_pendulum", BM_Rk4<LinearPendulum>);
  benchmark::RegisterBenchmark("plant/rk4/cart_pole", BM_Rk4<CartPole>);
  benchmark::RegisterBenchmark("plant/jacobians/pendulum", BM_Jacobians<Pendulum>);
  benchmark::RegisterBenchmark("plant/jacobians/linear_pendulum", BM_Jacobians<LinearPendulum>);
  benchmark::RegisterBenchmark("plant/jacobians/cart_pole", BM_Jacobians<CartPole>);

  const std::vector<rrl::approx::Axis> pend =
      rrl::recipes::PendulumSwingUpRecipe::architecture().value_grid;
  const std::vector<rrl::approx::Axis> cart =
      rrl::recipes::CartPoleSwingUpRecipe::architecture().value_grid;
  for (int radius : {rrl::approx::NGnet::kDense, rrl::learn::kDefaultWindowRadius}) {
    const std::string w =
        radius == rrl::approx::NGnet::kDense ? "dense" : "window" + std::to_string(radius);
    benchmark::RegisterBenchmark(("ngnet/21x21/" + w + "/double").c_str(), BM_NGnetDouble, pend,
                                 radius);
    benchmark::RegisterBenchmark(("ngnet/21x21/" + w + "/jet").c_str(), BM_NGnetJet<2>, pend,
                                 radius);
    benchmark::RegisterBenchmark(("ngnet/21x21/" + w + "/features").c_str(), BM_NGnetFeatures, pend,
                                 radius);
    benchmark::RegisterBenchmark(("ngnet/7x7x21x21/" + w + "/double").c_str(), BM_NGnetDouble, cart,
                                 radius);
    benchmark::RegisterBenchmark(("ngnet/7x7x21x21/" + w + "/jet").c_str(), BM_NGnetJet<4>, cart,
                                 radius);
    benchmark::RegisterBenchmark(("ngnet/7x7x21x21/" + w + "/features").c_str(), BM_NGnetFeatures,
                                 cart, radius);
  }

  benchmark::RegisterBenchmark("ngnet/model_4x4x2/dense/values", BM_NGnetModelValues,
                               rrl::recipes::PendulumSwingUpRecipe::architecture().model_grid,
                               rrl::plant::Pendulum::kStates);
  benchmark::RegisterBenchmark("ngnet/model_2x2x4x2x4/dense/values", BM_NGnetModelValues,
                               rrl::recipes::CartPoleSwingUpRecipe::architecture().model_grid,
                               rrl::plant::CartPole::kStates);
  benchmark::RegisterBenchmark("model_input_gain/pendulum",
                               BM_ModelInputGain<rrl::recipes::PendulumSwingUpRecipe>);
  benchmark::RegisterBenchmark("model_input_gain/cart_pole",
                               BM_ModelInputGain<rrl::recipes::CartPoleSwingUpRecipe>);

  using rrl::learn::InputGain;
  using rrl::learn::Scheme;
  const auto ms = benchmark::kMillisecond;  // one iteration is one trial
  benchmark::RegisterBenchmark("learn_step/pendulum/adc", BM_LearnPendulum,
                               Scheme::kActorDisturberCritic, InputGain::kLearnedModel)
      ->Unit(ms);
  benchmark::RegisterBenchmark("learn_step/pendulum/ac", BM_LearnPendulum, Scheme::kActorCritic,
                               InputGain::kLearnedModel)
      ->Unit(ms);
  benchmark::RegisterBenchmark("learn_step/pendulum/vg-robust", BM_LearnPendulum,
                               Scheme::kValueGradientRobust, InputGain::kLearnedModel)
      ->Unit(ms);
  benchmark::RegisterBenchmark("learn_step/pendulum/vg-standard", BM_LearnPendulum,
                               Scheme::kValueGradientStandard, InputGain::kLearnedModel)
      ->Unit(ms);
  benchmark::RegisterBenchmark("learn_step/pendulum/vg-robust-exact-gain", BM_LearnPendulum,
                               Scheme::kValueGradientRobust, InputGain::kExact)
      ->Unit(ms);
  benchmark::RegisterBenchmark("learn_step/cart_pole/vg-robust", BM_LearnCartPole,
                               Scheme::kValueGradientRobust)
      ->Unit(ms);
  benchmark::RegisterBenchmark("learn_step/cart_pole/vg-standard", BM_LearnCartPole,
                               Scheme::kValueGradientStandard)
      ->Unit(ms);
  benchmark::RegisterBenchmark("learn_step/linear/adc", BM_LearnLinear, false)->Unit(ms);
  benchmark::RegisterBenchmark("learn_step/linear/vg", BM_LearnLinear, true)->Unit(ms);

  benchmark::RegisterBenchmark("run/pendulum/vg-robust/1000_trials", BM_PendulumRun, 1000)
      ->Iterations(1)
      ->Unit(ms);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RegisterAll();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
