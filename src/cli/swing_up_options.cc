// The swing-up programs' flags (rrl/cli/swing_up_options.h).

#include "rrl/cli/swing_up_options.h"

namespace rrl::cli {

recipes::LearningRequest learning_request(const std::string& scheme,
                                          const std::vector<recipes::ParameterValue>& set,
                                          const std::vector<recipes::SettingValue>& setting) {
  recipes::LearningRequest r;
  r.scheme = learn::parse_scheme(scheme);
  r.plant = set;
  r.settings = setting;
  return r;
}

recipes::LearningRequest learning_request(const SwingUpOptions& o) {
  recipes::LearningRequest r = learning_request(o.scheme, o.set, o.setting);
  r.gamma = o.gamma;
  r.w_max = o.w_max;
  if (!o.input_gain.empty())
    r.input_gain = learn::parse_choice<learn::InputGain>(o.input_gain, "--input-gain");
  r.angle_grid = learn::parse_choice<learn::AngleGrid>(o.angle_grid, "--angle-grid");
  return r;
}

study::SwingUpRequest swing_up_request(const SwingUpOptions& o) {
  return {learning_request(o), o.learn, o.out, o.replace, o.resume, o.shard, o.arguments};
}

void add_swing_up_options(CLI::App& app, SwingUpOptions& o, const std::vector<std::string>& schemes,
                          const std::string& gamma_default, const std::string& w_max) {
  std::string names;
  for (const std::string& s : schemes) names += (names.empty() ? "" : ", ") + s;
  app.add_option("--scheme", o.scheme, names)->check(CLI::IsMember(schemes));
  app.add_option("--gamma", o.gamma,
                 "robustness parameter γ of the robust schemes (default: " + gamma_default + ")")
      ->check(positive_number());
  add_learn_flags(app, o.learn);
  app.add_option("--input-gain", o.input_gain,
                 "value-gradient input gain: model (D.9, the default) or exact")
      ->check(CLI::IsMember({"model", "exact"}));
  std::vector<std::string> grids;
  for (const auto& choice : learn::Choices<learn::AngleGrid>::kNames)
    grids.push_back(choice.second);
  app.add_option("--angle-grid", o.angle_grid,
                 "the networks' axes over the plant's angles (the states periodic() marks): "
                 "periodic (one period [-pi, pi), the default), bounded (centres over [-pi, pi] "
                 "inclusive, fed the angle unwrapped as the plant integrates it) or wrapped (the "
                 "same centres, fed the angle wrapped into [-pi, pi))")
      ->check(CLI::IsMember(grids));
  add_set_flag(app, o.set, "plant parameter NAME=VALUE to learn with (repeatable)");
  add_setting_flag(app, o.setting);
  // Parsed as one list (number_list), not by CLI11's delimiter, which drops an empty value.
  if (!w_max.empty())
    app.add_option_function<std::string>(
           "--w-max",
           [&o](const std::string& text) {
             o.w_max = number_list(text, "--w-max", number_in(limits::kDisturbanceBound));
           },
           w_max)
        ->type_name("W1,W2,...");
  app.add_option("--out", o.out, "results folder (created; must not hold an earlier run)")
      ->required()
      ->check(non_empty());
  auto* replace = app.add_flag("--replace", o.replace,
                               "replace the earlier run in --out (its files only; other files "
                               "stay)");
  app.add_flag("--resume", o.resume,
               "go on from the controllers an earlier, interrupted run of the same command kept "
               "in --out (docs/CLUSTER.md#resume)")
      ->excludes(replace);
  add_shard_flag(app, o.shard);
}

}  // namespace rrl::cli
