// The forwarding headers of rrl 0.3 (CHANGELOG.md, 0.3.0): a program of 0.2 that includes the
// old headers and names rrl::cli:: compiles and means the same (each header says what to include
// instead in a #pragma message while it is built).

#include <gtest/gtest.h>

#include <string>

#include "rrl/cli/controller_file.h"
#include "rrl/cli/controller_units.h"
#include "rrl/cli/diagnosis.h"
#include "rrl/cli/diagnosis_hints.h"
#include "rrl/cli/dispatch.h"
#include "rrl/cli/format.h"
#include "rrl/cli/grid_axes.h"
#include "rrl/cli/map_report.h"
#include "rrl/cli/paper_recipes.h"
#include "rrl/cli/progress.h"
#include "rrl/cli/run_report.h"
#include "rrl/cli/stop.h"
#include "rrl/cli/unit_journal.h"
#include "rrl/learn/parallel.h"

namespace {

TEST(ForwardingHeaders, TheOldNamesAreTheNewOnes) {
  EXPECT_EQ(rrl::cli::format_double(0.5), rrl::io::format_double(0.5));
  EXPECT_EQ(rrl::cli::formatted("%d", 3), "3");
  EXPECT_EQ(rrl::cli::PaperSwingUpRecipes::names(), rrl::recipes::PaperSwingUpRecipes::names());
  EXPECT_EQ(&rrl::cli::stop_requested(), &rrl::study::stop_requested());
  EXPECT_EQ(rrl::cli::parse_grid_axis("m=1,2").values.size(), 2u);
  EXPECT_EQ(rrl::cli::kInterrupted, 130);
  rrl::cli::Progress progress("forwarding", 1, true);
  progress.tick();
  int sum = 0;
  rrl::learn::parallel_for(4, 1, [&](int i) { sum += i; });
  EXPECT_EQ(sum, 6);
}

}  // namespace
