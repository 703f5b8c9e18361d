// A learning study called with a typed request (study/learning.h, recipes/request.h), as the
// README shows it: what it writes is what learning that task with those settings gives, and
// what a part of the request the task has no use for says.

#include "rrl/study/learning.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "rrl/io/controller.h"
#include "rrl/learn/controllers.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "test_util.h"

namespace rrl::study {
namespace {

using Recipe = recipes::PendulumSwingUpRecipe;
using LearningStudy = testing::ScratchFolder;

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The README's request, smaller: 3 trials of one controller.
SwingUpRequest ReadmeRequest(const std::string& out) {
  SwingUpRequest r;
  r.learning.scheme = learn::Scheme::kValueGradientRobust;
  r.learning.plant = {{"m", 1.2}};
  r.learning.settings = {{"eta", 20.0}};
  r.learn.controllers = 1;
  r.learn.trials = 3;
  r.learn.threads = 1;
  r.learn.quiet = true;
  r.out = out;
  r.arguments = {"learning_test"};
  return r;
}

TEST_F(LearningStudy, ATypedRequestLearnsItsTaskWithItsSettings) {
  const SwingUpRequest r = ReadmeRequest(at("run"));
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(run_swing_up<Recipe>("learning_test", r, NoExtraFiles{}), 0);
  ::testing::internal::GetCapturedStdout();
  // The same learning by hand: the recipe's task and settings with the request's changes.
  problem::PendulumSwingUp task;
  task.plant.m = 1.2;
  task.set_gamma(Recipe::printed_gamma(learn::Scheme::kValueGradientRobust));
  learn::LearnerSettings settings = Recipe::default_settings(learn::Scheme::kValueGradientRobust);
  settings.eta = 20.0;
  const auto learned = learn::learn_controller(task, Recipe::architecture(), settings, 1, 3);
  ASSERT_TRUE(learned.complete);
  nlohmann::json written = read_json(at("run/controller-0.json"));
  nlohmann::json expected = io::controller_to_json(*learned.learner, 1);
  written.erase("provenance");
  expected.erase("provenance");
  EXPECT_EQ(written, expected);
  const nlohmann::json summary = read_json(at("run/summary.json"));
  EXPECT_EQ(summary["parameters"]["m"], 1.2);
  EXPECT_EQ(summary["settings"]["eta"], 20.0);
}

TEST_F(LearningStudy, ARequestNamesItsPartsAsItsCallerDoes) {
  SwingUpRequest r = ReadmeRequest(at("run"));
  r.learning.scheme = learn::Scheme::kValueGradientStandard;
  r.learning.gamma = 0.5;
  r.learning.names.gamma = "gamma";
  try {
    run_swing_up<Recipe>("learning_test", r, NoExtraFiles{});
    ADD_FAILURE() << "a standard scheme took a γ";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("gamma is for the robust schemes", 0), 0u) << e.what();
  }
  r = ReadmeRequest(at("run"));
  r.learning.settings = {{"eta", 1.0}, {"eta", 2.0}};
  EXPECT_THROW(run_swing_up<Recipe>("learning_test", r, NoExtraFiles{}), std::invalid_argument);
  EXPECT_TRUE(entries().empty());  // refused before the folder was claimed
}

}  // namespace
}  // namespace rrl::study
