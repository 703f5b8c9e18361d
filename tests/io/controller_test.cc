// Result files (rrl/io/files.h): written whole or not at all, replacing an existing file, leaving
// nothing else in the folder; and the NGnet reader's size checks come before any allocation.

#include "rrl/io/controller.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "learn/pendulum_learners.h"
#include "rrl/io/files.h"
#include "rrl/io/json.h"
#include "rrl/io/provenance.h"
#include "rrl/learn/controllers.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "rrl/version.h"
#include "test_util.h"

namespace rrl {
namespace {

namespace fs = std::filesystem;
using testing::PendulumLearner;

using ResultFiles = testing::ScratchFolder;

TEST_F(ResultFiles, WritesAFreshFileAndNothingElse) {
  const std::string path = (dir_ / "a.json").string();
  io::write_file_atomically(path, "{\"x\": 1}\n");
  EXPECT_EQ(io::read_file(path), "{\"x\": 1}\n");
  EXPECT_EQ(entries(), std::vector<std::string>{"a.json"});
}

TEST_F(ResultFiles, ReplacesAnExistingFileWhole) {
  const std::string path = (dir_ / "a.csv").string();
  io::write_file_atomically(path, std::string(100000, 'x'));
  io::write_file_atomically(path, "short\n");
  EXPECT_EQ(io::read_file(path), "short\n");
  io::write_file_atomically(path, "");
  EXPECT_EQ(io::read_file(path), "");
  EXPECT_EQ(entries(), std::vector<std::string>{"a.csv"});
}

TEST_F(ResultFiles, FailsWithTheNameForAMissingFolderAndLeavesNothing) {
  const std::string path = (dir_ / "missing" / "a.json").string();
  try {
    io::write_file_atomically(path, "x");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_TRUE(entries().empty());
}

TEST_F(ResultFiles, BareNamesGoToTheWorkingFolder) {
  const fs::path before = fs::current_path();
  fs::current_path(dir_);
  io::write_file_atomically("b.txt", "b");
  io::write_file_atomically("b.txt", "bb");
  fs::current_path(before);
  EXPECT_EQ(io::read_file((dir_ / "b.txt").string()), "bb");
  EXPECT_EQ(entries(), std::vector<std::string>{"b.txt"});
}

// Peak resident memory of this process so far [MB].
double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // kB on Linux
}

// A network of 49 million bases with short weight rows is rejected by the row check, before the
// 2 × 49e6 weights (784 MB, zero-filled) would be allocated; counts whose product overflows are
// too large. kAllowedGrowthMb: far below the 784 MB the weights would take, far above what
// parsing a few rows needs.
TEST(NGnetReader, ChecksRowLengthsBeforeAllocating) {
  constexpr double kAllowedGrowthMb = 200;
  const double rss_before = peak_rss_mb();
  io::json j = {{"axes",
                 {{{"lo", 0.0}, {"hi", 1.0}, {"count", 7000}, {"periodic", false}},
                  {{"lo", 0.0}, {"hi", 1.0}, {"count", 7000}, {"periodic", false}}}},
                {"window_radius", 4},
                {"weights", io::json::array()}};
  for (int o = 0; o < 2; ++o) j["weights"].push_back({0.5});
  try {
    io::ngnet_from_json(j, "net");
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("weight row 0 must hold 49000000"), std::string::npos)
        << e.what();
  }
  EXPECT_LT(peak_rss_mb() - rss_before, kAllowedGrowthMb) << "the reader allocated the weights";
  for (int count : {2147483647, 100000}) {
    j["axes"][0]["count"] = count;
    j["axes"][1]["count"] = count;
    try {
      io::ngnet_from_json(j, "net");
      FAIL() << "accepted " << count;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("grid too large"), std::string::npos) << e.what();
    }
  }
  // The limit itself: exactly kMaxNGnetBases bases pass the size check (and fail on the rows).
  j["axes"][0]["count"] = 5000;
  j["axes"][1]["count"] = 10000;
  ASSERT_EQ(5000LL * 10000, io::kMaxNGnetBases);
  try {
    io::ngnet_from_json(j, "net");
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("weight row 0"), std::string::npos) << e.what();
  }
}

