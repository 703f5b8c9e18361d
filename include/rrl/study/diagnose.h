#pragma once
/// \file
/// `diagnose`: why a saved controller does not learn, for the controller files of any list of
/// recipes (the `diagnose` of a user's task program: cli/task_program.h; the flags are
/// cli/diagnose_program.h's).
///
///   diagnose --controller DIR/controller-K.json --out DIR2 [--trials N] [--seed S] [--slice N]
///            [--replace]
///
/// Writes into the run folder DIR2 (io::RunFolder: refused when it holds an earlier run, unless
/// --replace) what study/diagnosis.h measures:
///   slice.csv       over the angle (state kAngle) × the next state (kAngle + 1), on the critic
///                   grid's ranges, N × N points (--slice, default 61), the other states at the
///                   goal start_at(0): the two coordinates (named by the plant's state_names),
///                   value, u<i> (greedy), w<j> (the scheme's worst; 0 for a standard one),
///                   model_gain_u<i> and exact_gain_u<i> (row `gain_row` of the input gain the
///                   policy uses and of the plant's ∂f/∂u; empty for a model-free scheme) and
///                   gain_error (their relative Frobenius distance);
///   trials.csv      --trials learning trials (noise, disturber, learning) on a copy of the
///                   controller from the task's initial states (seeded by --seed), then as many
///                   greedy trials of the controller (the starts of evaluate --tests N --seed S):
///                   trial, mode, theta0, t_up, success, mean_abs_td (empty for a greedy or a
///                   diverged trial),
///                   u<i>_at_bound, w<j>_at_bound (the share of the trial's steps with |a| >=
///                   0.95 maximum; empty for a cost without a bound), settled_reward (the mean
///                   state reward over its last quarter; empty for one that ended before),
///                   ended (time, failure, diverged);
///   diagnosis.json  format "rrl-diagnosis", version 1: the controller, task, scheme, settings,
///                   state names, the slice's axes, the summaries per mode, the input gain's
///                   median and largest relative error, the critic's rate, and the hints.
/// Prints the hints (study/diagnosis_hints.h, (a)-(i)), one per line, then "diagnose: wrote DIR2 (N
/// hints)"; nothing else on stdout. analysis/plot_diagnose.py draws the folder. Python:
/// rrl._rrl.diagnose (python/src/diagnose.h) runs diagnose_controller for the paper's tasks.

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rrl/io/controller.h"
#include "rrl/io/format.h"
#include "rrl/io/output.h"
#include "rrl/io/provenance.h"
#include "rrl/io/settings.h"
#include "rrl/recipes/concept.h"
#include "rrl/run/cluster.h"
#include "rrl/study/controller_file.h"
#include "rrl/study/diagnosis_hints.h"
#include "rrl/study/ending.h"
#include "rrl/study/stop.h"

