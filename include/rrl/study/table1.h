#pragma once
/// \file
/// Table 1 of the paper as a study (robustness_search table1; docs/FORMATS.md#search-results):
/// K value-gradient controllers for each γ ∈ {0.25, 0.5, 1.0, ∞} (∞: the standard scheme), and
/// the heaviest pendulum up to which each swings up from 5π/6 with μ = 0.01 without a gap, from
/// the nominal 1 kg. Each (γ, seed) is a work unit (study/unit_study.h), kept in RESULT.units;
/// a row is kept only whole.

#include <string>
#include <vector>

#include "rrl/study/search_result.h"

namespace rrl::study {

/// The study for `o` (its learning runs, the boundary searches' budget, --setting, --result,
/// --resume, --shard), `command_line` recorded; the exit code (study/ending.h).
int table1(const LearningSearch& o, const std::vector<std::string>& command_line);

}  // namespace rrl::study
