// linear_hinf: Fig. 3 of the paper. Learns the linear H∞ controller of the linearised pendulum
// online with the actor-disturber-critic (4.1.1) and the value-gradient policy (4.1.2), and
// compares both with the analytic solution of the game Riccati equation (corrected 3.24).
//
//   linear_hinf --out DIR [--trials N] [--seed S] [--tau-n T] [--no-offset]
//
// Writes DIR/adc.csv, DIR/value_gradient.csv (parameters against trial) and DIR/summary.json.

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rrl/cli/program.h"
#include "rrl/cli/validators.h"
#include "rrl/hinf/game_riccati.h"
#include "rrl/io/files.h"
#include "rrl/io/format.h"
#include "rrl/io/json.h"
#include "rrl/io/output.h"
#include "rrl/io/provenance.h"
#include "rrl/io/settings.h"
#include "rrl/recipes/linear_case.h"
#include "rrl/run/cluster.h"
#include "rrl/study/stop.h"

namespace {

using nlohmann::json;
using rrl::recipes::LinearLearner;

using rrl::io::matrix_json;

// summary.json's format (docs/FORMATS.md#linear_hinf-summaryjson).
constexpr const char* kSummaryFormat = "rrl-linear-summary";
constexpr int kSummaryVersion = 1;

// What one learner holds after a trial, in the convention V = -x'Px (+ c), u = K_u x, w = K_w x.
struct Snapshot {
  Eigen::Matrix2d P = Eigen::Matrix2d::Zero();
  double offset = 0.0;
  Eigen::RowVector2d K_u = Eigen::RowVector2d::Zero(), K_w = Eigen::RowVector2d::Zero();
  Eigen::Matrix2d A_hat = Eigen::Matrix2d::Zero();
  Eigen::Vector2d B1_hat = Eigen::Vector2d::Zero();