namespace rrl::study {

/// What diagnose asks (the flags of cli/diagnose_program.h).
struct DiagnoseRequest {
  std::string controller, out;
  int trials = 20;
  std::uint64_t seed = 1;
  int slice = 61;
  bool replace = false;
  std::vector<std::string> arguments;  // the command line, recorded
};

/// diagnosis.json's format.
inline constexpr const char* kDiagnosisFormat = "rrl-diagnosis";
inline constexpr int kDiagnosisVersion = 1;

/// What the diagnosis holds per slice point and per trial beside the controller, with their
/// CSV text [bytes] (for the memory check of io/memory.h).
inline constexpr double kDiagnoseBytesPerPoint = 400, kDiagnoseBytesPerTrial = 400;

namespace internal {

using nlohmann::json;

inline json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
inline json numbers_or_null(const std::vector<double>& v) {
  json out = json::array();
  for (double x : v) out.push_back(number_or_null(x));
  return out;
}
// A CSV cell: the number at round-trip precision, empty when it is not finite (no value).
inline std::string cell(double v) { return std::isfinite(v) ? io::format_double(v) : ""; }
inline void add_cells(std::string* line, const std::vector<double>& v, size_t count) {
  for (size_t i = 0; i < count; ++i) *line += "," + (i < v.size() ? cell(v[i]) : std::string());
}

template <class Plant>
std::string slice_csv(const DiagnosisSlice& s) {
  constexpr int m = Plant::kControls, l = Plant::kDisturbances;
  std::string csv = std::string(Plant::state_names()[s.axes[0]]) + "," +
                    Plant::state_names()[s.axes[1]] + ",value";
  for (int i = 0; i < m; ++i) csv += ",u" + std::to_string(i);
  for (int j = 0; j < l; ++j) csv += ",w" + std::to_string(j);
  for (int i = 0; i < m; ++i) csv += ",model_gain_u" + std::to_string(i);
  for (int i = 0; i < m; ++i) csv += ",exact_gain_u" + std::to_string(i);
  csv += ",gain_error\n";
  for (const SlicePoint& p : s.points) {
    std::string line = io::format_double(p.a) + "," + io::format_double(p.b) + "," + cell(p.value);
    add_cells(&line, p.u, m);
    add_cells(&line, p.w, l);
    add_cells(&line, p.model_gain, m);
    add_cells(&line, p.exact_gain, m);
    add_cells(&line, {p.gain_error}, 1);
    csv += line + "\n";
  }
  return csv;
}

template <class Plant>
std::string trials_csv(const std::vector<DiagnosedTrial>& trials) {
  constexpr int m = Plant::kControls, l = Plant::kDisturbances;
  std::string csv = "trial,mode,theta0,t_up,success,mean_abs_td";
  for (int i = 0; i < m; ++i) csv += ",u" + std::to_string(i) + "_at_bound";
  for (int j = 0; j < l; ++j) csv += ",w" + std::to_string(j) + "_at_bound";
  csv += ",settled_reward,ended\n";
  int index[2] = {0, 0};
  for (const DiagnosedTrial& d : trials) {
    const bool learning = d.mode == learn::Mode::kLearn;
    std::string line = std::to_string(index[learning]++) + "," + mode_name(d.mode) + "," +
                       io::format_double(d.theta0) + "," + io::format_double(d.result.t_up) + "," +
                       (d.success ? "1" : "0") + "," +
                       (learning ? cell(d.result.mean_abs_td) : std::string());
    add_cells(&line, d.saturation.u_fractions(), m);
    add_cells(&line, d.saturation.w_fractions(), l);
    csv += line + "," + cell(d.settled_reward) + "," + d.ended + "\n";
  }
  return csv;
}

inline json mode_json(const ModeSummary& s) {
  return {{"trials", s.trials},
          {"successes", s.successes},
          {"mean_t_up", number_or_null(s.mean_t_up)},
          {"stalled", s.stalled},
          {"mean_settled_reward", number_or_null(s.mean_settled_reward)},
          {"mean_abs_td", number_or_null(s.mean_abs_td)},
          {"steps", s.saturation.steps},
          {"control_at_bound", numbers_or_null(s.saturation.u_fractions())},
          {"disturbance_at_bound", numbers_or_null(s.saturation.w_fractions())},
          {"control_mean_abs", numbers_or_null(s.saturation.u_means())},
          {"disturbance_mean_abs", numbers_or_null(s.saturation.w_means())},
          {"ended", s.ended}};
}

template <class Plant>
json slice_json(const DiagnosisSlice& s) {
  json names = json::array();
  for (int k = 0; k < 2; ++k) names.push_back(Plant::state_names()[s.axes[k]]);
  const GainComparison g = gain_comparison(s);
  return {{"file", "slice.csv"},
          {"axes", s.axes},
          {"names", names},
          {"ranges", s.ranges},
          {"points", s.size},
          {"state_reward_spread", reward_spread(s)},
          {"input_gain",
           {{"source", s.gain_source},
            {"row", s.gain_row >= 0 ? json(s.gain_row) : json(nullptr)},
            {"row_name", s.gain_row >= 0 ? json(Plant::state_names()[s.gain_row]) : json(nullptr)},
            {"median_relative_error", number_or_null(g.median)},
            {"max_relative_error", number_or_null(g.max)}}}};
}

// The costs' bounds and the critic's rate: what hints (c) and (d) read.
template <class Learner>
json rates_json(const Learner& learner) {
  const auto& task = learner.task();
  const Saturation bounds = Saturation::of(task);
  const double energy = approx::mean_feature_energy(learner.critic());
  const learn::LearnerSettings& s = learner.settings();
  return {{"control_max", numbers_or_null(bounds.u_max)},
          {"control_cost_at_half_max", numbers_or_null(half_bound_costs(task))},
          {"disturbance_max", numbers_or_null(bounds.w_max)},
          {"critic_rate",
           {{"eta_rule", learn::choice_name(s.eta_rule)},
            {"eta", s.eta},
            {"rate", learner.critic_rate()},
            {"feature_energy", energy},
            {"normalized", normalized_eta(s, energy)},
            {"band", {kEtaBandLow, kEtaBandHigh}}}}};
}

template <class Learner>
json diagnosis_json(const Learner& learner, const DiagnoseRequest& o, const DiagnosisSlice& slice,
                    const std::vector<DiagnosedTrial>& trials,
                    const std::vector<std::string>& hints) {
  using Task = std::decay_t<decltype(learner.task())>;
  using Plant = typename Task::Plant;
  json names = json::array();
  for (const char* name : Plant::state_names()) names.push_back(name);
  json out = {{"format", kDiagnosisFormat},
              {"version", kDiagnosisVersion},
              {"provenance", io::provenance(o.arguments)},
              {"controller", o.controller},
              {"task", Task::kName},
              {"plant", Plant::kName},
              {"scheme", learn::scheme_name(learner.settings().scheme)},
              {"settings", io::to_json(learner.settings())},
              {"state_names", names},
              {"goal", io::matrix_json(learner.task().start_at(0.0))},
              {"success_time", learner.task().success_time},
              {"seed", o.seed},
              {"trials", o.trials},
              {"trials_file", "trials.csv"},
              {"slice", slice_json<Plant>(slice)}};
  out.update(rates_json(learner));
  out["learn"] = mode_json(mode_summary(learner.task(), trials, learn::Mode::kLearn));
  out["greedy"] = mode_json(mode_summary(learner.task(), trials, learn::Mode::kGreedy));
  out["hints"] = hints;
  return out;
}

// The diagnosis of the controller `file` (read from o.controller) written into the run folder
// o.out; diagnosis.json's content, or null when *stop came first (nothing written).
template <class Recipe>
json write_diagnosis(const json& file, const DiagnoseRequest& o, const std::atomic<bool>* stop) {
  static_assert(recipes::check_recipe<Recipe>());
  using Task = typename Recipe::Problem;
  using Plant = typename Task::Plant;
  auto learner = io::controller_from_json<Task>(file, o.controller);
  io::RunFolder folder(
      o.out, io::RunFolder::Options{"--out",
                                    "diagnose",
                                    o.arguments,
                                    {"slice.csv", "trials.csv", "diagnosis.json", "diagnose.png"},
                                    o.replace,
                                    nullptr,
                                    false,
                                    nullptr,
                                    {o.controller}});
  const std::vector<DiagnosedTrial> trials = diagnosis_trials(learner, o.trials, o.seed, stop);
  if (stop && stop->load()) return nullptr;
  const DiagnosisSlice slice = diagnosis_slice(learner, o.slice);
  const std::vector<std::string> hints =
      diagnosis_hints(learner, slice, mode_summary(learner.task(), trials, learn::Mode::kLearn),
                      mode_summary(learner.task(), trials, learn::Mode::kGreedy));
  const json diagnosis = diagnosis_json(learner, o, slice, trials, hints);
  folder.write("slice.csv", slice_csv<Plant>(slice));
  folder.write("trials.csv", trials_csv<Plant>(trials));
  folder.write("diagnosis.json", diagnosis.dump(1) + "\n");
  folder.finish("complete");
  return diagnosis;
}

}  // namespace internal

/// The diagnosis of o.controller, a controller file of a task among `Recipes`, written into
/// the folder o.out (the memory of the file and of the work checked first); diagnosis.json's
/// content, or null when *stop came first (nothing written). std::invalid_argument for a bad
/// file or folder.
template <class Recipes>
nlohmann::json diagnose_controller(const DiagnoseRequest& o,
                                   const std::atomic<bool>* stop = nullptr) {
  const MemoryBeside beside{
      kDiagnoseBytesPerPoint * o.slice * o.slice + kDiagnoseBytesPerTrial * 2.0 * o.trials,
      " with --slice " + std::to_string(o.slice) + " --trials " + std::to_string(o.trials)};
  return with_controller_file<Recipes>(
      o.controller,
      [&](auto recipe, const nlohmann::json& file) {
        return internal::write_diagnosis<typename decltype(recipe)::type>(file, o, stop);
      },
      beside);
}

/// diagnose after parsing: the diagnosis (diagnose_controller), the hints and the last line on
/// stdout; the exit code. One process only (run::refuse_several_processes).
template <class Recipes>
int run_diagnose(const DiagnoseRequest& o) {
  run::refuse_several_processes("diagnose");
  install_stop_handlers();
  const nlohmann::json diagnosis = diagnose_controller<Recipes>(o, &stop_requested());
  if (diagnosis.is_null()) {
    std::fprintf(stderr, "diagnose: interrupted; nothing written\n");
    return kInterrupted;
  }
  std::string text;
  for (const auto& h : diagnosis["hints"]) text += h.get<std::string>() + "\n";
  print_result(text + io::formatted("diagnose: wrote %s (%zu hints)\n", o.out.c_str(),
                                    diagnosis["hints"].size()));
  return 0;
}

}  // namespace rrl::study