// Found by scripts/fuzz.sh: a controller file whose critic weights are huge (but finite) is
// valid, and a greedy trial with it drives the state to ~1e13 within a step. The trial must end
// (failed, or with a DivergenceError) without undefined behaviour: the NGnet must not convert
// the far-away input to an int that cannot hold it (ngnet.h, axis_activations). In a Release
// build this passes either way; under UBSan (scripts/sanitize.sh) it fails while the NGnet does.
TEST(LoadedController, HugeWeightsEndTheTrialWithoutUndefinedBehaviour) {
  problem::PendulumSwingUp task;
  task.set_gamma(
      recipes::PendulumSwingUpRecipe::printed_gamma(learn::Scheme::kValueGradientRobust));
  auto learner = learn::make_ngnet_learner(
      task, recipes::PendulumSwingUpRecipe::architecture(),
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientRobust), 1);
  learn::LearnedController<problem::PendulumSwingUp> record;
  learn::learn_trials(learner, 3, &record);  // a model with a non-zero input gain
  io::json file = io::controller_to_json(learner, 1);
  auto& weights = file["critic"]["weights"][0];
  for (size_t k = 0; k < weights.size(); ++k) weights[k] = (k % 2 ? 1.0 : -1.0) * 2.1e18;
  auto loaded = io::controller_from_json<problem::PendulumSwingUp>(file, "huge-weights");
  loaded.task().trial_duration = 0.2;
  try {
    const learn::TrialResult r =
        loaded.run_trial(loaded.task().start_at(loaded.task().test_angle), {learn::Mode::kGreedy});
    EXPECT_TRUE(r.failed);
  } catch (const rrl::DivergenceError&) {
  }
}

// The provenance (rrl/io/provenance.h) is what build_info() says and the command line as given;
// a controller file with it and one without (as written before it existed) load alike.
TEST(ControllerFile, ProvenanceIsOptionalAndIgnoredByTheReader) {
  const io::json p = io::provenance({"prog", "--out", "dir"});
  EXPECT_EQ(p["rrl_version"], build_info().version);
  EXPECT_EQ(p["commit"], build_info().commit);
  EXPECT_EQ(p["compiler"], build_info().compiler);
  EXPECT_EQ(p["standard_library"], build_info().library);
  EXPECT_EQ(p["build_type"], build_info().build_type);
  EXPECT_EQ(p["command_line"], io::json({"prog", "--out", "dir"}));
  EXPECT_EQ(p.size(), 6u);

  const auto learner = learn::make_ngnet_learner(
      problem::PendulumSwingUp(), recipes::PendulumSwingUpRecipe::architecture(),
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientRobust), 7);
  const io::json with = io::controller_to_json(learner, 7, p);
  io::json without = with;
  without.erase("provenance");
  EXPECT_EQ(with["provenance"], p);
  EXPECT_EQ(without, io::controller_to_json(learner, 7));
  for (const io::json& file : {with, without}) {
    const auto loaded = io::controller_from_json<problem::PendulumSwingUp>(file, "controller");
    EXPECT_EQ(io::controller_to_json(loaded, 7), without);
  }
}

TEST(ControllerFile, ReloadsToTheSameActions) {
  problem::PendulumSwingUp task;
  task.set_gamma(0.45);
  auto learner = PendulumLearner(
      task, recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kActorDisturberCritic),
      11);
  learn::LearnedController<problem::PendulumSwingUp> record;
  learn::learn_trials(learner, 5, &record);
  const auto text = io::controller_to_json(learner, 11).dump();
  auto loaded = io::controller_from_json<problem::PendulumSwingUp>(
      io::parse_controller_text(text, "mem"), "mem");
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-6, 6);
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector2d x(u(rng), u(rng));
    const auto a = learner.greedy_action(x);
    const auto b = loaded.greedy_action(x);
    EXPECT_EQ(a.first[0], b.first[0]);
    EXPECT_EQ(a.second[0], b.second[0]);
    EXPECT_EQ(learner.value(x), loaded.value(x));
  }
  EXPECT_EQ(io::controller_to_json(loaded, 11).dump(), text);
}

}  // namespace
}  // namespace rrl
