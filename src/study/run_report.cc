// The learning run's report (rrl/study/run_report.h).

#include "rrl/study/run_report.h"

#include <algorithm>
#include <cstdio>

#include "rrl/io/format.h"
#include "rrl/study/ending.h"

namespace rrl::study {

double mean_of_last(const std::vector<double>& v, int count) {
  const int n = std::min<int>(count, static_cast<int>(v.size()));
  double s = 0.0;
  for (int i = static_cast<int>(v.size()) - n; i < static_cast<int>(v.size()); ++i) s += v[i];
  return n ? s / n : 0.0;
}

void RunReport::classify() {
  for (int k = 0; k < static_cast<int>(learned_.size()); ++k) {
    if (learned_[k].complete)
      finished_.push_back(k);
    else if (!learned_[k].divergence.empty())
      diverged_.push_back(k);
    else
      interrupted_ = true;
  }
}

double RunReport::mean_t_up_last_100() const {
  double sum = 0.0;
  for (int k : finished_) sum += mean_of_last(learned_[k].t_up, 100);
  return finished_.empty() ? 0.0 : sum / finished_.size();
}

int RunReport::greedy_successes() const {
  int n = 0;
  for (int k : finished_) n += learned_[k].greedy_success;
  return n;
}

std::string RunReport::learning_curves_csv(int trials) const {
  std::string csv = "trial";
  for (int k : finished_) csv += ",c" + std::to_string(k);
  csv += ",mean\n";
  for (int t = 0; t < trials && !finished_.empty(); ++t) {
    csv += std::to_string(t + 1);
    double s = 0.0;
    for (int k : finished_) {
      csv += "," + io::format_double(learned_[k].t_up[t]);
      s += learned_[k].t_up[t];
    }
    csv += "," + io::format_double(s / finished_.size()) + "\n";
  }
  return csv;
}

nlohmann::json RunReport::summary() const {
  nlohmann::json per = nlohmann::json::array(), gone = nlohmann::json::array();
  for (int k : finished_) {
    const Learned& c = learned_[k];
    per.push_back({{"index", k},
                   {"seed", c.seed},
                   {"mean_t_up_last_100", mean_of_last(c.t_up, 100)},
                   {"failures", c.failures},
                   {"greedy",
                    {{"theta0", test_angle_},
                     {"t_up", c.greedy.t_up},
                     {"failed", c.greedy.failed},
                     {"success", c.greedy_success}}},
                   {"t_up", c.t_up}});
  }
  for (int k : diverged_)
    gone.push_back({{"index", k},
                    {"seed", learned_[k].seed},
                    {"trials_learned", learned_[k].t_up.size()},
                    {"message", learned_[k].divergence}});
  return {{"per_controller", per},
          {"mean_t_up_last_100", mean_t_up_last_100()},
          {"greedy_successes", greedy_successes()},
          {"diverged", gone},
          {"interrupted", interrupted_}};
}

void RunReport::print_diverged(const std::string& program) const {
  for (int k : diverged_)
    std::fprintf(stderr, "%s: controller %d (seed %llu) diverged and is left out: %s\n",
                 program.c_str(), k, static_cast<unsigned long long>(learned_[k].seed),
                 learned_[k].divergence.c_str());
}

int RunReport::finish(const std::string& program, const std::string& label, int trials,
                      const std::string& folder) const {
  print_diverged(program);
  const int count = static_cast<int>(learned_.size());
  if (interrupted_) {
    std::fprintf(stderr, "%s: interrupted: kept the %zu of %d controllers that finished, in %s\n",
                 program.c_str(), finished_.size(), count,
                 finished_.empty() ? "nothing (no folder left)" : folder.c_str());
    return kInterrupted;
  }
  print_result(io::formatted(
      "%s %s: mean t_up over the last 100 trials %.2f s (%zu of %d controllers, %d trials%s); "
      "greedy from the test start: %d of %zu succeed\n",
      program.c_str(), label.c_str(), mean_t_up_last_100(), finished_.size(), count, trials,
      diverged_.empty() ? "" : "; the others diverged", greedy_successes(), finished_.size()));
  return 0;
}

}  // namespace rrl::study