  Snapshot& operator+=(const Snapshot& o) {
    P += o.P, offset += o.offset, K_u += o.K_u, K_w += o.K_w, A_hat += o.A_hat, B1_hat += o.B1_hat;
    return *this;
  }
  Snapshot& operator*=(double s) {
    P *= s, offset *= s, K_u *= s, K_w *= s, A_hat *= s, B1_hat *= s;
    return *this;
  }
};

Snapshot snapshot(const LinearLearner& learner, const rrl::problem::LinearBalance& task) {
  Snapshot s;
  s.P = learner.critic().P();
  s.offset = learner.critic().offset();
  const double R = task.control_cost[0].weight, g2 = task.disturbance_cost[0].weight;
  if (learner.actor()) {  // actor-disturber-critic: the gains are the actor's and disturber's
    s.K_u = learner.actor()->weights();
    s.K_w = learner.disturber()->weights();
  } else {  // value gradient: u = -R⁻¹B̂1'Px (3.25 with the model), w = γ⁻²B2'Px (3.26)
    const Eigen::MatrixXd& W = learner.model()->weights();  // [Â B̂1]
    s.A_hat = W.leftCols(2);
    s.B1_hat = W.col(2);
    s.K_u = -(s.B1_hat.transpose() * s.P) / R;
    s.K_w = (task.plant.B2().transpose() * s.P) / g2;
  }
  return s;
}

std::string csv_row(int trial, const Snapshot& s, bool model) {
  std::vector<double> values = {s.P(0, 0), s.P(0, 1), s.P(1, 1), s.offset,
                                s.K_u[0],  s.K_u[1],  s.K_w[0],  s.K_w[1]};
  if (model)
    values.insert(values.end(), {s.A_hat(0, 0), s.A_hat(0, 1), s.A_hat(1, 0), s.A_hat(1, 1),
                                 s.B1_hat[0], s.B1_hat[1]});
  std::string row = std::to_string(trial);
  for (double v : values) row += "," + rrl::io::format_double(v);
  return row + "\n";
}

// Runs `trials` trials, returns the CSV and the average of the iterates over the last quarter of
// the trials (and the final iterate through *final); an empty CSV when stopped by a signal.
std::string learn(LinearLearner& learner, const rrl::problem::LinearBalance& task, int trials,
                  bool model, Snapshot* average, Snapshot* final) {
  if (rrl::study::stop_requested().load()) return "";
  std::string csv = "trial,p11,p12,p22,c,ku1,ku2,kw1,kw2";
  csv += model ? ",a11,a12,a21,a22,b1,b2\n" : "\n";
  const int every = std::max(1, trials / 2000);
  const int first_averaged = trials - std::max(1, trials / 4);
  Snapshot sum;
  int counted = 0;
  csv += csv_row(0, snapshot(learner, task), model);
  for (int t = 0; t < trials; ++t) {
    if (rrl::study::stop_requested().load()) return "";
    learner.run_trial(task.initial_state(learner.rng()), {rrl::learn::Mode::kLearn, t});
    const Snapshot s = snapshot(learner, task);
    if ((t + 1) % every == 0 || t + 1 == trials) csv += csv_row(t + 1, s, model);
    if (t >= first_averaged) {
      sum += s;
      ++counted;
    }
    if (t + 1 == trials) *final = s;
  }
  sum *= 1.0 / counted;
  *average = sum;
  return csv;
}

double max_relative_error(const Eigen::MatrixXd& learned, const Eigen::MatrixXd& exact) {
  double worst = 0.0;
  for (int i = 0; i < exact.size(); ++i)
    worst = std::max(worst, std::abs(learned(i) - exact(i)) / std::abs(exact(i)));
  return worst;
}

json closed_loop_norm(const rrl::hinf::GameProblem& game, const Eigen::MatrixXd& K_u) {
  try {
    return rrl::hinf::closed_loop_hinf_norm(game, K_u);
  } catch (const std::invalid_argument&) {
    return nullptr;  // the learned closed loop is not stable: no finite norm
  }
}

json snapshot_json(const Snapshot& s, bool model) {
  json j = {{"P", matrix_json(s.P)},
            {"c", s.offset},
            {"K_u", matrix_json(s.K_u)},
            {"K_w", matrix_json(s.K_w)}};
  if (model) {
    j["A_hat"] = matrix_json(s.A_hat);
    j["B1_hat"] = matrix_json(s.B1_hat);
  }
  return j;
}

struct Options {
  std::string out;
  bool replace = false;
  int trials = 30000;
  std::uint64_t seed = 1;
  rrl::recipes::LinearCaseOptions learner;
  bool no_offset = false;
};

void add_options(CLI::App& app, Options& o) {
  app.add_option("--out", o.out, "results folder (created; must not hold an earlier run)")
      ->required()
      ->check(rrl::cli::non_empty());
  app.add_flag("--replace", o.replace,
               "replace the earlier run in --out (its files only; other files stay)");
  app.add_option("--trials", o.trials, "learning trials of each learner")
      ->check(rrl::cli::positive_int());
  app.add_option("--seed", o.seed, "random seed (0 to 2^64 - 1)")->check(rrl::cli::seed());
  app.add_option("--tau-n", o.learner.tau_n, "exploration-noise time constant [s] (paper: 0.02)")
      ->check(rrl::cli::positive_number());
  app.add_flag("--no-offset", o.no_offset,
               "critic V = -x'Px exactly as (4.2), without the offset c");
}

// The analytic solution of the game Riccati equation and its checks.
json analytic_json(const rrl::hinf::GameProblem& game, const rrl::hinf::GameSolution& exact,
                   double gamma_star) {
  return {{"P", matrix_json(exact.P)},
          {"K_u", matrix_json(exact.K_u)},
          {"K_w", matrix_json(exact.K_w)},
          {"gamma_star", gamma_star},
          {"residual", exact.residual},
          {"symmetry_error", exact.symmetry_error},
          {"min_eig_P", exact.min_eig_P},
          {"shifted_game_closed_loop_max_re", exact.max_re_game_shifted},
          {"game_closed_loop_max_re", exact.max_re_game},
          {"control_closed_loop_max_re", exact.max_re_control},
          {"hinf_norm_shifted", closed_loop_norm(game, exact.K_u)}};
}

// One learner's averaged and final iterates and its closed loop's H∞ norm.
json learned_json(const rrl::hinf::GameProblem& game, const Snapshot& average,
                  const Snapshot& final, bool model) {
  json j = snapshot_json(average, model);
  j["final"] = snapshot_json(final, model);
  j["hinf_norm_shifted"] = closed_loop_norm(game, average.K_u);
  return j;
}

json relative_errors(const Snapshot& s, const rrl::hinf::GameSolution& exact) {
  return {{"P", max_relative_error(s.P, exact.P)},
          {"K_u", max_relative_error(s.K_u, exact.K_u)},
          {"K_w", max_relative_error(s.K_w, exact.K_w)}};
}

// The settings `j` of both learners without the scheme (each has its own) and with
// critic_offset, the linear critic's own choice.
json linear_settings(json j, bool critic_offset) {
  j["critic_offset"] = critic_offset;
  j.erase("scheme");
  return j;
}

// The settings as the paper prints them for 4.1; (4.2) has no offset: V = -x'Px.
json printed_linear_settings() {
  const rrl::recipes::PrintedSettings paper =
      rrl::recipes::linear_case_printed_settings(rrl::learn::Scheme::kActorDisturberCritic);
  return linear_settings(rrl::io::printed_to_json(paper.values, paper.not_printed), false);
}

// Stopped by a signal: keeps the learner that finished, and says so.
int interrupted(rrl::io::RunFolder& folder, const std::string& adc_csv, const std::string& out) {
  if (!adc_csv.empty()) {
    folder.write("adc.csv", adc_csv);
    folder.finish("interrupted");
  }
  std::fprintf(stderr, "linear_hinf: interrupted: %s\n",
               adc_csv.empty() ? "no learner finished, nothing kept"
                               : ("kept the actor-disturber-critic's adc.csv in " + out).c_str());
  return rrl::study::kInterrupted;
}

int run(const Options& o, const std::vector<std::string>& arguments) {
  rrl::run::refuse_several_processes("linear_hinf");  // two learners in one process, one folder
  rrl::recipes::LinearCaseOptions options = o.learner;
  options.critic_offset = !o.no_offset;
  const rrl::problem::LinearBalance task;
  task.validate();
  const auto settings =
      rrl::recipes::linear_case_settings(rrl::learn::Scheme::kActorDisturberCritic, options);
  const rrl::hinf::GameProblem game = rrl::recipes::linear_game(task, settings.tau);
  const rrl::hinf::GameSolution exact = rrl::hinf::solve_game_riccati(game);
  const double gamma_star = rrl::hinf::critical_gamma(game, 0.0, game.gamma, 1e-9);
  LinearLearner adc = rrl::recipes::make_linear_adc(task, options, o.seed);
  LinearLearner vg = rrl::recipes::make_linear_value_gradient(task, options, o.seed);
  const json learned_settings = linear_settings(rrl::io::to_json(settings), options.critic_offset);
  rrl::io::RunFolder folder(o.out, {"--out",
                                    "linear_hinf",
                                    arguments,
                                    {"adc.csv", "value_gradient.csv", "summary.json"},
                                    o.replace,
                                    learned_settings,
                                    false,
                                    nullptr});
  rrl::study::install_stop_handlers();
  Snapshot adc_avg, adc_final, vg_avg, vg_final;
  const std::string adc_csv = learn(adc, task, o.trials, false, &adc_avg, &adc_final);
  const std::string vg_csv = learn(vg, task, o.trials, true, &vg_avg, &vg_final);
  if (vg_csv.empty()) return interrupted(folder, adc_csv, o.out);

  const Eigen::Vector2d b1 = task.plant.B1();
  json summary = {{"analytic", analytic_json(game, exact, gamma_star)},
                  {"adc", learned_json(game, adc_avg, adc_final, false)},
                  {"value_gradient", learned_json(game, vg_avg, vg_final, true)},
                  {"relative_errors",
                   {{"adc", relative_errors(adc_avg, exact)},
                    {"value_gradient", relative_errors(vg_avg, exact)}}},
                  {"gamma", game.gamma},
                  {"trials", o.trials},
                  {"seed", o.seed},
                  {"averaged_over_last_trials", std::max(1, o.trials / 4)}};
  summary["relative_errors"]["value_gradient"]["B1_hat"] =
      (vg_avg.B1_hat - b1).cwiseAbs().maxCoeff() / b1.cwiseAbs().maxCoeff();
  summary["settings"] = learned_settings;
  summary["printed_settings"] = printed_linear_settings();
  summary["format"] = kSummaryFormat;
  summary["version"] = kSummaryVersion;
  summary["provenance"] = rrl::io::provenance(arguments);
  folder.write("adc.csv", adc_csv);
  folder.write("value_gradient.csv", vg_csv);
  folder.write("summary.json", summary.dump(2) + "\n");
  folder.finish("complete");
  rrl::study::print_result(summary["relative_errors"].dump() + "\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fig. 3: online learning of the linear H-infinity controller", "linear_hinf"};
  Options o;
  add_options(app, o);
  const std::vector<std::string> arguments = rrl::cli::arguments(argc, argv);
  return rrl::cli::run(app, arguments, [&] { return run(o, arguments); });
}
