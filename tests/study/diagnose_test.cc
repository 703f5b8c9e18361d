// `diagnose` (rrl/study/diagnosis.h, rrl/study/diagnose.h) on learners of the paper's
// pendulum and cart-pole: the slice's V peaks at the goal after learning, a standard scheme's
// greedy w is 0, the gain comparison is exact under input_gain exact, the saturation counts are
// shares that equal a hand count, the trials are those evaluate --tests runs, the critic-rate hint
// fires outside the band only, and the program writes its three files and refuses a used folder.

#include "rrl/study/diagnose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rrl/io/controller.h"
#include "rrl/learn/greedy_tests.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "rrl/recipes/recipe_list.h"
#include "test_util.h"

namespace rrl::study {
namespace {

using Recipe = recipes::PendulumSwingUpRecipe;
using Pendulum = learn::NGnetLearner<problem::PendulumSwingUp>;
constexpr double kPi = reward::kPi;
/// A greedy swing-up that holds the top settles within 18 degrees of it: cos(0.32) - 1 > -0.05.
constexpr double kNearGoal = 0.05;

// A pendulum controller of `scheme` learned for `trials` trials from seed 1.
Pendulum Learned(learn::Scheme scheme, int trials,
                 learn::InputGain gain = learn::InputGain::kLearnedModel) {
  problem::PendulumSwingUp task;
  task.set_gamma(Recipe::printed_gamma(scheme));
  learn::LearnerSettings s = Recipe::default_settings(scheme);
  s.input_gain = gain;
  Pendulum learner = learn::make_ngnet_learner(task, Recipe::architecture(), s, 1);
  learn::LearnedController<problem::PendulumSwingUp> out;
  learn::learn_trials(learner, trials, &out);
  EXPECT_TRUE(out.complete) << out.divergence;
  return learner;
}

// One learned standard controller for the tests that read a learned V (learned once).
Pendulum& LearnedStandard() {
  static Pendulum learner = Learned(learn::Scheme::kValueGradientStandard, 300);
  return learner;
}

const SlicePoint& Nearest(const DiagnosisSlice& s, double a, double b) {
  const SlicePoint* best = &s.points.front();
  for (const SlicePoint& p : s.points)
    if (std::hypot(p.a - a, p.b - b) < std::hypot(best->a - a, best->b - b)) best = &p;
  return *best;
}

TEST(DiagnoseSlice, CoversTheCriticGridsRangesOfTheAngleAndItsRate) {
  Pendulum& learner = LearnedStandard();
  const DiagnosisSlice s = diagnosis_slice(learner, 11);
  ASSERT_EQ(s.points.size(), 121u);
  EXPECT_EQ(s.axes[0], 0);
  EXPECT_EQ(s.axes[1], 1);
  EXPECT_DOUBLE_EQ(s.points.front().a, -kPi);
  EXPECT_DOUBLE_EQ(s.points.front().b, -2 * kPi);
  EXPECT_DOUBLE_EQ(s.points.back().a, kPi);
  EXPECT_DOUBLE_EQ(s.points.back().b, 2 * kPi);
  EXPECT_DOUBLE_EQ(s.points[1].b - s.points[0].b, 0.4 * kPi);  // the second axis is inner
  EXPECT_DOUBLE_EQ(reward_spread(s), 2.0);                     // cos θ - 1 over [-π, π]
}

TEST(DiagnoseSlice, LearnedValuePeaksAtTheGoal) {
  Pendulum& learner = LearnedStandard();
  const DiagnosisSlice s = diagnosis_slice(learner, 61);
  const SlicePoint& goal = Nearest(s, 0, 0);
  ASSERT_NEAR(goal.a, 0, 1e-12);
  ASSERT_NEAR(goal.b, 0, 1e-12);
  EXPECT_GT(goal.value, Nearest(s, kPi, 0).value + 0.5);  // well above hanging at rest
  double top = -1e300;
  for (const SlicePoint& p : s.points) top = std::max(top, p.value);
  EXPECT_GT(goal.value, top - 0.15 * (top - Nearest(s, kPi, 0).value))
      << "V(goal) " << goal.value << " max " << top;
}

TEST(DiagnoseSlice, StandardSchemesGreedyDisturbanceIsZero) {
  const DiagnosisSlice s = diagnosis_slice(LearnedStandard(), 21);
  double largest_u = 0;
  for (const SlicePoint& p : s.points) {
    ASSERT_EQ(p.w.size(), 1u);
    EXPECT_EQ(p.w[0], 0.0);
    largest_u = std::max(largest_u, std::abs(p.u[0]));
  }
  EXPECT_GT(largest_u, 0.1);  // the controls do act
}

TEST(DiagnoseSlice, RobustSchemesGreedyDisturbanceActs) {
  Pendulum robust = Learned(learn::Scheme::kValueGradientRobust, 30);
  double largest_w = 0;
  for (const SlicePoint& p : diagnosis_slice(robust, 11).points)
    largest_w = std::max(largest_w, std::abs(p.w[0]));
  EXPECT_GT(largest_w, 0.0);
}

TEST(DiagnoseSlice, ExactInputGainComparesWithNoError) {
  Pendulum exact = Learned(learn::Scheme::kValueGradientStandard, 5, learn::InputGain::kExact);
  const DiagnosisSlice s = diagnosis_slice(exact, 15);
  EXPECT_EQ(s.gain_source, "exact");
  EXPECT_EQ(s.gain_row, 1);  // θ̈ = ... + u / (m l²)
  const GainComparison g = gain_comparison(s);
  EXPECT_EQ(g.median, 0.0);
  EXPECT_EQ(g.max, 0.0);
  EXPECT_DOUBLE_EQ(s.points[7].exact_gain[0], 1.0);  // 1 / (m l²) of the 1 kg, 1 m pendulum
  EXPECT_FALSE(gain_hint(g));
}

TEST(DiagnoseSlice, LearnedModelsGainIsComparedAtEveryPoint) {
  Pendulum& learner = LearnedStandard();
  const DiagnosisSlice s = diagnosis_slice(learner, 15);
  EXPECT_EQ(s.gain_source, "model");
  const GainComparison g = gain_comparison(s);
  ASSERT_TRUE(std::isfinite(g.median));
  EXPECT_GT(g.median, 0.0);
  EXPECT_GE(g.max, g.median);
  for (const SlicePoint& p : s.points) {
    // The model's ∂f̂/∂u (D.9) against the pendulum's (0, 1/(m l²)) = (0, 1).
    const Eigen::Vector2d model = learner.model_input_gain(Eigen::Vector2d(p.a, p.b));
    EXPECT_NEAR(p.gain_error, (model - Eigen::Vector2d(0, 1)).norm(), 1e-12);
    EXPECT_EQ(p.model_gain[0], model[1]);  // the row of the largest exact gain: θ̈'s
    EXPECT_EQ(p.exact_gain[0], 1.0);
  }
}

TEST(DiagnoseSlice, ModelFreeSchemeHasNoGain) {
  Pendulum ac = Learned(learn::Scheme::kActorCritic, 2);
  const DiagnosisSlice s = diagnosis_slice(ac, 5);
  EXPECT_EQ(s.gain_source, "none");
  EXPECT_TRUE(s.points[3].model_gain.empty());
  EXPECT_TRUE(std::isnan(gain_comparison(s).median));
}

TEST(DiagnoseSaturation, SharesWithoutABoundAreNaN) {
  const Saturation s = Saturation::of(problem::PendulumSwingUp{});  // quadratic costs
  EXPECT_TRUE(std::isinf(s.u_max[0]));
  EXPECT_TRUE(std::isnan(s.u_fractions()[0]));
  EXPECT_TRUE(std::isnan(largest_finite(s.w_fractions())));
}

TEST(DiagnoseSaturation, TinyTrialsShareEqualsAHandCount) {
  using R = recipes::CartPoleSwingUpRecipe;
  problem::CartPoleSwingUp task;
  // Bounds well within the noise's reach: on the action, σ_u = 2 N pushes u_max s(n / u_max).
  task.control_cost[0].maximum = 0.1;
  for (auto& d : task.disturbance_cost) d.maximum = 0.05;
  task.trial_duration = 1.0;
  auto settings = R::default_settings(learn::Scheme::kValueGradientRobust);
  settings.modulate_noise = false;  // full noise at the fresh critic's V = 0
  auto learner = learn::make_ngnet_learner(task, R::architecture(), settings, 3);
  auto twin = learner;
  const auto x0 = task.start_at(2.0);
  const DiagnosedTrial d = diagnosed_trial(learner, x0, learn::Mode::kLearn, 0);
  long steps = 0, u = 0, w[2] = {0, 0};
  double u_sum = 0, settled = 0;
  long last_quarter = 0;
  twin.run_trial(x0, {learn::Mode::kLearn, 0},
                 [&](double t, const auto& x, const auto& a, const auto& b) {
                   ++steps;
                   if (t >= kSettledFrom * task.trial_duration) {  // the last quarter
                     settled += task.state_reward(x);
                     ++last_quarter;
                   }
                   u += std::abs(a[0]) >= 0.95 * 0.1;
                   u_sum += std::abs(a[0]);
                   for (int j = 0; j < 2; ++j) w[j] += std::abs(b[j]) >= 0.95 * 0.05;
                 });
  ASSERT_EQ(steps, 100);
  EXPECT_EQ(d.saturation.steps, steps);
  EXPECT_EQ(d.saturation.u[0], u);
  EXPECT_EQ(d.saturation.w[0], w[0]);
  EXPECT_EQ(d.saturation.w[1], w[1]);
  for (double f : {d.saturation.u_fractions()[0], d.saturation.w_fractions()[0],
                   d.saturation.w_fractions()[1]}) {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
  }
  EXPECT_DOUBLE_EQ(d.saturation.u_fractions()[0], u / 100.0);
  EXPECT_DOUBLE_EQ(d.saturation.u_means()[0], u_sum / 100.0);
  EXPECT_GT(u, 0) << "the noise should reach the small bound";
  EXPECT_LT(u, 100) << "the noise starts at 0";
  EXPECT_GT(w[0] + w[1], 0);
  EXPECT_EQ(d.ended, "time");
  EXPECT_NEAR(last_quarter, 25, 1);  // of 100 steps, up to where t = 0.75 falls in rounding
  EXPECT_DOUBLE_EQ(d.settled_reward, settled / last_quarter);
  EXPECT_TRUE(d.stalled());  // 1 s: too short to hold the goal 5 s, and it did not fail
}

TEST(DiagnoseTrials, LearnOnACopyThenGreedyFromEvaluatesStarts) {
  Pendulum& learner = LearnedStandard();
  const std::string before = io::controller_to_json(learner, 1).dump();
  const std::vector<DiagnosedTrial> trials = diagnosis_trials(learner, 4, 7);
  ASSERT_EQ(trials.size(), 8u);
  EXPECT_EQ(io::controller_to_json(learner, 1).dump(), before) << "the controller learned";
  Pendulum probe = learner;
  const learn::GreedyTests g = learn::run_greedy_tests(probe, 4, 7);
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(trials[t].mode, learn::Mode::kLearn);
    EXPECT_GT(trials[t].result.mean_abs_td, 0.0);
    EXPECT_EQ(trials[4 + t].mode, learn::Mode::kGreedy);
    EXPECT_EQ(trials[4 + t].theta0, g.theta0[t]);
    EXPECT_EQ(trials[4 + t].result.t_up, g.t_up[t]);
    EXPECT_EQ(trials[4 + t].saturation.steps, 2000);  // 20 s of 0.01 s
  }
  const ModeSummary greedy = mode_summary(learner.task(), trials, learn::Mode::kGreedy);
  EXPECT_EQ(greedy.successes, g.successes);
  EXPECT_EQ(greedy.trials, 4);
  EXPECT_TRUE(std::isnan(greedy.mean_abs_td));
  EXPECT_EQ(greedy.ended.at("time") + greedy.ended.at("failure"), 4);
  // A trial stalls when it ends by time without success; a successful swing-up settles up.
  EXPECT_EQ(greedy.stalled, 4 - g.successes - greedy.ended.at("failure"));
  EXPECT_EQ(std::isnan(greedy.mean_settled_reward), greedy.stalled == 0);
  for (int t = 4; t < 8; ++t) {
    if (!trials[t].success) continue;
    EXPECT_GT(trials[t].settled_reward, -kNearGoal);
  }
}

TEST(DiagnoseTrials, ADivergingCopyIsAResultAndIsReplaced) {
  problem::PendulumSwingUp task;
  learn::LearnerSettings s = Recipe::default_settings(learn::Scheme::kValueGradientStandard);
  s.eta_rule = learn::EtaRule::kFixed;
  s.eta = 1e9;  // every TD step overshoots: the critic blows up within the first trial
  const Pendulum learner = learn::make_ngnet_learner(task, Recipe::architecture(), s, 1);
  const std::vector<DiagnosedTrial> trials = diagnosis_trials(learner, 3, 1);
  ASSERT_EQ(trials.size(), 6u);
  int diverged = 0;
  for (int t = 0; t < 3; ++t) {
    if (trials[t].ended != "diverged") continue;
    ++diverged;
    EXPECT_FALSE(trials[t].success);
    EXPECT_TRUE(std::isnan(trials[t].result.mean_abs_td));
    // The next starts again from the controller: the diverged copy would stop at once.
    if (t < 2) {
      EXPECT_GT(trials[t + 1].saturation.steps, 0) << "trial " << t + 1;
    }
  }
  EXPECT_GE(diverged, 1);
  Pendulum broken = learner;  // a diverged copy, used again, stops before its first step
  std::string ended;
  for (int t = 0; t < 3 && ended != "diverged"; ++t)
    ended = diagnosed_trial(broken, task.start_at(1.0), learn::Mode::kLearn, t).ended;
  ASSERT_EQ(ended, "diverged");
  EXPECT_EQ(diagnosed_trial(broken, task.start_at(1.0), learn::Mode::kLearn, 9).saturation.steps,
            0);
  for (int t = 3; t < 6; ++t) EXPECT_EQ(trials[t].ended, "time");  // V = 0 there: u = 0
  const ModeSummary learning = mode_summary(task, trials, learn::Mode::kLearn);
  EXPECT_EQ(learning.ended.at("diverged"), diverged);
  EXPECT_EQ(
      learning.ended.at("diverged") + learning.ended.at("failure") + learning.ended.at("time"), 3);
}

TEST(DiagnoseHints, CriticRateOutsideTheBandOnly) {
  learn::LearnerSettings s;
  s.eta_rule = learn::EtaRule::kFeatureEnergy;
  s.eta = 10;
  const auto high = critic_rate_hint(s, 0.162);
  ASSERT_TRUE(high);
  EXPECT_NE(high->find("eta = 10 under eta_rule feature_energy"), std::string::npos) << *high;
  s.eta = 3;
  EXPECT_FALSE(critic_rate_hint(s, 0.162));
  s.eta_rule = learn::EtaRule::kFixed;
  s.eta = 10;  // the pendulum's printed η: 1.62 normalised
  const auto fixed = critic_rate_hint(s, 0.162);
  ASSERT_TRUE(fixed);
  EXPECT_NE(fixed->find("1.62"), std::string::npos) << *fixed;
  s.eta = 20;  // 3.24
  EXPECT_FALSE(critic_rate_hint(s, 0.162));
}

TEST(DiagnoseHints, SaturationFailureAndCostHintsAtTheirThresholds) {
  ModeSummary learning, greedy;
  learning.trials = 10;
  learning.ended["failure"] = 6;
  auto counts = [](long u, long w) {  // of 100 steps, |u| <= 10, |w| <= 1
    Saturation s;
    s.u_max = {10.0};
    s.w_max = {1.0};
    s.u = {u};
    s.w = {w};
    s.steps = 100;
    return s;
  };
  learning.saturation = counts(0, 70);
  greedy.saturation = counts(40, 0);
  std::vector<std::string> hints = trial_hints(learning, greedy);
  ASSERT_EQ(hints.size(), 2u);
  EXPECT_EQ(hints[0].rfind("the disturber sits at its bound in 70% of the learning steps", 0), 0u);
  EXPECT_EQ(hints[1], "most learning trials end by failure (6 of 10)");
  greedy.saturation.u[0] = 60;
  EXPECT_EQ(trial_hints(learning, greedy)[1],
            "the controls sit at their bound in 60% of the greedy steps");
  EXPECT_TRUE(control_cost_hints({0.9}, 2.0).empty());
  ASSERT_EQ(control_cost_hints({1.2}, 2.0).size(), 1u);
  EXPECT_TRUE(control_cost_hints({std::nan("")}, 2.0).empty());
  EXPECT_TRUE(gain_hint({0.3, 0.5}));
  EXPECT_FALSE(gain_hint({0.2, 0.9}));
}

TEST(DiagnoseHints, LearningFarBelowGreedyNamesTheDisturbersPush) {
  ModeSummary learning, greedy;
  learning.saturation = Saturation::of(problem::CartPoleSwingUp{});  // two disturbances
  learning.saturation.w_max = {1.0, 2.0};
  learning.saturation.w_abs = {50.0, 60.0};  // mean |w| 0.5 and 0.6 over 100 steps
  learning.saturation.steps = 100;
  learning.mean_t_up = 1.0;
  greedy.mean_t_up = 5.0;
  const auto robust = learning_gap_hint(learning, greedy, 5.0, true);
  ASSERT_TRUE(robust);
  EXPECT_EQ(robust->rfind("the learning trials stay up 1.00 s on average against 5.00 s greedy: "
                          "the disturber (mean |w| 50% of w_max)",
                          0),
            0u)
      << *robust;
  EXPECT_NE(learning_gap_hint(learning, greedy, 5.0, false)->find("lower sigma_u"),
            std::string::npos);
  learning.mean_t_up = 1.5;  // not below a quarter of 5 s
  EXPECT_FALSE(learning_gap_hint(learning, greedy, 5.0, true));
  learning.mean_t_up = 0.0;
  greedy.mean_t_up = 2.0;  // the greedy trials do not reach the goal either
  EXPECT_FALSE(learning_gap_hint(learning, greedy, 5.0, true));
}

class DiagnoseProgram : public rrl::testing::ScratchFolder {};

TEST_F(DiagnoseProgram, WritesItsFilesAndRefusesAUsedFolder) {
  put("controller-0.json", io::controller_to_json(LearnedStandard(), 1).dump());
  DiagnoseRequest o;
  o.controller = at("controller-0.json");
  o.out = at("d");
  o.trials = 2;
  o.slice = 5;
  o.arguments = {"diagnose"};
  using Recipes = recipes::RecipeList<Recipe>;
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(run_diagnose<Recipes>(o), 0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  std::ifstream in(at("d/diagnosis.json"));
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["format"], "rrl-diagnosis");
  EXPECT_EQ(j["scheme"], "vg-standard");
  EXPECT_EQ(j["state_names"], nlohmann::json({"theta", "theta_dot"}));
  EXPECT_EQ(j["learn"]["trials"], 2);
  EXPECT_TRUE(j["learn"]["control_at_bound"][0].is_null());  // R u² has no bound
  const std::string last =
      "diagnose: wrote " + o.out + " (" + std::to_string(j["hints"].size()) + " hints)\n";
  EXPECT_EQ(out.substr(out.size() - last.size()), last);
  std::ifstream slice(at("d/slice.csv")), trials(at("d/trials.csv"));
  std::string header;
  std::getline(slice, header);
  EXPECT_EQ(header, "theta,theta_dot,value,u0,w0,model_gain_u0,exact_gain_u0,gain_error");
  std::getline(trials, header);
  EXPECT_EQ(header,
            "trial,mode,theta0,t_up,success,mean_abs_td,u0_at_bound,w0_at_bound,settled_reward,"
            "ended");
  EXPECT_THROW(run_diagnose<Recipes>(o), std::invalid_argument);  // an earlier run is there
  o.replace = true;
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(run_diagnose<Recipes>(o), 0);
  ::testing::internal::GetCapturedStdout();
}

// Hint (i): greedy trials that stall, each condition at its threshold.
TEST(DiagnoseHints, StallShortOfTheGoalOnlyWhenMostStallFarFromIt) {
  ModeSummary greedy;
  greedy.trials = 10;
  greedy.stalled = 6;
  greedy.mean_settled_reward = -1.31;  // a swing of 72 degrees about the bottom
  const auto h = stall_hint(greedy, 0.0, 2.0);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->rfind("6 of 10 greedy trials stall short of the goal", 0), 0u) << *h;
  EXPECT_NE(h->find("is -1.31 on average against the goal's 0"), std::string::npos) << *h;
  greedy.stalled = 5;  // half, not most
  EXPECT_FALSE(stall_hint(greedy, 0.0, 2.0));
  greedy.stalled = 6;
  greedy.mean_settled_reward = -0.19;  // within a tenth of the spread 2
  EXPECT_FALSE(stall_hint(greedy, 0.0, 2.0));
  greedy.trials = 0;
  EXPECT_FALSE(stall_hint(greedy, 0.0, 2.0));
}

// Hint (h): the Furuta pendulum's σ_u = 2 N·m against its 0.05 N·m motor (docs/ZOO.md) fires,
// the cart-pole's 2 N against 20 N does not, nor a channel without a bound.
TEST(DiagnoseHints, NoiseAboveHalfTheBoundIsNamed) {
  const auto furuta = rrl::study::noise_hints(2.0, {0.05}, "u", "sigma_u");
  ASSERT_EQ(furuta.size(), 1u);
  EXPECT_NE(furuta[0].find("40 times the bound of u0"), std::string::npos) << furuta[0];
  EXPECT_TRUE(rrl::study::noise_hints(2.0, {20.0}, "u", "sigma_u").empty());
  EXPECT_TRUE(
      rrl::study::noise_hints(2.0, {std::numeric_limits<double>::infinity()}, "w", "sigma_w")
          .empty());
}

}  // namespace
}  // namespace rrl::study
