// The memory check (rrl/io/memory.h, docs/RELIABILITY.md#memory) and the learners' estimate against
// the heap.

#include "rrl/io/memory.h"

#include <gtest/gtest.h>
#include <malloc.h>

#include <string>

#include "rrl/learn/ngnet_learner.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "test_util.h"

namespace rrl::io {
namespace {

using testing::has;
using testing::refusal;

TEST(MemoryCheck, RefusesBeyondHalfOfWhatIsAvailable) {
  const MemoryLimit m = available_memory();
  ASSERT_GT(m.bytes, 0u);
  EXPECT_NO_THROW(check_memory(0.4 * m.bytes, "run"));
  const std::string why = refusal([&] { check_memory(0.6 * m.bytes, "run"); });
  EXPECT_TRUE(has(why, "run would need about")) << why;
  EXPECT_TRUE(has(why, m.source)) << why;
}

#if !defined(__SANITIZE_ADDRESS__)
// learner_memory_bytes against the allocator's count of what constructing a learner and running
// a trial took (mallinfo2: heap chunks and mmapped blocks; with glibc's thread cache off, as
// tests/CMakeLists.txt runs it, since mallinfo2 counts a cached chunk as in use and so misses
// its reuse). kEstimateTolerance: the estimate leaves out the small vectors (axes, geometry) and
// the allocator's chunk overhead.
template <class Recipe>
void ExpectEstimateMatchesHeap(const learn::LearnerSettings& settings) {
  constexpr double kEstimateTolerance = 0.2;
  typename Recipe::Problem task;
  const auto before = ::mallinfo2();
  auto learner = learn::make_ngnet_learner(task, Recipe::architecture(), settings, 1);
  learner.run_trial(task.initial_state(learner.rng()), {learn::Mode::kLearn, 0});
  const auto after = ::mallinfo2();
  const double heap = static_cast<double>(after.uordblks + after.hblkhd) -
                      static_cast<double>(before.uordblks + before.hblkhd);
  EXPECT_NEAR(learn::learner_memory_bytes(learner) / heap, 1.0, kEstimateTolerance)
      << "estimate " << learn::learner_memory_bytes(learner) << " bytes, heap " << heap;
}
TEST(MemoryCheck, LearnerEstimateMatchesTheHeap) {
  ExpectEstimateMatchesHeap<recipes::PendulumSwingUpRecipe>(
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientRobust));
  ExpectEstimateMatchesHeap<recipes::PendulumSwingUpRecipe>(
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kActorDisturberCritic));
  ExpectEstimateMatchesHeap<recipes::CartPoleSwingUpRecipe>(
      recipes::CartPoleSwingUpRecipe::default_settings(learn::Scheme::kValueGradientRobust));
}
#endif

}  // namespace
}  // namespace rrl::io
