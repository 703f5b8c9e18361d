#pragma once
/// \file
/// The learner settings in JSON and as `NAME=VALUE` text, all over the one field list of
/// learn/settings.h: numbers as numbers, true/false as booleans, choices by name.

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "rrl/io/json.h"
#include "rrl/io/text.h"
#include "rrl/learn/settings.h"

namespace rrl::io {

namespace internal {
template <class T>
json setting_json(const T& value) {
  if constexpr (std::is_enum_v<T>)
    return learn::choice_name(value);
  else
    return value;
}
template <class T>
void read_setting(const json& j, const char* key, const std::string& where, T* value) {
  if constexpr (std::is_same_v<T, double>) {
    *value = number(j, key, where);
  } else if constexpr (std::is_same_v<T, bool>) {
    *value = boolean(j, key, where);
  } else {
    const std::string text = string(j, key, where);
    try {
      *value = learn::parse_choice<T>(text, key);
    } catch (const std::invalid_argument& e) {
      bad(where, e.what());
    }
  }
}
/// Sets the setting `name` from `text` (a number of io/text.h's rule, true/false, or a choice's
/// name); std::invalid_argument("<flag>...") for a bad value.
template <class T>
void assign_text(const std::string& text, const std::string& flag, const char* name, T* value) {
  if constexpr (std::is_same_v<T, double>) {
    *value = parse_number(text, flag + " " + name);
  } else if constexpr (std::is_same_v<T, bool>) {
    if (text != "true" && text != "false")
      throw std::invalid_argument(flag + " " + name + "=" + text +
                                  ": the value must be true or false");
    *value = text == "true";
  } else {
    try {
      *value = learn::parse_choice<T>(text, name);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(flag + ": " + e.what());
    }
  }
}
/// Sets the setting from a typed value: a number for a number, a boolean for a flag, a choice's
/// name for a choice (`text` of assign_text for any of them).
template <class T>
void assign_value(const std::variant<double, bool, std::string>& v, const std::string& flag,
                  const char* name, T* value) {
  if (const std::string* text = std::get_if<std::string>(&v))
    return assign_text(*text, flag, name, value);
  const std::string what = flag + " " + name;
  if constexpr (std::is_same_v<T, double>) {
    if (!std::holds_alternative<double>(v))
      throw std::invalid_argument(what + ": must be a number");
    const double d = std::get<double>(v);
    if (!std::isfinite(d)) throw std::invalid_argument(what + ": must be finite");
    *value = d;
  } else if constexpr (std::is_same_v<T, bool>) {
    if (!std::holds_alternative<bool>(v))
      throw std::invalid_argument(what + ": the value must be true or false");
    *value = std::get<bool>(v);
  } else {
    throw std::invalid_argument(what + ": the value must be one of the names of " + name);
  }
}
}  // namespace internal

/// A learner setting's value as a request carries it (recipes/request.h): a number, a boolean,
/// or text as `--setting NAME=TEXT` takes it (a number, true/false, a choice's name).
using SettingValue = std::variant<double, bool, std::string>;

/// The settings that files hold, as a JSON object (every field with in_files).
inline json to_json(const learn::LearnerSettings& s) {
  json j = json::object();
  learn::visit_settings(s, [&](const learn::SettingInfo& info, const auto& value) {
    if (info.in_files) j[info.name] = internal::setting_json(value);
  });
  return j;
}

/// Printed settings as to_json gives them, with null for what the paper does not print.
inline json printed_to_json(const learn::LearnerSettings& values,
                            const std::vector<std::string>& not_printed) {
  json j = to_json(values);
  for (const std::string& name : not_printed)
    if (j.contains(name)) j[name] = nullptr;
  return j;
}

/// Reads and validates the settings of a file; a setting with `if_absent` may be absent (files
/// written before it existed) and then has that value.
inline learn::LearnerSettings settings_from_json(const json& j, const std::string& where) {
  learn::LearnerSettings s;
  learn::visit_settings(s, [&](const learn::SettingInfo& info, auto& value) {
    if (!info.in_files) return;
    if (info.if_absent && j.is_object() && !j.contains(info.name))
      internal::assign_text(info.if_absent, where, info.name, &value);
    else
      internal::read_setting(j, info.name, where, &value);
  });
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    bad(where, e.what());
  }
  return s;
}

/// The names `--setting` accepts, comma-separated.
inline std::string settable_names() {
  std::string names;
  const learn::LearnerSettings defaults;
  learn::visit_settings(defaults, [&](const learn::SettingInfo& info, const auto&) {
    if (info.settable) names += (names.empty() ? "" : ", ") + std::string(info.name);
  });
  return names;
}

/// Sets the setting `name` from `v` (text: a number of io/text.h's rule, true/false, or a
/// choice's name); throws std::invalid_argument("<flag>...") for an unknown or unsettable name or
/// a bad value (a NaN or an infinity among them). Does not validate the whole: call validate()
/// after the last assignment.
inline void assign_setting(learn::LearnerSettings* s, const std::string& name,
                           const SettingValue& v, const std::string& flag) {
  bool found = false;
  learn::visit_settings(*s, [&](const learn::SettingInfo& info, auto& value) {
    if (found || !info.settable || name != info.name) return;
    found = true;
    internal::assign_value(v, flag, info.name, &value);
  });
  if (!found)
    throw std::invalid_argument(flag + ": unknown setting '" + name +
                                "' (known: " + settable_names() + ")");
}

}  // namespace rrl::io
