// libFuzzer target for the controller-file reader (rrl/io/controller.h): the input bytes are a
// controller file's text. The reader must accept the file or reject it with std::invalid_argument;
// any other exception, a crash, a hang or a sanitizer report is a finding. A file that loads is
// run for one short greedy trial, which exercises every loaded network.
//
// Build: cmake -DCMAKE_CXX_COMPILER=clang++ -DRRL_BUILD_FUZZ=ON ... (fuzz/CMakeLists.txt);
// run:   scripts/fuzz.sh, or build-fuzz/bin/controller_reader_fuzz CORPUS_DIR [libFuzzer flags].

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "rrl/io/controller.h"
#include "rrl/recipes/pendulum_swing_up.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string where = "fuzz-input";
  std::optional<rrl::learn::NGnetLearner<rrl::problem::PendulumSwingUp>> learner;
  try {
    const rrl::io::json file = rrl::io::parse_controller_text(text, where);
    const std::string task = rrl::io::controller_task(file, where);
    if (task != rrl::problem::PendulumSwingUp::kName)
      return 0;  // what evaluate rejects as an unknown task
    learner.emplace(rrl::io::controller_from_json<rrl::problem::PendulumSwingUp>(file, where));
  } catch (const std::invalid_argument&) {
    return 0;  // the documented rejection of a bad file
  }
  auto& task = learner->task();
  task.trial_duration = 0.2;
  try {
    learner->run_trial(task.start_at(task.test_angle), {rrl::learn::Mode::kGreedy});
  } catch (const rrl::DivergenceError&) {
    // A valid file may hold a controller that blows the plant up (huge weights): the documented
    // outcome of a run (evaluate exits with code 3), not a reader bug.
  }
  return 0;
}
